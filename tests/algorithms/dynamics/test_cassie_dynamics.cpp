// Cassie's constrained dynamics (paper eq. eom) and impact map: the KKT equations hold exactly
// and agree with an independent LU solve of the full KKT matrix, J q̈ + J̇ q̇ = 0, the impact
// leaves zero constraint velocity and loses exactly ½ Δvᵀ D Δv of kinetic energy, spring forces and
// B u agree with MuJoCo's qfrc_passive / qfrc_actuator on the generated reduced model, and every
// failure status is produced.
#include <Eigen/Core>
#include <Eigen/LU>
#include <cmath>
#include <cstdio>
#include <random>

#include "algorithms/dynamics/cassie_dynamics.hpp"
#include "algorithms/dynamics/constrained_dynamics.hpp"
#include "host_sim/model/cassie_mjcf.hpp"
#include "tests/algorithms/dynamics/cassie_test_states.hpp"
#include "tests/algorithms/dynamics/mujoco_reference.hpp"

#include "CppUTest/TestHarness.h"

using namespace dynamics;

namespace {

template <CassieModelKind kKind, CassieDomain kDomain>
void check_kkt(const CassieModel<kKind>& model, int trials, double& worst_constraint, double& worst_kkt,
               double& worst_vs_lu) {
  constexpr int nq = CassieModelTraits<kKind>::kNq, nv = CassieModelTraits<kKind>::kNv;
  constexpr int nc = cassie_domain_rows(kDomain);
  const CassieConstraintGeometry geometry = make_cassie_constraint_geometry();
  static CassieDynamicsWorkspace<double, kKind, kDomain> ws;
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> u01(-1.0, 1.0);
  worst_constraint = worst_kkt = worst_vs_lu = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    Eigen::Matrix<double, nq, 1> q;
    Eigen::Matrix<double, nv, 1> v, qdd;
    Eigen::Matrix<double, kCassieNumMotors, 1> u;
    for (int i = 0; i < kCassieNumMotors; ++i) u(i) = 50.0 * u01(rng);
    dynamics_test::random_cassie_state<kKind>(rng, q, v);
    Eigen::Matrix<double, nc, 1> lambda;
    CHECK((cassie_forward_dynamics<double, kKind, kDomain>(model, geometry, cassie::kSpringsMujoco, q, v, u, qdd,
                                                          lambda, ws) == CassieDynamicsStatus::kOk));
    const auto& c = ws.constraints;
    const Eigen::Matrix<double, nc, 1> acc = c.J * qdd + c.Jdot_v;
    worst_constraint = std::fmax(worst_constraint, acc.cwiseAbs().maxCoeff() /
                                                       std::fmax(1.0, (c.J * qdd).cwiseAbs().maxCoeff()));
    const Eigen::Matrix<double, nv, 1> residual = ws.D * qdd - c.J.transpose() * lambda - ws.rhs;
    worst_kkt = std::fmax(worst_kkt, residual.cwiseAbs().maxCoeff() / std::fmax(1.0, ws.rhs.cwiseAbs().maxCoeff()));
    // Independent solve of [D −Jᵀ; J 0][q̈; λ] = [rhs; −J̇ v] by partial-pivot LU.
    Eigen::Matrix<double, nv + nc, nv + nc> K = Eigen::Matrix<double, nv + nc, nv + nc>::Zero();
    K.template topLeftCorner<nv, nv>() = ws.D;
    K.template topRightCorner<nv, nc>() = -c.J.transpose();
    K.template bottomLeftCorner<nc, nv>() = c.J;
    Eigen::Matrix<double, nv + nc, 1> b;
    b << ws.rhs, -c.Jdot_v;
    const Eigen::Matrix<double, nv + nc, 1> x = Eigen::PartialPivLU<Eigen::Matrix<double, nv + nc, nv + nc>>(K).solve(b);
    Eigen::Matrix<double, nv + nc, 1> mine;
    mine << qdd, lambda;
    worst_vs_lu = std::fmax(worst_vs_lu, (x - mine).cwiseAbs().maxCoeff() / std::fmax(1.0, x.cwiseAbs().maxCoeff()));
  }
}

template <CassieModelKind kKind>
void check_impact(const CassieModel<kKind>& model, int trials, double& worst_velocity, double& worst_energy) {
  constexpr int nq = CassieModelTraits<kKind>::kNq, nv = CassieModelTraits<kKind>::kNv;
  constexpr CassieDomain kDomain = CassieDomain::kDoubleSupport;
  constexpr int nc = cassie_domain_rows(kDomain);
  const CassieConstraintGeometry geometry = make_cassie_constraint_geometry();
  static CassieDynamicsWorkspace<double, kKind, kDomain> ws;
  std::mt19937 rng(41);
  worst_velocity = worst_energy = 0.0;
  for (int trial = 0; trial < trials; ++trial) {
    Eigen::Matrix<double, nq, 1> q;
    Eigen::Matrix<double, nv, 1> v_minus, v_plus, v_again;
    dynamics_test::random_cassie_state<kKind>(rng, q, v_minus);
    Eigen::Matrix<double, nc, 1> impulse;
    CHECK((cassie_impact<double, kKind, kDomain>(model, geometry, q, v_minus, v_plus, impulse, ws) ==
          CassieDynamicsStatus::kOk));
    worst_velocity = std::fmax(worst_velocity, (ws.constraints.J * v_plus).cwiseAbs().maxCoeff() /
                                                   std::fmax(1.0, (ws.constraints.J * v_minus).cwiseAbs().maxCoeff()));
    const Eigen::Matrix<double, nv, 1> dv = v_plus - v_minus;
    const double ke_minus = 0.5 * v_minus.dot(ws.D * v_minus);
    const double ke_plus = 0.5 * v_plus.dot(ws.D * v_plus);
    CHECK(ke_plus <= ke_minus);
    worst_energy = std::fmax(worst_energy, std::fabs((ke_minus - ke_plus) - 0.5 * dv.dot(ws.D * dv)) / ke_minus);
    // The jump is a constraint impulse: D Δv = Jᵀ Λ.
    CHECK((ws.D * dv - ws.constraints.J.transpose() * impulse).cwiseAbs().maxCoeff() < 1e-9);
    // A second impact changes nothing (the projection is idempotent).
    CHECK((cassie_impact<double, kKind, kDomain>(model, geometry, q, v_plus, v_again, impulse, ws) ==
          CassieDynamicsStatus::kOk));
    CHECK((v_again - v_plus).cwiseAbs().maxCoeff() < 1e-9);
  }
}

}  // namespace

TEST_GROUP(CassieDynamics){};

TEST(CassieDynamics, ForwardDynamicsSatisfiesKktAndConstraintAccelerationFullModel) {
  CassieFullModel model;
  CHECK(make_cassie_full_model(model) == ModelStatus::kOk);
  double wc, wk, wl;
  check_kkt<CassieModelKind::kFull, CassieDomain::kDoubleSupport>(model, 100, wc, wk, wl);
  std::printf("\n[full DS] J qdd + Jdot v %.3g, KKT residual %.3g, vs LU %.3g\n", wc, wk, wl);
  CHECK(wc < 1e-9);
  CHECK(wk < 1e-9);
  CHECK(wl < 1e-9);
  check_kkt<CassieModelKind::kFull, CassieDomain::kSingleSupportLeft>(model, 50, wc, wk, wl);
  CHECK(wc < 1e-9);
  CHECK(wk < 1e-9);
  CHECK(wl < 1e-9);
  check_kkt<CassieModelKind::kFull, CassieDomain::kSingleSupportRight>(model, 50, wc, wk, wl);
  CHECK(wc < 1e-9);
  CHECK(wk < 1e-9);
  CHECK(wl < 1e-9);
}

TEST(CassieDynamics, ForwardDynamicsSatisfiesKktAndConstraintAccelerationSimpleModel) {
  CassieSimpleModel model;
  CHECK(make_cassie_simple_model(model) == ModelStatus::kOk);
  double wc, wk, wl;
  check_kkt<CassieModelKind::kSimple, CassieDomain::kDoubleSupport>(model, 100, wc, wk, wl);
  std::printf("\n[simple DS] J qdd + Jdot v %.3g, KKT residual %.3g, vs LU %.3g\n", wc, wk, wl);
  CHECK(wc < 1e-9);
  CHECK(wk < 1e-9);
  CHECK(wl < 1e-9);
  check_kkt<CassieModelKind::kSimple, CassieDomain::kSingleSupportRight>(model, 50, wc, wk, wl);
  CHECK(wc < 1e-9);
  CHECK(wk < 1e-9);
  CHECK(wl < 1e-9);
}

TEST(CassieDynamics, ImpactZeroesConstraintVelocityAndLosesExactlyTheProjectedEnergy) {
  CassieFullModel full;
  CassieSimpleModel simple;
  CHECK(make_cassie_full_model(full) == ModelStatus::kOk);
  CHECK(make_cassie_simple_model(simple) == ModelStatus::kOk);
  double wv, we;
  check_impact<CassieModelKind::kFull>(full, 50, wv, we);
  std::printf("\n[full impact] J v+ %.3g, energy identity %.3g\n", wv, we);
  CHECK(wv < 1e-9);
  CHECK(we < 1e-9);
  check_impact<CassieModelKind::kSimple>(simple, 50, wv, we);
  CHECK(wv < 1e-9);
  CHECK(we < 1e-9);
}

TEST(CassieDynamics, SpringForcesAndActuationMatchMujocoReducedModel) {
  CassieFullModel model;
  CHECK(make_cassie_full_model(model) == ModelStatus::kOk);
  dynamics_test::MujocoReference mj(host_sim::cassie_full_reduced_mjcf());
  CHECK_TEXT(mj.ok(), mj.error().c_str());
  LONGS_EQUAL(kCassieNumMotors, mj.model()->nu);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u01(-1.0, 1.0);
  const Eigen::Matrix<double, 22, kCassieNumMotors> B = cassie_actuation_matrix<CassieModelKind::kFull>();
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix<double, 23, 1> q;
    Eigen::Matrix<double, 22, 1> v;
    dynamics_test::random_cassie_state<CassieModelKind::kFull>(rng, q, v);
    Eigen::Matrix<double, kCassieNumMotors, 1> u;
    for (int m = 0; m < kCassieNumMotors; ++m) {
      u(m) = 0.8 * joint_torque_limit_Nm(cassie::kLegActuators[m % 5]) * u01(rng);
      mj.data()->ctrl[m] = u(m) / mj.model()->actuator_gear[6 * m];  // motor-side command
    }
    for (int i = 0; i < 23; ++i) mj.data()->qpos[i] = q(i);
    for (int i = 0; i < 22; ++i) mj.data()->qvel[i] = v(i);
    mj_forward(mj.model(), mj.data());
    const Eigen::Matrix<double, 22, 1> Bu = B * u;
    for (int i = 0; i < 22; ++i) DOUBLES_EQUAL(mj.data()->qfrc_actuator[i], Bu(i), 1e-9);
    const Eigen::Matrix<double, 22, 1> fs = cassie_spring_forces<double, CassieModelKind::kFull>(cassie::kSpringsMujoco, q, v);
    for (cassie::LegSide side : {cassie::LegSide::kLeft, cassie::LegSide::kRight}) {
      for (cassie::LegJoint j : {cassie::kShin, cassie::kHeelSpring}) {
        const int iv = cassie::v_index(side, j);
        DOUBLES_EQUAL(mj.data()->qfrc_passive[iv], fs(iv), 1e-9);
      }
    }
  }
  // Every column of B is one motor on its joint; the simple model has no springs.
  CHECK(B.sum() == kCassieNumMotors);
  Eigen::Matrix<double, 19, 1> qs = Eigen::Matrix<double, 19, 1>::Constant(0.3);
  Eigen::Matrix<double, 18, 1> vs = Eigen::Matrix<double, 18, 1>::Constant(0.3);
  CHECK((cassie_spring_forces<double, CassieModelKind::kSimple>(cassie::kSpringsMujoco, qs, vs)).isZero(0.0));
}

TEST(CassieDynamics, DegenerateQuaternionIsReported) {
  CassieFullModel model;
  CHECK(make_cassie_full_model(model) == ModelStatus::kOk);
  const CassieConstraintGeometry geometry = make_cassie_constraint_geometry();
  static CassieDynamicsWorkspace<double, CassieModelKind::kFull, CassieDomain::kDoubleSupport> ws;
  std::mt19937 rng(9);
  Eigen::Matrix<double, 23, 1> q;
  Eigen::Matrix<double, 22, 1> v, qdd;
  dynamics_test::random_cassie_state<CassieModelKind::kFull>(rng, q, v);
  q.segment<4>(3).setZero();
  Eigen::Matrix<double, 12, 1> lambda;
  const Eigen::Matrix<double, 10, 1> u = Eigen::Matrix<double, 10, 1>::Zero();
  CHECK((cassie_forward_dynamics<double, CassieModelKind::kFull, CassieDomain::kDoubleSupport>(
            model, geometry, cassie::kSpringsMujoco, q, v, u, qdd, lambda, ws) ==
        CassieDynamicsStatus::kDegenerateQuaternion));
  CHECK((cassie_impact<double, CassieModelKind::kFull, CassieDomain::kDoubleSupport>(model, geometry, q, v, qdd, lambda,
                                                                                   ws) ==
        CassieDynamicsStatus::kDegenerateQuaternion));
}

TEST(CassieDynamics, RedundantConstraintsAndSingularMassMatrixAreReported) {
  Eigen::Matrix<double, 3, 3> D = Eigen::Matrix3d::Identity();
  Eigen::Matrix<double, 2, 3> J;
  J << 1, 2, 3, 2, 4, 6;  // rank 1
  const Eigen::Vector3d r(1, 2, 3);
  const Eigen::Vector2d jdv(0, 0);
  Eigen::Vector3d qdd;
  Eigen::Vector2d lambda;
  ConstrainedDynamicsWorkspace<double, 3, 2> ws;
  CHECK(constrained_forward_dynamics(D, r, J, jdv, qdd, lambda, ws) ==
        ConstrainedDynamicsStatus::kConstraintsRankDeficient);
  CHECK(inelastic_impact(D, J, r, qdd, lambda, ws) == ConstrainedDynamicsStatus::kConstraintsRankDeficient);
  D(2, 2) = 0.0;
  J << 1, 0, 0, 0, 1, 0;
  CHECK(constrained_forward_dynamics(D, r, J, jdv, qdd, lambda, ws) ==
        ConstrainedDynamicsStatus::kMassMatrixNotPositiveDefinite);
  Eigen::Matrix3d L;
  CHECK(unconstrained_forward_dynamics(D, r, qdd, L) == ConstrainedDynamicsStatus::kMassMatrixNotPositiveDefinite);
  D(2, 2) = 4.0;
  CHECK(unconstrained_forward_dynamics(D, r, qdd, L) == ConstrainedDynamicsStatus::kOk);
  DOUBLES_EQUAL(0.75, qdd(2), 1e-15);
}
