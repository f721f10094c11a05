#pragma once
// MJCF text of the Cassie models, generated from the one parameter table
// (algorithms/cassie/cassie_parameters.hpp). Host-only.
//
//  simulation model   — as cassie-mujoco-sim's cassie.xml (facts file): pelvis on three world
//                       slide joints (z ref 1.01) + a ball joint, 12 bodies per leg with the
//                       achilles (ball) and plantar (hinge) rods closed by `connect` equalities
//                       (solref 0.005 1), springs, damping, armature, limits, collision geoms with
//                       the facts' contype/conaffinity, floor, 10 motors, 20 sensors, dt 0.5 ms,
//                       PGS 50 iterations. No visual meshes (they carry no physics).
//  full reduced model — the firmware's 22-DOF tree (reduced_model_tree.hpp): rods lumped, no
//                       equalities, no contacts; joint order = the firmware's q layout, so
//                       qpos/qvel of this model ARE q/v of cassie_parameters.hpp.
//  simple reduced model — shin and heel spring welded: 18 DOF, joint order = simple q layout.
// All three carry sites <side>-ankle (tarsus), <side>-toe, <side>-heel (foot), <side>-achilles-ball
// (hip pitch) and, where the heel spring exists, <side>-achilles-heel-point; and the `imu` site.
// Pelvis origin of the reduced models is at the world origin with slide refs 0 (qpos[2] = height).
#include <string>

#include <mujoco/mujoco.h>

#include "algorithms/cassie/cassie_parameters.hpp"

namespace host_sim {

struct CassieMjcfOptions {
  cassie::SpringConfig springs = cassie::kSpringsMujoco;
};

std::string cassie_simulation_mjcf(const CassieMjcfOptions& options = CassieMjcfOptions());
std::string cassie_full_reduced_mjcf(const CassieMjcfOptions& options = CassieMjcfOptions());
std::string cassie_simple_reduced_mjcf(const CassieMjcfOptions& options = CassieMjcfOptions());

// Compiles MJCF text with MuJoCo (through an in-memory VFS). Returns nullptr and fills `error`
// on failure. Free with mj_deleteModel.
mjModel* load_mjcf_string(const std::string& xml, char* error, int error_size);

}  // namespace host_sim
