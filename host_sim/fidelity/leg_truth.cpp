#include "host_sim/fidelity/leg_truth.hpp"

#include <cmath>
#include <string>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "host_sim/fidelity/plan_sampler.hpp"

namespace host_sim {

bool leg_truth(const CassieSim& sim, LegTruth* out) {
  const mjModel* m = sim.model();
  const mjData* d = sim.data();
  // The pelvis pose from qpos too (three world slides and a ball joint, cassie_mjcf.hpp), not from
  // xpos/xquat: after mj_step those are the kinematics of the step's start, qpos its end. A slide's
  // body sits at body_pos + axis (qpos − qpos0) (qpos0 = the joint's ref).
  double q[cassie::kFullNq];
  bool ok = true;
  const int pelvis = mj_name2id(m, mjOBJ_BODY, "cassie-pelvis");
  const char* const slides[3] = {"pelvis-x", "pelvis-y", "pelvis-z"};
  for (int i = 0; i < 3; ++i) {
    const int id = mj_name2id(m, mjOBJ_JOINT, slides[i]);
    ok = ok && id >= 0 && pelvis >= 0;
    const int a = id >= 0 ? m->jnt_qposadr[id] : 0;
    q[i] = ok ? m->body_pos[3 * pelvis + i] + d->qpos[a] - m->qpos0[a] : std::nan("");
  }
  const int ball = mj_name2id(m, mjOBJ_JOINT, "pelvis-orientation");
  ok = ok && ball >= 0;
  double quat[4] = {1.0, 0.0, 0.0, 0.0};
  if (ball >= 0) {
    for (int i = 0; i < 4; ++i) quat[i] = d->qpos[m->jnt_qposadr[ball] + i];
    mju_normalize4(quat);  // as mj_kinematics does
  }
  for (int i = 0; i < 4; ++i) q[3 + i] = quat[i];
  for (int side = 0; side < 2; ++side) {
    const cassie::LegSide s = side == 0 ? cassie::LegSide::kLeft : cassie::LegSide::kRight;
    for (int j = 0; j < cassie::kNumLegJoints; ++j) {
      const std::string name =
          std::string(cassie::side_prefix(s)) + cassie::kLeftLeg[cassie::kJointBody[j]].name;
      const int id = mj_name2id(m, mjOBJ_JOINT, name.c_str());
      const double value = id >= 0 ? d->qpos[m->jnt_qposadr[id]] : std::nan("");
      ok = ok && id >= 0;
      q[cassie::q_index(s, static_cast<cassie::LegJoint>(j))] = value;
    }
    out->shin_rad[side] = q[cassie::q_index(s, cassie::kShin)];
    out->heel_rad[side] = q[cassie::q_index(s, cassie::kHeelSpring)];
  }
  if (!ok || !full_model_com_bar_above_feet(q, out->com_bar_above_foot_m)) {
    out->com_bar_above_foot_m[0] = out->com_bar_above_foot_m[1] = std::nan("");
    return false;
  }
  return true;
}

}  // namespace host_sim
