#pragma once
// Test helper: the generated Cassie models compiled once per test binary (MuJoCo is the
// independent reference implementation), plus a mapping from firmware leg joints to MuJoCo
// addresses by joint name.
#include <cstdio>
#include <string>

#include <mujoco/mujoco.h>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "host_sim/model/cassie_mjcf.hpp"

namespace cassie_test {

enum class Model { kSimulation, kFullReduced, kSimpleReduced };

inline const mjModel* model(Model which) {
  static mjModel* models[3] = {nullptr, nullptr, nullptr};
  const int i = static_cast<int>(which);
  if (models[i] == nullptr) {
    const std::string xml = which == Model::kSimulation    ? host_sim::cassie_simulation_mjcf()
                            : which == Model::kFullReduced ? host_sim::cassie_full_reduced_mjcf()
                                                           : host_sim::cassie_simple_reduced_mjcf();
    char error[1000] = "";
    models[i] = host_sim::load_mjcf_string(xml, error, sizeof error);
    if (models[i] == nullptr) std::fprintf(stderr, "MuJoCo load error: %s\n", error);
  }
  return models[i];
}

// One scratch mjData per model for reference computations (created with the models; not per test).
inline mjData* scratch_data(Model which) {
  static mjData* data[3] = {nullptr, nullptr, nullptr};
  const int i = static_cast<int>(which);
  if (data[i] == nullptr && model(which) != nullptr) data[i] = mj_makeData(model(which));
  return data[i];
}

inline std::string leg_name(cassie::LegSide side, const char* name) {
  return std::string(cassie::side_prefix(side)) + name;
}

// qpos / qvel address of a full-model leg joint in a MuJoCo model (by name).
inline int joint_qpos(const mjModel* m, cassie::LegSide side, cassie::LegJoint j) {
  const int id = mj_name2id(m, mjOBJ_JOINT, leg_name(side, cassie::kLeftLeg[cassie::kJointBody[j]].name).c_str());
  return id < 0 ? -1 : m->jnt_qposadr[id];
}
inline int joint_dof(const mjModel* m, cassie::LegSide side, cassie::LegJoint j) {
  const int id = mj_name2id(m, mjOBJ_JOINT, leg_name(side, cassie::kLeftLeg[cassie::kJointBody[j]].name).c_str());
  return id < 0 ? -1 : m->jnt_dofadr[id];
}
inline int body_id(const mjModel* m, cassie::LegSide side, cassie::LegJoint j) {
  return mj_name2id(m, mjOBJ_BODY, leg_name(side, cassie::kLeftLeg[cassie::kJointBody[j]].name).c_str());
}
inline int site_id(const mjModel* m, cassie::LegSide side, const char* name) {
  return mj_name2id(m, mjOBJ_SITE, leg_name(side, name).c_str());
}

// Small deterministic generator (no std::random distributions: identical across platforms).
class Rng {
 public:
  explicit Rng(unsigned long long seed) : s_(seed * 6364136223846793005ULL + 1442695040888963407ULL) {}
  double uniform(double lo, double hi) {
    s_ = s_ * 6364136223846793005ULL + 1442695040888963407ULL;
    const double u = static_cast<double>(s_ >> 11) * (1.0 / 9007199254740992.0);
    return lo + (hi - lo) * u;
  }

 private:
  unsigned long long s_;
};

// Random leg angles inside the joint ranges (heel spring ±0.2 rad).
inline void random_leg(Rng& rng, cassie::LegSide side, double* q_leg) {
  const cassie::LegTable t = cassie::leg_table(side);
  for (int j = 0; j < cassie::kNumLegJoints; ++j) {
    const cassie::BodyParams& b = t.body[cassie::kJointBody[j]];
    q_leg[j] = b.limited ? rng.uniform(b.range_lo_rad, b.range_hi_rad) : rng.uniform(-0.2, 0.2);
  }
}

}  // namespace cassie_test
