// CRBA mass matrix D(q): closed forms (single and double pendulum, free body) and MuJoCo's
// mj_fullM on a random 8-body tree with a free base, a prismatic link, a weld and a side branch.
#include <Eigen/Core>
#include <cmath>
#include <random>

#include "algorithms/dynamics/mass_matrix.hpp"
#include "algorithms/dynamics/rigid_body_model.hpp"
#include "algorithms/dynamics/tree_kinematics.hpp"
#include "tests/algorithms/dynamics/mujoco_reference.hpp"
#include "tests/algorithms/dynamics/random_tree.hpp"

#include "CppUTest/TestHarness.h"

using namespace dynamics;

namespace {

// Planar double pendulum about world y: link i is a point mass m_i at distance l_i along −z of its
// joint frame; joint 2 sits at the end of link 1.
using PendulumModel = RigidBodyModel<2, 2, 2>;
PendulumModel double_pendulum(double m1, double l1, double m2, double l2) {
  PendulumModel model;
  model.num_bodies = 2;
  for (int i = 0; i < 2; ++i) {
    model.bodies[i].joint = JointType::kRevolute;
    model.bodies[i].axis = Eigen::Vector3d::UnitY();
  }
  model.bodies[0].parent = -1;
  model.bodies[0].inertia = spatial_inertia_from_com(m1, Eigen::Vector3d(0, 0, -l1), Eigen::Matrix3d::Zero());
  model.bodies[1].parent = 0;
  model.bodies[1].X_PJ.p_PC = Eigen::Vector3d(0, 0, -l1);
  model.bodies[1].inertia = spatial_inertia_from_com(m2, Eigen::Vector3d(0, 0, -l2), Eigen::Matrix3d::Zero());
  return model;
}

double max_abs(const double* a, int n) {
  double m = 0.0;
  for (int i = 0; i < n; ++i) m = std::fmax(m, std::fabs(a[i]));
  return m;
}

}  // namespace

TEST_GROUP(MassMatrix){};

TEST(MassMatrix, SinglePendulumIsMlSquaredPlusInertia) {
  RigidBodyModel<1, 1, 1> model;
  model.num_bodies = 1;
  model.bodies[0].joint = JointType::kRevolute;
  model.bodies[0].axis = Eigen::Vector3d::UnitY();
  model.bodies[0].armature_kgm2 = 0.01;
  Eigen::Matrix3d I_com = Eigen::Matrix3d::Zero();
  I_com(1, 1) = 0.02;
  model.bodies[0].inertia = spatial_inertia_from_com(1.5, Eigen::Vector3d(0, 0, -0.4), I_com);
  CHECK(finalize_model(model) == ModelStatus::kOk);
  TreeKinematics<double, 1> kin;
  CrbaWorkspace<double, 1> ws;
  Eigen::Matrix<double, 1, 1> q(0.7), D;
  CHECK(compute_poses(model, q, kin) == KinematicsStatus::kOk);
  mass_matrix(model, kin, D, ws);
  DOUBLES_EQUAL(1.5 * 0.16 + 0.02 + 0.01, D(0, 0), 1e-14);
}

TEST(MassMatrix, DoublePendulumMatchesClosedForm) {
  const double m1 = 1.3, l1 = 0.7, m2 = 0.8, l2 = 0.5;
  PendulumModel model = double_pendulum(m1, l1, m2, l2);
  CHECK(finalize_model(model) == ModelStatus::kOk);
  TreeKinematics<double, 2> kin;
  CrbaWorkspace<double, 2> ws;
  for (double t2 : {-2.0, -0.3, 0.0, 0.9, 2.5}) {
    const Eigen::Vector2d q(0.4, t2);
    Eigen::Matrix2d D;
    CHECK(compute_poses(model, q, kin) == KinematicsStatus::kOk);
    mass_matrix(model, kin, D, ws);
    const double c2 = std::cos(t2);
    DOUBLES_EQUAL((m1 + m2) * l1 * l1 + m2 * l2 * l2 + 2 * m2 * l1 * l2 * c2, D(0, 0), 1e-13);
    DOUBLES_EQUAL(m2 * l2 * l2 + m2 * l1 * l2 * c2, D(0, 1), 1e-13);
    DOUBLES_EQUAL(D(0, 1), D(1, 0), 0.0);
    DOUBLES_EQUAL(m2 * l2 * l2, D(1, 1), 1e-13);
  }
}

TEST(MassMatrix, FreeBodyWithCentredComIsBlockDiagonal) {
  RigidBodyModel<1, 7, 6> model;
  model.num_bodies = 1;
  model.bodies[0].joint = JointType::kFree;
  Eigen::Matrix3d I_com;
  I_com << 0.3, 0.01, -0.02, 0.01, 0.2, 0.03, -0.02, 0.03, 0.25;
  model.bodies[0].inertia = spatial_inertia_from_com(2.0, Eigen::Vector3d::Zero(), I_com);
  CHECK(finalize_model(model) == ModelStatus::kOk);
  Eigen::Matrix<double, 7, 1> q;
  q << 1, 2, 3, 0.5, -0.5, 0.5, 0.5;
  TreeKinematics<double, 1> kin;
  CrbaWorkspace<double, 1> ws;
  Eigen::Matrix<double, 6, 6> D;
  CHECK(compute_poses(model, q, kin) == KinematicsStatus::kOk);
  mass_matrix(model, kin, D, ws);
  Eigen::Matrix<double, 6, 6> expected = Eigen::Matrix<double, 6, 6>::Zero();
  expected.topLeftCorner<3, 3>() = 2.0 * Eigen::Matrix3d::Identity();
  expected.bottomRightCorner<3, 3>() = I_com;
  CHECK((D - expected).cwiseAbs().maxCoeff() < 1e-14);
}

TEST(MassMatrix, MatchesMujocoFullMOnRandomTrees) {
  double worst = 0.0;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    dynamics_test::RandomTree tree = dynamics_test::make_random_tree(seed);
    CHECK(finalize_model(tree.model) == ModelStatus::kOk);
    dynamics_test::MujocoReference mj(tree.xml);
    CHECK_TEXT(mj.ok(), mj.error().c_str());
    LONGS_EQUAL(dynamics_test::kRandomTreeNv, mj.model()->nv);
    std::mt19937 rng(100 + seed);
    TreeKinematics<double, dynamics_test::kRandomTreeBodies> kin;
    CrbaWorkspace<double, dynamics_test::kRandomTreeBodies> ws;
    constexpr int nv = dynamics_test::kRandomTreeNv;
    for (int trial = 0; trial < 40; ++trial) {
      const auto q = dynamics_test::random_tree_configuration<dynamics_test::kRandomTreeNq>(rng);
      const Eigen::Matrix<double, nv, 1> v = Eigen::Matrix<double, nv, 1>::Zero();
      mj.evaluate(q.data(), v.data());
      Eigen::Matrix<double, nv, nv, Eigen::RowMajor> D_mj;
      mj.full_mass_matrix(D_mj.data());
      Eigen::Matrix<double, nv, nv> D;
      CHECK(compute_poses(tree.model, q, kin) == KinematicsStatus::kOk);
      mass_matrix(tree.model, kin, D, ws);
      const double scale = std::fmax(1.0, max_abs(D_mj.data(), nv * nv));
      worst = std::fmax(worst, (D - D_mj).cwiseAbs().maxCoeff() / scale);
    }
  }
  CHECK_TEXT(worst < 1e-12, "relative mass-matrix error vs mj_fullM too large");
}
