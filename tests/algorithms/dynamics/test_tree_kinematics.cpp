// algorithms/dynamics/tree_kinematics.hpp: the shortcuts the 2 kHz controller takes against the
// general forms they replace — a hinge about z placed without Rodrigues' formula, and one body's
// velocity summed over its ancestors' joint columns (body_velocity) against the recursive velocity
// pass of compute_kinematics — on random trees (free base, hinges about random axes and about z, a
// prismatic link, a welded body, a side branch).
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "algorithms/dynamics/tree_kinematics.hpp"
#include "tests/algorithms/dynamics/random_tree.hpp"

#include "CppUTest/TestHarness.h"

using namespace dynamics;

TEST_GROUP(TreeKinematics){};

TEST(TreeKinematics, HingeAboutZIsTheRodriguesRotationAboutZ) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-4.0, 4.0);
  double worst = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    Body body;
    body.joint = JointType::kRevolute;
    body.axis = Eigen::Vector3d::UnitZ();
    body.q_offset = u(rng);
    body.X_PJ.R_PC = dynamics_test::random_unit_quaternion(rng).toRotationMatrix();
    body.X_PJ.p_PC = dynamics_test::random_vector(rng, -0.5, 0.5);
    Eigen::Matrix<double, 1, 1> q;
    q(0) = u(rng);
    Pose<double> X;
    CHECK(joint_placement<double>(body, q, X));
    const Eigen::Matrix3d expected =
        body.X_PJ.R_PC * rotation_about_axis<double>(Eigen::Vector3d::UnitZ(), q(0) - body.q_offset);
    const Eigen::Matrix3d independent =
        body.X_PJ.R_PC * Eigen::AngleAxisd(q(0) - body.q_offset, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    worst = std::fmax(worst, (X.R_PC - expected).cwiseAbs().maxCoeff());
    worst = std::fmax(worst, (X.R_PC - independent).cwiseAbs().maxCoeff());
    CHECK((X.p_PC - body.X_PJ.p_PC).isZero(0.0));
  }
  DOUBLES_EQUAL(0.0, worst, 1e-15);
}

TEST(TreeKinematics, BodyVelocityEqualsTheRecursivePassOnRandomTrees) {
  constexpr int nb = dynamics_test::kRandomTreeBodies;
  constexpr int nv = dynamics_test::kRandomTreeNv;
  double worst = 0.0;
  int compared = 0;
  for (unsigned seed = 21; seed <= 26; ++seed) {
    for (int z_axes = 0; z_axes < 2; ++z_axes) {
      dynamics_test::RandomTree tree = dynamics_test::make_random_tree(seed);
      if (z_axes == 1) {  // the hinge-about-z shortcuts of joint_placement and joint_axis_W
        for (int i = 0; i < tree.model.num_bodies; ++i) tree.model.bodies[i].axis = Eigen::Vector3d::UnitZ();
      }
      CHECK(finalize_model(tree.model) == ModelStatus::kOk);
      std::mt19937 rng(seed);
      std::uniform_real_distribution<double> u(-3.0, 3.0);
      TreeKinematics<double, nb> full, poses;
      for (int trial = 0; trial < 20; ++trial) {
        const auto q = dynamics_test::random_tree_configuration<dynamics_test::kRandomTreeNq>(rng);
        Eigen::Matrix<double, nv, 1> qd;
        for (int i = 0; i < nv; ++i) qd(i) = u(rng);
        CHECK(compute_kinematics(tree.model, q, qd, full) == KinematicsStatus::kOk);
        CHECK(compute_poses(tree.model, q, poses) == KinematicsStatus::kOk);
        for (int b = 0; b < nb; ++b) {
          const SpatialVector<double> v = body_velocity(tree.model, poses, b, qd);
          worst = std::fmax(worst, (v - full.v[b]).cwiseAbs().maxCoeff() / std::fmax(1.0, full.v[b].cwiseAbs().maxCoeff()));
          ++compared;
        }
      }
    }
  }
  CHECK(compared == 6 * 2 * 20 * nb);
  DOUBLES_EQUAL(0.0, worst, 1e-13);
}
