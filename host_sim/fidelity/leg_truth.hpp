#pragma once
// The simulator's truth of what the plan-versus-execution numbers compare (host-only): each leg's
// spring deflections (MuJoCo joint positions of <side>-shin and <side>-heel-spring) and the
// height of p̄_com = p_WB + R_WB [0, 0, −0.125]ᵀ above the foot origin on the leg as it is
// (deflected), from the simulator's pelvis pose and joint positions (qpos, all of the same instant)
// through the firmware's full-model kinematics (plan_sampler.hpp: the same function the plan side
// uses; tests/host_sim/fidelity checks it against MuJoCo's own kinematics).
#include "host_sim/sim/cassie_sim.hpp"

namespace host_sim {

struct LegTruth {
  double shin_rad[2] = {0.0, 0.0};              // 0 left, 1 right
  double heel_rad[2] = {0.0, 0.0};
  double com_bar_above_foot_m[2] = {0.0, 0.0};  // NaN if the pose cannot be evaluated
};

// False (and NaN fields) if the simulation model lacks a leg joint of the full model.
bool leg_truth(const CassieSim& sim, LegTruth* out);

}  // namespace host_sim
