// Quasi-static GRF F = −(J̄ᵀ)⁺ ū: (1) recovers a known ankle force from torques built with
// MuJoCo's constrained Jacobian (virtual work on the constrained sim model); (2) in static
// double-support standing in the simulation model, matches MuJoCo's summed foot contact force
// (mj_contactForce, pelvis frame) within 5 %; statuses for non-finite input, singular passive
// Jacobian and rank deficiency.
#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "algorithms/cassie/ground_reaction_force.hpp"
#include "algorithms/cassie/heel_spring_solver.hpp"
#include "tests/algorithms/cassie/closed_loop_reference.hpp"
#include "tests/algorithms/cassie/standing_sim.hpp"

#include "CppUTest/TestHarness.h"

using namespace cassie;

TEST_GROUP(GroundReactionForce) {
  LegGeometry geo[2] = {make_leg_geometry(LegSide::kLeft), make_leg_geometry(LegSide::kRight)};
};

TEST(GroundReactionForce, MatchesMujocoContactForceInStaticDoubleSupport) {
  cassie_test::StandingSim sim;
  cassie_test::standing_init(&sim);
  const mjModel* m = sim.m;
  mjData* d = sim.d;
  const int steps = static_cast<int>(2.0 / m->opt.timestep);
  for (int i = 0; i < steps; ++i) cassie_test::standing_step(&sim);
  mj_forward(m, d);
  CHECK(d->qpos[2] > 0.9);  // still standing
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R_WB(
      d->xmat + 9 * mj_name2id(m, mjOBJ_BODY, "cassie-pelvis"));
  const Eigen::Vector3d g_P = R_WB.transpose() * Eigen::Vector3d(m->opt.gravity[0], m->opt.gravity[1], m->opt.gravity[2]);
  double total_z = 0.0;
  for (LegSide s : {LegSide::kLeft, LegSide::kRight}) {
    LegVector q, qd;
    for (int j = 0; j < kNumLegJoints; ++j) {
      q[j] = d->qpos[cassie_test::joint_qpos(m, s, static_cast<LegJoint>(j))];
      qd[j] = d->qvel[cassie_test::joint_dof(m, s, static_cast<LegJoint>(j))];
    }
    MotorTorques u;
    for (int k = 0; k < kNumMotorsPerLeg; ++k) u[k] = d->qfrc_actuator[cassie_test::joint_dof(m, s, kLegActuators[k].joint)];
    const int foot_geom = mj_name2id(m, mjOBJ_GEOM, cassie_test::leg_name(s, "foot-capsule").c_str());
    const Eigen::Vector3d F_mj_W = cassie_test::contact_force_on_geom_W(m, d, foot_geom);
    const Eigen::Vector3d F_mj_P = R_WB.transpose() * F_mj_W;
    total_z += F_mj_W.z();
    // The simulation's heel-spring angle is used: the sim's soft `connect` (solref 0.005) lets the
    // loaded achilles loop stretch by millimetres, so the rigid-rod kinematic solve differs there.
    const GrfEstimate e = estimate_ground_reaction_force(geo[static_cast<int>(s)], GrfConfig(), q, qd, u, g_P);
    CHECK(e.status == GrfStatus::kOk);
    CHECK(F_mj_P.norm() > 100.0);
    CHECK_TRUE((e.F_P_N - F_mj_P).norm() < 0.05 * F_mj_P.norm());
    CHECK(e.axial_N > 100.0);
  }
  DOUBLES_EQUAL(mj_getTotalmass(m) * 9.81, total_z, 0.05 * mj_getTotalmass(m) * 9.81);  // still settling slowly
  cassie_test::standing_free(&sim);
}

TEST(GroundReactionForce, RecoversForceFromVirtualWorkOfConstrainedSimModel) {
  // ū = −J̄_mujocoᵀ F for a known F: the estimator (paper formula, no refinements) must return F.
  cassie_test::Rng rng(31);
  GrfConfig paper;
  paper.transmit_foot_torque = false;
  paper.compensate_leg_gravity = false;
  paper.include_spring_damping = false;
  double worst = 0.0;
  int tested = 0;
  for (int n = 0; n < 20; ++n) {
    const LegSide s = n % 2 ? LegSide::kRight : LegSide::kLeft;
    double leg[kNumLegJoints];
    cassie_test::random_leg(rng, s, leg);
    leg[kKnee] = rng.uniform(-2.0, -0.9);
    leg[kShin] = rng.uniform(-0.05, 0.05);
    leg[kHeelSpring] = rng.uniform(-0.05, 0.05);
    if (!cassie_test::close_loop_tarsus(s, leg)) continue;
    const cassie_test::MujocoClosedLoop ref = cassie_test::mujoco_constrained_ankle_jacobian(s, leg);
    const Eigen::Vector3d F(rng.uniform(-50, 50), rng.uniform(-50, 50), rng.uniform(100, 300));
    const ActiveVector ubar = -ref.J_bar.transpose() * F;
    // Motor torques and the spring deflections that produce ū.
    MotorTorques u;
    u << ubar[0], ubar[1], ubar[2], ubar[3], ubar[6];
    // Spring rows: choose the stiffness so that −k q equals the required spring torque.
    GrfConfig cfg = paper;
    cfg.springs.shin_stiffness_Nm_per_rad = -ubar[4] / leg[kShin];
    cfg.springs.heel_stiffness_Nm_per_rad = -ubar[5] / leg[kHeelSpring];
    const GrfEstimate e = estimate_ground_reaction_force(geo[static_cast<int>(s)], cfg, Eigen::Map<const LegVector>(leg),
                                                         LegVector::Zero(), u, Eigen::Vector3d::Zero());
    CHECK(e.status == GrfStatus::kOk);
    worst = std::fmax(worst, (e.F_P_N - F).norm() / F.norm());
    ++tested;
  }
  CHECK(tested >= 10);
  CHECK_TRUE(worst < 1e-6);
}

TEST(GroundReactionForce, NonFiniteInputGivesZeroForceAndStatus) {
  LegVector q;
  for (int j = 0; j < kNumLegJoints; ++j) q[j] = initial_leg_angle(LegSide::kLeft, static_cast<LegJoint>(j));
  MotorTorques u = MotorTorques::Zero();
  u[2] = std::numeric_limits<double>::quiet_NaN();
  const GrfEstimate e = estimate_ground_reaction_force(geo[0], GrfConfig(), q, LegVector::Zero(), u, Eigen::Vector3d(0, 0, -9.81));
  CHECK(e.status == GrfStatus::kNonFiniteInput);
  DOUBLES_EQUAL(0.0, e.F_P_N.norm(), 0.0);
  DOUBLES_EQUAL(0.0, e.axial_N, 0.0);
}

TEST(GroundReactionForce, SingularPassiveJacobianGivesStatus) {
  LegVector q;
  for (int j = 0; j < kNumLegJoints; ++j) q[j] = initial_leg_angle(LegSide::kLeft, static_cast<LegJoint>(j));
  GrfConfig config;
  config.jacobian.min_abs_passive_gain_m_per_rad = 10.0;
  const GrfEstimate e = estimate_ground_reaction_force(geo[0], config, q, LegVector::Zero(), MotorTorques::Zero(),
                                                       Eigen::Vector3d(0, 0, -9.81));
  CHECK(e.status == GrfStatus::kSingularPassive);
  DOUBLES_EQUAL(0.0, e.F_P_N.norm(), 0.0);
}

TEST(GroundReactionForce, RankDeficientJacobianGivesStatus) {
  ActiveJacobian J = ActiveJacobian::Zero();
  J.row(0).setConstant(1.0);
  J.row(1).setConstant(2.0);  // rank 1
  Eigen::Vector3d F(1, 2, 3);
  CHECK(grf_from_jacobian(J, ActiveVector::Ones(), 1e-6, &F) == GrfStatus::kRankDeficient);
  DOUBLES_EQUAL(0.0, F.norm(), 0.0);
}
