// The dynamics instantiated with Eigen's AutoDiffScalar (fixed-size derivative vectors): the
// forward-mode derivatives of h(q, v) and of the constrained forward dynamics q̈(q, v, u), λ(q, v, u)
// agree with central finite differences of the double instantiation. The chunked seeding is
// checked against the differences with a chunk that divides the inputs unevenly in few and in many
// chunks (full model: 55 inputs in chunks of 28, 28 + 27; simple model: 47 in chunks of 9, 5 × 9
// + 2). (A separate check that two chunk sizes give the same Jacobian was a fourth instantiation of
// the whole AD dynamics, a third of this file's compile time, for what these two already cover.)
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>
#include <cmath>
#include <cstdio>
#include <random>

#include "algorithms/dynamics/cassie_dynamics.hpp"
#include "algorithms/dynamics/cassie_dynamics_jacobian.hpp"
#include "algorithms/dynamics/cassie_models.hpp"
#include "algorithms/dynamics/inverse_dynamics.hpp"
#include "tests/algorithms/dynamics/cassie_test_states.hpp"

#include "CppUTest/TestHarness.h"

using namespace dynamics;

namespace {

constexpr int kFullInputs = 23 + 22;
using HDerivatives = Eigen::Matrix<double, kFullInputs, 1>;
using ADh = Eigen::AutoDiffScalar<HDerivatives>;

void bias_double(const CassieFullModel& model, const Eigen::Matrix<double, 23, 1>& q,
                 const Eigen::Matrix<double, 22, 1>& v, Eigen::Matrix<double, 22, 1>& h) {
  static TreeKinematics<double, 17> kin;
  static RneaWorkspace<double, 17> ws;
  CHECK(compute_kinematics(model, q, v, kin) == KinematicsStatus::kOk);
  bias_forces(model, kin, h, ws);
}

// Central differences of f(x) (any callable x ↦ vector): the largest entry error relative to the
// Jacobian's largest entry. (A per-column scale would be swamped by rounding, ε|f|/step, in the
// columns whose derivatives are tiny next to large accelerations.)
template <int kOut, int kIn, typename F>
double worst_fd_error(F f, const Eigen::Matrix<double, kIn, 1>& x, const Eigen::Matrix<double, kOut, kIn>& J,
                      double step) {
  double worst = 0.0;
  Eigen::Matrix<double, kOut, 1> f_plus, f_minus;
  for (int i = 0; i < kIn; ++i) {
    Eigen::Matrix<double, kIn, 1> xp = x, xm = x;
    xp(i) += step;
    xm(i) -= step;
    f(xp, f_plus);
    f(xm, f_minus);
    const Eigen::Matrix<double, kOut, 1> fd = (f_plus - f_minus) / (2 * step);
    worst = std::fmax(worst, (fd - J.col(i)).cwiseAbs().maxCoeff());
  }
  return worst / std::fmax(1.0, J.cwiseAbs().maxCoeff());
}

template <int kChunk, CassieModelKind kKind, CassieDomain kDomain>
double check_forward_dynamics_jacobian(unsigned seed, double& worst_lambda) {
  constexpr int nq = CassieModelTraits<kKind>::kNq, nv = CassieModelTraits<kKind>::kNv;
  constexpr int nc = cassie_domain_rows(kDomain);
  constexpr int nx = nq + nv + kCassieNumMotors;
  CassieModel<kKind> model;
  if constexpr (kKind == CassieModelKind::kFull) {
    CHECK(make_cassie_full_model(model) == ModelStatus::kOk);
  } else {
    CHECK(make_cassie_simple_model(model) == ModelStatus::kOk);
  }
  const CassieConstraintGeometry geometry = make_cassie_constraint_geometry();
  static CassieDynamicsJacobianWorkspace<kChunk, kKind, kDomain> ad_ws;
  static CassieDynamicsWorkspace<double, kKind, kDomain> ws;
  std::mt19937 rng(seed);
  Eigen::Matrix<double, nq, 1> q;
  Eigen::Matrix<double, nv, 1> v, qdd;
  dynamics_test::random_cassie_state<kKind>(rng, q, v);
  Eigen::Matrix<double, kCassieNumMotors, 1> u;
  std::uniform_real_distribution<double> u01(-1.0, 1.0);
  for (int m = 0; m < kCassieNumMotors; ++m) u(m) = 30.0 * u01(rng);
  Eigen::Matrix<double, nc, 1> lambda;
  static Eigen::Matrix<double, nv, nx> dqdd;
  static Eigen::Matrix<double, nc, nx> dlambda;
  CHECK((cassie_forward_dynamics_jacobian<kChunk, kKind, kDomain>(model, geometry, cassie::kSpringsMujoco, q, v, u, qdd,
                                                                  lambda, dqdd, dlambda, ad_ws) ==
         CassieDynamicsStatus::kOk));
  Eigen::Matrix<double, nx, 1> x;
  x << q, v, u;
  auto unpack_and_run = [&](const Eigen::Matrix<double, nx, 1>& xi, Eigen::Matrix<double, nv, 1>& qdd_out,
                            Eigen::Matrix<double, nc, 1>& lambda_out) {
    const Eigen::Matrix<double, nq, 1> qi = xi.template head<nq>();
    const Eigen::Matrix<double, nv, 1> vi = xi.template segment<nv>(nq);
    const Eigen::Matrix<double, kCassieNumMotors, 1> ui = xi.template tail<kCassieNumMotors>();
    CHECK((cassie_forward_dynamics<double, kKind, kDomain>(model, geometry, cassie::kSpringsMujoco, qi, vi, ui,
                                                           qdd_out, lambda_out, ws) == CassieDynamicsStatus::kOk));
  };
  // The AD value equals the double evaluation.
  Eigen::Matrix<double, nv, 1> qdd_double;
  Eigen::Matrix<double, nc, 1> lambda_double;
  unpack_and_run(x, qdd_double, lambda_double);
  CHECK((qdd_double - qdd).cwiseAbs().maxCoeff() < 1e-12 * std::fmax(1.0, qdd.cwiseAbs().maxCoeff()));
  const double step = 1e-6;
  const double worst_qdd = worst_fd_error<nv, nx>(
      [&](const Eigen::Matrix<double, nx, 1>& xi, Eigen::Matrix<double, nv, 1>& out) {
        Eigen::Matrix<double, nc, 1> l;
        unpack_and_run(xi, out, l);
      },
      x, dqdd, step);
  worst_lambda = worst_fd_error<nc, nx>(
      [&](const Eigen::Matrix<double, nx, 1>& xi, Eigen::Matrix<double, nc, 1>& out) {
        Eigen::Matrix<double, nv, 1> a;
        unpack_and_run(xi, a, out);
      },
      x, dlambda, step);
  return worst_qdd;
}

}  // namespace

TEST_GROUP(CassieDynamicsAutoDiff){};

TEST(CassieDynamicsAutoDiff, BiasDerivativesMatchCentralFiniteDifferences) {
  CassieFullModel model;
  CHECK(make_cassie_full_model(model) == ModelStatus::kOk);
  static TreeKinematics<ADh, 17> kin;
  static RneaWorkspace<ADh, 17> ws;
  std::mt19937 rng(12);
  double worst = 0.0;
  for (int trial = 0; trial < 5; ++trial) {
    Eigen::Matrix<double, 23, 1> q;
    Eigen::Matrix<double, 22, 1> v;
    dynamics_test::random_cassie_state<CassieModelKind::kFull>(rng, q, v);
    Eigen::Matrix<ADh, 23, 1> q_ad;
    Eigen::Matrix<ADh, 22, 1> v_ad, h_ad;
    for (int i = 0; i < 23; ++i) q_ad(i) = ADh(q(i), kFullInputs, i);
    for (int i = 0; i < 22; ++i) v_ad(i) = ADh(v(i), kFullInputs, 23 + i);
    CHECK(compute_kinematics(model, q_ad, v_ad, kin) == KinematicsStatus::kOk);
    bias_forces(model, kin, h_ad, ws);
    Eigen::Matrix<double, 22, kFullInputs> J;
    for (int r = 0; r < 22; ++r) J.row(r) = h_ad(r).derivatives().transpose();
    Eigen::Matrix<double, kFullInputs, 1> x;
    x << q, v;
    worst = std::fmax(worst, worst_fd_error<22, kFullInputs>(
                                 [&](const Eigen::Matrix<double, kFullInputs, 1>& xi, Eigen::Matrix<double, 22, 1>& h) {
                                   bias_double(model, xi.head<23>(), xi.tail<22>(), h);
                                 },
                                 x, J, 1e-6));
  }
  std::printf("\n[AD dh/d(q,v)] worst relative error vs central FD %.3g\n", worst);
  CHECK(worst < 1e-6);
}

TEST(CassieDynamicsAutoDiff, FullModelForwardDynamicsJacobianMatchesCentralFiniteDifferences) {
  double worst_lambda = 0.0;
  const double worst_qdd =
      check_forward_dynamics_jacobian<28, CassieModelKind::kFull, CassieDomain::kDoubleSupport>(3, worst_lambda);
  std::printf("\n[AD full DS] worst relative error vs central FD: qdd %.3g, lambda %.3g\n", worst_qdd, worst_lambda);
  CHECK(worst_qdd < 1e-6);
  CHECK(worst_lambda < 1e-6);
  const double worst_ss =
      check_forward_dynamics_jacobian<28, CassieModelKind::kFull, CassieDomain::kSingleSupportLeft>(4, worst_lambda);
  CHECK(worst_ss < 1e-6);
  CHECK(worst_lambda < 1e-6);
}

TEST(CassieDynamicsAutoDiff, SimpleModelForwardDynamicsJacobianMatchesCentralFiniteDifferences) {
  double worst_lambda = 0.0;
  const double worst_qdd =
      check_forward_dynamics_jacobian<9, CassieModelKind::kSimple, CassieDomain::kSingleSupportRight>(5, worst_lambda);
  std::printf("\n[AD simple SS] worst relative error vs central FD: qdd %.3g, lambda %.3g\n", worst_qdd, worst_lambda);
  CHECK(worst_qdd < 1e-6);
  CHECK(worst_lambda < 1e-6);
}
