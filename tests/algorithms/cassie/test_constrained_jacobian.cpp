// Achilles loop Γ_f and the constrained ankle Jacobian J̄ (paper eq. activeJacobian) against
// MuJoCo: Γ_f against the site distance of the reduced model; J_c against central finite
// differences; J̄ θ̇_a against (a) the finite-difference velocity of the closed-loop ankle (tarsus
// re-solved by bisection on the MuJoCo distance) and (b) the constrained simulation model
// (achilles rod + connect equality), including the passive tarsus rate.
#include <Eigen/Core>
#include <cmath>

#include "algorithms/cassie/constrained_jacobian.hpp"
#include "tests/algorithms/cassie/closed_loop_reference.hpp"

#include "CppUTest/TestHarness.h"

using namespace cassie;

namespace {

// Random active angles; tarsus closed by MuJoCo bisection. False if the loop cannot close.
bool random_closed_leg(cassie_test::Rng& rng, LegSide side, double* leg) {
  cassie_test::random_leg(rng, side, leg);
  leg[kKnee] = rng.uniform(-2.3, -0.8);
  leg[kShin] = rng.uniform(-0.1, 0.1);
  leg[kHeelSpring] = rng.uniform(-0.1, 0.1);
  return cassie_test::close_loop_tarsus(side, leg);
}

}  // namespace

TEST_GROUP(ConstrainedJacobian) {
  LegGeometry geo[2] = {make_leg_geometry(LegSide::kLeft), make_leg_geometry(LegSide::kRight)};
};

TEST(ConstrainedJacobian, GammaMatchesMujocoSiteDistance) {
  cassie_test::Rng rng(11);
  double worst = 0.0;
  for (int n = 0; n < 200; ++n) {
    const LegSide s = n % 2 ? LegSide::kRight : LegSide::kLeft;
    double leg[kNumLegJoints];
    cassie_test::random_leg(rng, s, leg);
    LegPoses poses;
    leg_forward_kinematics(geo[static_cast<int>(s)], Eigen::Map<const LegVector>(leg), &poses);
    AchillesConstraint c;
    CHECK(achilles_constraint(geo[static_cast<int>(s)], poses, &c) == AchillesLoopStatus::kOk);
    worst = std::fmax(worst, std::fabs(c.gamma_m - cassie_test::mujoco_gamma(s, leg)));
  }
  DOUBLES_EQUAL(0.0, worst, 1e-12);
}

TEST(ConstrainedJacobian, GammaIsZeroAtQpos0) {
  // MuJoCo computes the connect point at qpos0: the loop is exactly closed there.
  for (LegSide s : {LegSide::kLeft, LegSide::kRight}) {
    LegVector q = LegVector::Zero();
    q[kKnee] = leg_table(s).body[kBodyKnee].ref_rad;
    q[kTarsus] = leg_table(s).body[kBodyTarsus].ref_rad;
    LegPoses poses;
    leg_forward_kinematics(geo[static_cast<int>(s)], q, &poses);
    AchillesConstraint c;
    achilles_constraint(geo[static_cast<int>(s)], poses, &c);
    DOUBLES_EQUAL(0.0, c.gamma_m, 1e-14);
  }
}

TEST(ConstrainedJacobian, ConstraintJacobianMatchesCentralFiniteDifferences) {
  cassie_test::Rng rng(12);
  const double h = 1e-6;
  double worst = 0.0;
  for (int n = 0; n < 500; ++n) {
    const LegSide s = n % 2 ? LegSide::kRight : LegSide::kLeft;
    const LegGeometry& g = geo[static_cast<int>(s)];
    double leg[kNumLegJoints];
    cassie_test::random_leg(rng, s, leg);
    const LegVector q = Eigen::Map<const LegVector>(leg);
    LegPoses poses;
    leg_forward_kinematics(g, q, &poses);
    AchillesConstraint c;
    achilles_constraint(g, poses, &c);
    for (int j = 0; j < kNumLegJoints; ++j) {
      LegVector qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      LegPoses pp, pm;
      leg_forward_kinematics(g, qp, &pp);
      leg_forward_kinematics(g, qm, &pm);
      AchillesConstraint cp, cm;
      achilles_constraint(g, pp, &cp);
      achilles_constraint(g, pm, &cm);
      worst = std::fmax(worst, std::fabs(c.J_c[j] - (cp.gamma_m - cm.gamma_m) / (2 * h)));
    }
    // Hip joints do not change the loop.
    CHECK(std::fabs(c.J_c[kHipRoll]) + std::fabs(c.J_c[kHipYaw]) + std::fabs(c.J_c[kHipPitch]) < 1e-12);
  }
  CHECK_TRUE(worst < 1e-6);
}

TEST(ConstrainedJacobian, MatchesFiniteDifferenceOfClosedLoopAnkle) {
  cassie_test::Rng rng(13);
  const mjModel* m = cassie_test::model(cassie_test::Model::kFullReduced);
  mjData* d = mj_makeData(m);
  const double h = 1e-5;
  double worst = 0.0;
  int tested = 0;
  for (int n = 0; n < 40; ++n) {
    const LegSide s = n % 2 ? LegSide::kRight : LegSide::kLeft;
    double leg[kNumLegJoints];
    if (!random_closed_leg(rng, s, leg)) continue;
    LegPoses poses;
    leg_forward_kinematics(geo[static_cast<int>(s)], Eigen::Map<const LegVector>(leg), &poses);
    ConstrainedLegJacobian cj;
    CHECK(constrained_ankle_jacobian(geo[static_cast<int>(s)], poses, ConstrainedJacobianConfig(), &cj) ==
          ConstrainedJacobianStatus::kOk);
    ActiveVector rate;
    for (int i = 0; i < kNumActive; ++i) rate[i] = rng.uniform(-1, 1);
    Eigen::Vector3d ankle[2];
    for (int k = 0; k < 2; ++k) {
      double moved[kNumLegJoints];
      for (int j = 0; j < kNumLegJoints; ++j) moved[j] = leg[j];
      for (int i = 0; i < kNumActive; ++i) moved[kActiveJoints[i]] += (k == 0 ? h : -h) * rate[i];
      CHECK(cassie_test::close_loop_tarsus(s, moved));
      cassie_test::set_base_identity(m, d);
      cassie_test::set_leg(m, d, s, moved);
      mj_kinematics(m, d);
      ankle[k] = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * cassie_test::site_id(m, s, "ankle"));
    }
    const Eigen::Vector3d v_fd = (ankle[0] - ankle[1]) / (2 * h);
    worst = std::fmax(worst, (cj.J_bar_P * rate - v_fd).cwiseAbs().maxCoeff());
    ++tested;
  }
  mj_deleteData(d);
  CHECK(tested >= 20);
  CHECK_TRUE(worst < 1e-6);
}

TEST(ConstrainedJacobian, MatchesConstrainedSimulationModelAndPassiveRate) {
  cassie_test::Rng rng(14);
  double worst_J = 0.0, worst_t = 0.0, worst_res = 0.0;
  int tested = 0;
  for (int n = 0; n < 40; ++n) {
    const LegSide s = n % 2 ? LegSide::kRight : LegSide::kLeft;
    double leg[kNumLegJoints];
    if (!random_closed_leg(rng, s, leg)) continue;
    const cassie_test::MujocoClosedLoop ref = cassie_test::mujoco_constrained_ankle_jacobian(s, leg);
    LegPoses poses;
    leg_forward_kinematics(geo[static_cast<int>(s)], Eigen::Map<const LegVector>(leg), &poses);
    ConstrainedLegJacobian cj;
    constrained_ankle_jacobian(geo[static_cast<int>(s)], poses, ConstrainedJacobianConfig(), &cj);
    worst_res = std::fmax(worst_res, ref.residual_m);
    worst_J = std::fmax(worst_J, (cj.J_bar_P - ref.J_bar).cwiseAbs().maxCoeff());
    worst_t = std::fmax(worst_t, (cj.passive_per_active - ref.tarsus_per_active).cwiseAbs().maxCoeff());
    ++tested;
  }
  CHECK(tested >= 20);
  CHECK_TRUE(worst_res < 1e-12);  // our Γ_f = 0 closes the sim model's connect constraint
  CHECK_TRUE(worst_J < 1e-9);
  CHECK_TRUE(worst_t < 1e-9);
}

TEST(ConstrainedJacobian, FootColumnIsZeroAndHeelColumnIsNot) {
  LegVector q = LegVector::Zero();
  for (int j = 0; j < kNumLegJoints; ++j) q[j] = initial_leg_angle(LegSide::kLeft, static_cast<LegJoint>(j));
  LegPoses poses;
  leg_forward_kinematics(geo[0], q, &poses);
  ConstrainedLegJacobian cj;
  constrained_ankle_jacobian(geo[0], poses, ConstrainedJacobianConfig(), &cj);
  DOUBLES_EQUAL(0.0, cj.J_bar_P.col(6).norm(), 1e-15);
  CHECK(cj.J_bar_P.col(5).norm() > 0.1);
}

TEST(ConstrainedJacobian, ReportsSingularPassiveWithZeroResult) {
  LegVector q = LegVector::Zero();
  for (int j = 0; j < kNumLegJoints; ++j) q[j] = initial_leg_angle(LegSide::kLeft, static_cast<LegJoint>(j));
  LegPoses poses;
  leg_forward_kinematics(geo[0], q, &poses);
  ConstrainedJacobianConfig config;
  config.min_abs_passive_gain_m_per_rad = 10.0;  // larger than any |J_c,p|: treated as singular
  ConstrainedLegJacobian cj;
  CHECK(constrained_ankle_jacobian(geo[0], poses, config, &cj) == ConstrainedJacobianStatus::kSingularPassive);
  DOUBLES_EQUAL(0.0, cj.J_bar_P.norm(), 0.0);
  DOUBLES_EQUAL(0.0, cj.passive_per_active.norm(), 0.0);
}
