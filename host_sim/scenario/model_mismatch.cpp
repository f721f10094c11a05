#include "host_sim/scenario/model_mismatch.hpp"

#include <cmath>
#include <cstring>

namespace host_sim {

namespace {
constexpr const char* kSpringJoints[] = {"left-shin", "left-heel-spring", "right-shin", "right-heel-spring"};
constexpr const char* kAchillesLoops[] = {"left-achilles-rod-eq", "right-achilles-rod-eq"};

bool is_model_default(const ModelMismatch& m) {
  return m.mass_scale == 1.0 && m.spring_scale == 1.0 && m.friction_scale == 1.0 && m.damping_scale == 1.0 &&
         m.armature_scale == 1.0 && m.achilles_stiffness_scale == 1.0 && m.contact_solref[0] < 0.0 &&
         m.contact_solimp[0] < 0.0 && m.contact_cone < 0 && m.contact_solver < 0;
}
}  // namespace

bool apply_model_mismatch(mjModel* model, mjData* data, const ModelMismatch& mismatch) {
  int spring_joint[4];
  for (int i = 0; i < 4; ++i) {
    spring_joint[i] = mj_name2id(model, mjOBJ_JOINT, kSpringJoints[i]);
    if (spring_joint[i] < 0) return false;
  }
  int achilles[2];
  for (int i = 0; i < 2; ++i) {
    achilles[i] = mj_name2id(model, mjOBJ_EQUALITY, kAchillesLoops[i]);
    if (achilles[i] < 0) return false;
  }
  const int pelvis = mj_name2id(model, mjOBJ_BODY, "cassie-pelvis");
  if (pelvis < 0) return false;
  if (is_model_default(mismatch)) return true;
  for (int b = 1; b < model->nbody; ++b) {
    model->body_mass[b] *= mismatch.mass_scale;
    for (int k = 0; k < 3; ++k) model->body_inertia[3 * b + k] *= mismatch.mass_scale;
  }
  for (int j : spring_joint) model->jnt_stiffness[j] *= mismatch.spring_scale;
  for (int g = 0; g < model->ngeom; ++g) {
    for (int k = 0; k < 3; ++k) model->geom_friction[3 * g + k] *= mismatch.friction_scale;
  }
  // Joint damping and armature of the robot's joints; the pelvis base is the world's, not the robot's.
  for (int v = 0; v < model->nv; ++v) {
    if (model->dof_bodyid[v] == pelvis) continue;
    model->dof_damping[v] *= mismatch.damping_scale;
    model->dof_armature[v] *= mismatch.armature_scale;
  }
  // Constraint stiffness ∝ 1/timeconst² (MuJoCo's solref), so a stiffer loop has a shorter one.
  for (int e : achilles) model->eq_solref[mjNREF * e] /= std::sqrt(mismatch.achilles_stiffness_scale);
  // Contact softness: every geom the same, so MuJoCo's per-pair mix gives exactly these values.
  for (int g = 0; g < model->ngeom; ++g) {
    if (mismatch.contact_solref[0] >= 0.0) {
      for (int k = 0; k < 2; ++k) model->geom_solref[mjNREF * g + k] = mismatch.contact_solref[k];
    }
    if (mismatch.contact_solimp[0] >= 0.0) {
      for (int k = 0; k < 5; ++k) model->geom_solimp[mjNIMP * g + k] = mismatch.contact_solimp[k];
    }
  }
  if (mismatch.contact_cone >= 0) model->opt.cone = mismatch.contact_cone;
  if (mismatch.contact_solver >= 0) model->opt.solver = mismatch.contact_solver;
  mj_setConst(model, data);
  return true;
}

}  // namespace host_sim
