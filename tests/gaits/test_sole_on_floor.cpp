// Where the sole touches the ground (cassie::kSoleAxisHeightInContact_m, the one definition) as the
// simulator sees it: every baked gait's stance soles, posed in the generated simulation model
// (host_sim/model/cassie_mjcf.hpp) at the table's nodes, rest on its floor. The foot capsule's
// lowest point is computed from MuJoCo's own kinematics and the model's geom sizes (centre z minus
// half-length × |axis z| minus radius), the floor from its geom position. Issue 19: the sole axis
// used to be put on the ground, so in any simulator the planned robot stood 2 cm higher.
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "gaits/gait_library.hpp"
#include "gaits/gait_tables.hpp"
#include "host_sim/gait_check/gait_checker.hpp"
#include "host_sim/model/cassie_mjcf.hpp"

#include "CppUTest/TestHarness.h"
#include "CppUTest/MemoryLeakWarningPlugin.h"

namespace {

struct Sim {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  Sim() {
    char error[1000] = "";
    MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
    m = host_sim::load_mjcf_string(host_sim::cassie_simulation_mjcf(), error, sizeof error);
    if (m != nullptr) d = mj_makeData(m);
    MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
  }
  ~Sim() {
    if (d != nullptr) mj_deleteData(d);
    if (m != nullptr) mj_deleteModel(m);
  }
  // The table's node pose in the simulation model (the rods and crank stay at qpos0: they do not
  // move the foot, which hangs off the tarsus).
  void pose(const gaits::GaitTable& t, const gaits::GaitNode& n) {
    for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i];
    for (int i = 0; i < 3; ++i) d->qpos[i] = n.x[i];
    double quat[4];
    host_sim::euler_zyx_to_quaternion(n.x[3], n.x[4], n.x[5], quat);
    for (int i = 0; i < 4; ++i) d->qpos[3 + i] = quat[i];
    const int per_leg = (t.num_coordinates - 6) / 2;
    for (int s = 0; s < 2; ++s) {
      for (int j = 0; j < per_leg; ++j) {
        const cassie::LegJoint full =
            t.model == gaits::GaitModel::kFull ? static_cast<cassie::LegJoint>(j) : cassie::kSimpleToFull[j];
        const std::string name = std::string(s == 0 ? "left-" : "right-") + cassie::kLeftLeg[cassie::kJointBody[full]].name;
        const int jid = mj_name2id(m, mjOBJ_JOINT, name.c_str());
        d->qpos[m->jnt_qposadr[jid]] = n.x[6 + s * per_leg + j];
      }
    }
    mj_kinematics(m, d);
  }
  // Lowest point of a side's foot capsule above the floor [m].
  double sole_height(int side) const {
    const int g = mj_name2id(m, mjOBJ_GEOM, side == 0 ? "left-foot-capsule" : "right-foot-capsule");
    const int floor = mj_name2id(m, mjOBJ_GEOM, "floor");
    const double axis_z = d->geom_xmat[9 * g + 8];
    return d->geom_xpos[3 * g + 2] - m->geom_size[3 * g + 1] * std::fabs(axis_z) - m->geom_size[3 * g] -
           d->geom_xpos[3 * floor + 2];
  }
};

}  // namespace

TEST_GROUP(SoleOnFloor){};

TEST(SoleOnFloor, EveryBakedGaitsStanceSolesRestOnTheSimulatorsFloor) {
  Sim sim;
  CHECK(sim.m != nullptr);
  CHECK(mj_name2id(sim.m, mjOBJ_GEOM, "left-foot-capsule") >= 0);
  DOUBLES_EQUAL(cassie::kFootCapsuleRadius_m, sim.m->geom_size[3 * mj_name2id(sim.m, mjOBJ_GEOM, "left-foot-capsule")],
                0.0);
  double worst = 0.0;
  std::string where;
  auto check = [&](const gaits::GaitTable& t) {
    for (int k = 0; k < t.num_ds_nodes + t.num_ss_nodes; ++k) {
      sim.pose(t, t.nodes[k]);
      const int feet = k < t.num_ds_nodes ? 2 : 1;  // SS: left stance
      for (int s = 0; s < feet; ++s) {
        const double z = sim.sole_height(s);
        if (std::fabs(z) > worst) {
          worst = std::fabs(z);
          where = std::string(t.name) + " node " + std::to_string(k) + (s == 0 ? " left" : " right");
        }
      }
    }
  };
  check(gaits::kGaitSteppingSimple);
  check(gaits::kGaitSteppingFull);
  for (int i = 0; i < gaits::kGaitLibraryPlans.num_tables; ++i) check(*gaits::kGaitLibraryPlans.tables[i]);
  std::printf("\n  stance soles: worst |height above the floor| %.3g m (%s)\n", worst, where.c_str());
  CHECK_TEXT(worst < 1e-3, where.c_str());
}
