// RNEA inverse dynamics and the bias h(q, q̇) = C q̇ + G: closed forms (pendulums, free body),
// consistency with the CRBA mass matrix, and MuJoCo's qfrc_bias on random trees.
#include <Eigen/Core>
#include <cmath>
#include <random>

#include "algorithms/dynamics/inverse_dynamics.hpp"
#include "algorithms/dynamics/mass_matrix.hpp"
#include "algorithms/dynamics/rigid_body_model.hpp"
#include "algorithms/dynamics/tree_kinematics.hpp"
#include "tests/algorithms/dynamics/mujoco_reference.hpp"
#include "tests/algorithms/dynamics/random_tree.hpp"

#include "CppUTest/TestHarness.h"

using namespace dynamics;

namespace {

constexpr double kG = 9.81;

using PendulumModel = RigidBodyModel<2, 2, 2>;
PendulumModel double_pendulum(double m1, double l1, double m2, double l2) {
  PendulumModel model;
  model.num_bodies = 2;
  for (int i = 0; i < 2; ++i) {
    model.bodies[i].joint = JointType::kRevolute;
    model.bodies[i].axis = Eigen::Vector3d::UnitY();
  }
  model.bodies[0].inertia = spatial_inertia_from_com(m1, Eigen::Vector3d(0, 0, -l1), Eigen::Matrix3d::Zero());
  model.bodies[1].parent = 0;
  model.bodies[1].X_PJ.p_PC = Eigen::Vector3d(0, 0, -l1);
  model.bodies[1].inertia = spatial_inertia_from_com(m2, Eigen::Vector3d(0, 0, -l2), Eigen::Matrix3d::Zero());
  return model;
}

}  // namespace

TEST_GROUP(InverseDynamics){};

TEST(InverseDynamics, SinglePendulumGravityTorqueIsMglSinTheta) {
  RigidBodyModel<1, 1, 1> model;
  model.num_bodies = 1;
  model.bodies[0].joint = JointType::kRevolute;
  model.bodies[0].axis = Eigen::Vector3d::UnitY();
  model.bodies[0].inertia = spatial_inertia_from_com(2.0, Eigen::Vector3d(0, 0, -0.5), Eigen::Matrix3d::Zero());
  CHECK(finalize_model(model) == ModelStatus::kOk);
  TreeKinematics<double, 1> kin;
  RneaWorkspace<double, 1> ws;
  for (double theta : {-1.0, 0.0, 0.3, 2.0}) {
    Eigen::Matrix<double, 1, 1> q(theta), qd(3.0), qdd(-1.5), tau;
    CHECK(compute_kinematics(model, q, qd, kin) == KinematicsStatus::kOk);
    bias_forces(model, kin, tau, ws);
    DOUBLES_EQUAL(2.0 * kG * 0.5 * std::sin(theta), tau(0), 1e-13);
    inverse_dynamics(model, kin, qdd, tau, ws);
    DOUBLES_EQUAL(2.0 * 0.25 * qdd(0) + 2.0 * kG * 0.5 * std::sin(theta), tau(0), 1e-13);
  }
}

TEST(InverseDynamics, DoublePendulumBiasMatchesClosedForm) {
  const double m1 = 1.3, l1 = 0.7, m2 = 0.8, l2 = 0.5;
  PendulumModel model = double_pendulum(m1, l1, m2, l2);
  CHECK(finalize_model(model) == ModelStatus::kOk);
  TreeKinematics<double, 2> kin;
  RneaWorkspace<double, 2> ws;
  const Eigen::Vector2d q(0.4, -1.1), qd(1.7, -2.3);
  Eigen::Vector2d h;
  CHECK(compute_kinematics(model, q, qd, kin) == KinematicsStatus::kOk);
  bias_forces(model, kin, h, ws);
  const double s1 = std::sin(q(0)), s2 = std::sin(q(1)), s12 = std::sin(q(0) + q(1));
  const double h1 = -m2 * l1 * l2 * s2 * (2 * qd(0) * qd(1) + qd(1) * qd(1)) + (m1 + m2) * kG * l1 * s1 +
                    m2 * kG * l2 * s12;
  const double h2 = m2 * l1 * l2 * s2 * qd(0) * qd(0) + m2 * kG * l2 * s12;
  DOUBLES_EQUAL(h1, h(0), 1e-12);
  DOUBLES_EQUAL(h2, h(1), 1e-12);
}

TEST(InverseDynamics, FreeBodyBiasIsWeightAndGyroscopicTorque) {
  RigidBodyModel<1, 7, 6> model;
  model.num_bodies = 1;
  model.bodies[0].joint = JointType::kFree;
  Eigen::Matrix3d I_com;
  I_com << 0.3, 0.01, -0.02, 0.01, 0.2, 0.03, -0.02, 0.03, 0.25;
  model.bodies[0].inertia = spatial_inertia_from_com(2.0, Eigen::Vector3d::Zero(), I_com);
  CHECK(finalize_model(model) == ModelStatus::kOk);
  Eigen::Matrix<double, 7, 1> q;
  q << 1, 2, 3, 0.5, -0.5, 0.5, 0.5;
  Eigen::Matrix<double, 6, 1> v, h;
  v << 0.4, -1.0, 2.0, 1.5, -0.7, 3.0;
  TreeKinematics<double, 1> kin;
  RneaWorkspace<double, 1> ws;
  CHECK(compute_kinematics(model, q, v, kin) == KinematicsStatus::kOk);
  bias_forces(model, kin, h, ws);
  const Eigen::Vector3d w = v.tail<3>();
  const Eigen::Vector3d gyro = w.cross(I_com * w);
  DOUBLES_EQUAL(0.0, h(0), 1e-13);
  DOUBLES_EQUAL(0.0, h(1), 1e-13);
  DOUBLES_EQUAL(2.0 * kG, h(2), 1e-13);
  for (int k = 0; k < 3; ++k) DOUBLES_EQUAL(gyro(k), h(3 + k), 1e-13);
}

TEST(InverseDynamics, AccelerationPartEqualsMassMatrixTimesAcceleration) {
  constexpr int nv = dynamics_test::kRandomTreeNv;
  constexpr int nb = dynamics_test::kRandomTreeBodies;
  dynamics_test::RandomTree tree = dynamics_test::make_random_tree(7);
  CHECK(finalize_model(tree.model) == ModelStatus::kOk);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  TreeKinematics<double, nb> kin;
  RneaWorkspace<double, nb> rnea_ws;
  CrbaWorkspace<double, nb> crba_ws;
  double worst = 0.0;
  for (int trial = 0; trial < 50; ++trial) {
    const auto q = dynamics_test::random_tree_configuration<dynamics_test::kRandomTreeNq>(rng);
    Eigen::Matrix<double, nv, 1> qd, qdd, tau, h;
    for (int i = 0; i < nv; ++i) {
      qd(i) = u(rng);
      qdd(i) = u(rng);
    }
    CHECK(compute_kinematics(tree.model, q, qd, kin) == KinematicsStatus::kOk);
    inverse_dynamics(tree.model, kin, qdd, tau, rnea_ws);
    bias_forces(tree.model, kin, h, rnea_ws);
    Eigen::Matrix<double, nv, nv> D;
    mass_matrix(tree.model, kin, D, crba_ws);
    const Eigen::Matrix<double, nv, 1> expected = D * qdd;
    worst = std::fmax(worst, (tau - h - expected).cwiseAbs().maxCoeff() /
                                 std::fmax(1.0, expected.cwiseAbs().maxCoeff()));
  }
  CHECK(worst < 1e-12);
}

TEST(InverseDynamics, BiasMatchesMujocoQfrcBiasOnRandomTrees) {
  constexpr int nv = dynamics_test::kRandomTreeNv;
  constexpr int nb = dynamics_test::kRandomTreeBodies;
  double worst = 0.0;
  for (unsigned seed = 11; seed <= 15; ++seed) {
    dynamics_test::RandomTree tree = dynamics_test::make_random_tree(seed);
    CHECK(finalize_model(tree.model) == ModelStatus::kOk);
    dynamics_test::MujocoReference mj(tree.xml);
    CHECK_TEXT(mj.ok(), mj.error().c_str());
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    TreeKinematics<double, nb> kin;
    RneaWorkspace<double, nb> ws;
    for (int trial = 0; trial < 40; ++trial) {
      const auto q = dynamics_test::random_tree_configuration<dynamics_test::kRandomTreeNq>(rng);
      Eigen::Matrix<double, nv, 1> qd, h;
      for (int i = 0; i < nv; ++i) qd(i) = u(rng);
      mj.evaluate(q.data(), qd.data());
      const Eigen::Map<const Eigen::Matrix<double, nv, 1>> h_mj(mj.bias());
      CHECK(compute_kinematics(tree.model, q, qd, kin) == KinematicsStatus::kOk);
      bias_forces(tree.model, kin, h, ws);
      worst = std::fmax(worst, (h - h_mj).cwiseAbs().maxCoeff() / std::fmax(1.0, h_mj.cwiseAbs().maxCoeff()));
    }
  }
  CHECK_TEXT(worst < 1e-12, "relative bias error vs qfrc_bias too large");
}
