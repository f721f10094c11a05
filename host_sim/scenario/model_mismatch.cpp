#include "host_sim/scenario/model_mismatch.hpp"

namespace host_sim {

namespace {
constexpr const char* kSpringJoints[] = {"left-shin", "left-heel-spring", "right-shin", "right-heel-spring"};
}  // namespace

bool apply_model_mismatch(mjModel* model, mjData* data, const ModelMismatch& mismatch) {
  int spring_joint[4];
  for (int i = 0; i < 4; ++i) {
    spring_joint[i] = mj_name2id(model, mjOBJ_JOINT, kSpringJoints[i]);
    if (spring_joint[i] < 0) return false;
  }
  if (mismatch.mass_scale == 1.0 && mismatch.spring_scale == 1.0 && mismatch.friction_scale == 1.0) return true;
  for (int b = 1; b < model->nbody; ++b) {
    model->body_mass[b] *= mismatch.mass_scale;
    for (int k = 0; k < 3; ++k) model->body_inertia[3 * b + k] *= mismatch.mass_scale;
  }
  for (int j : spring_joint) model->jnt_stiffness[j] *= mismatch.spring_scale;
  for (int g = 0; g < model->ngeom; ++g) {
    for (int k = 0; k < 3; ++k) model->geom_friction[3 * g + k] *= mismatch.friction_scale;
  }
  mj_setConst(model, data);
  return true;
}

}  // namespace host_sim
