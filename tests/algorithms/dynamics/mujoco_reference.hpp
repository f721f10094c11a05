#pragma once
// Test-only MuJoCo reference: loads an MJCF string (through a temporary file) and returns the
// dense mass matrix (mj_fullM), the bias forces qfrc_bias (Coriolis + gravity) and body poses at a
// given (qpos, qvel). MuJoCo is an independent implementation of the same rigid-body physics, so
// agreement with it is the acceptance check for D(q) and h(q, q̇).
#include <mujoco/mujoco.h>

#include <string>

namespace dynamics_test {

class MujocoReference {
 public:
  // Loads the model. MuJoCo's XML compiler keeps one-time static allocations made with C++ new;
  // the load runs with CppUTest's new/delete overloads off so they are not reported as leaks of
  // the test (see mujoco_reference.cpp). mjModel/mjData themselves are released in the destructor.
  explicit MujocoReference(const std::string& xml);
  ~MujocoReference() {
    if (data_ != nullptr) mj_deleteData(data_);
    if (model_ != nullptr) mj_deleteModel(model_);
  }
  MujocoReference(const MujocoReference&) = delete;
  MujocoReference& operator=(const MujocoReference&) = delete;

  bool ok() const { return model_ != nullptr && data_ != nullptr; }
  const std::string& error() const { return error_; }
  const mjModel* model() const { return model_; }
  mjData* data() const { return data_; }

  // Runs mj_forward at (qpos, qvel) with zero controls.
  void evaluate(const double* qpos, const double* qvel) {
    for (int i = 0; i < model_->nq; ++i) data_->qpos[i] = qpos[i];
    for (int i = 0; i < model_->nv; ++i) data_->qvel[i] = qvel[i];
    for (int i = 0; i < model_->nu; ++i) data_->ctrl[i] = 0.0;
    mj_forward(model_, data_);
  }
  // Dense row-major nv × nv mass matrix of the last evaluate().
  void full_mass_matrix(double* dst) const { mj_fullM(model_, dst, data_->qM); }
  const double* bias() const { return data_->qfrc_bias; }

 private:
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  std::string error_;
};

}  // namespace dynamics_test
