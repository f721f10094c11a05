#pragma once
// Model mismatch of a scenario: the simulated robot differs from the one the firmware's parameter
// table describes. Applied to the compiled mjModel (not to the MJCF text) so the mismatch is
// exactly a scale of the table's values:
//   mass     every body except the world: body_mass and body_inertia (principal inertia) × scale,
//            so the centre-of-mass positions and the shape of every inertia stay the table's;
//   spring   jnt_stiffness of the shin (knee leaf spring) and heel-spring joints × scale;
//   friction geom_friction (sliding, torsional, rolling) of every geom × scale;
//   damping, armature  dof_damping, dof_armature of every dof outside the pelvis base × scale;
//   achilles eq_solref time constant of both achilles `connect` loops ÷ √scale (stiffness × scale);
//   contact  geom_solref / geom_solimp of every geom, opt.cone, opt.solver where set.
// (Actuation delay and sensor latency act in time, not on the model: SimOptions.)
// mj_setConst then recomputes the constants derived from masses (body_subtreemass, invweight0,
// ...). It moves `data` to qpos0, so reset the simulator afterwards (CassieSim::reset()).
#include <mujoco/mujoco.h>

#include "host_sim/scenario/scenario.hpp"

namespace host_sim {

// Returns false (and changes nothing) if a spring joint, an achilles loop or the pelvis is missing.
bool apply_model_mismatch(mjModel* model, mjData* data, const ModelMismatch& mismatch);

}  // namespace host_sim
