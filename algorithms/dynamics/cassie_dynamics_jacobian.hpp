#pragma once
// Forward-mode automatic differentiation of Cassie's constrained dynamics (cassie_dynamics.hpp)
// for the gait optimizer: ∂q̈/∂x and ∂λ/∂x with x = (q, v, u) (nq + nv + 10 inputs), using Eigen's
// AutoDiffScalar with a FIXED-size derivative vector of kChunk directions.
//
// Why chunks: Eigen refuses fixed-size objects above EIGEN_STACK_ALLOCATION_LIMIT (128 KiB); a
// 22 × 22 mass matrix of AutoDiffScalars carrying all 55 directions would be 217 KiB. The inputs are
// therefore seeded kChunk at a time (ForwardDiff-style chunking): pass c seeds the unit directions of
// inputs c·kChunk … c·kChunk + kChunk − 1 and reads those Jacobian columns. kChunk ≤ 32 keeps every
// object of the full model under the limit; 28 covers the full model's 55 inputs in two passes.
// Derivatives with respect to the quaternion entries q[3..6] are those of the function as written
// (the quaternion is normalised inside, so the derivative along q_quat itself is zero).
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "algorithms/dynamics/cassie_dynamics.hpp"

namespace dynamics {

template <int kChunk, CassieModelKind kKind, CassieDomain kDomain>
struct CassieDynamicsJacobianWorkspace {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, kChunk, 1>>;
  static constexpr int kNq = CassieModelTraits<kKind>::kNq;
  static constexpr int kNv = CassieModelTraits<kKind>::kNv;
  static constexpr int kNc = cassie_domain_rows(kDomain);
  CassieDynamicsWorkspace<AD, kKind, kDomain> dynamics;
  Eigen::Matrix<AD, kNq, 1> q;
  Eigen::Matrix<AD, kNv, 1> v;
  Eigen::Matrix<AD, kCassieNumMotors, 1> u;
  Eigen::Matrix<AD, kNv, 1> qdd;
  Eigen::Matrix<AD, kNc, 1> lambda;
};

// q̈, λ and their Jacobians with respect to x = [q; v; u] (columns in that order).
template <int kChunk, CassieModelKind kKind, CassieDomain kDomain>
CassieDynamicsStatus cassie_forward_dynamics_jacobian(
    const CassieModel<kKind>& model, const CassieConstraintGeometry& geometry, const cassie::SpringConfig& springs,
    const Eigen::Matrix<double, CassieModelTraits<kKind>::kNq, 1>& q,
    const Eigen::Matrix<double, CassieModelTraits<kKind>::kNv, 1>& v,
    const Eigen::Matrix<double, kCassieNumMotors, 1>& u_Nm, Eigen::Matrix<double, CassieModelTraits<kKind>::kNv, 1>& qdd,
    Eigen::Matrix<double, cassie_domain_rows(kDomain), 1>& lambda,
    Eigen::Matrix<double, CassieModelTraits<kKind>::kNv,
                  CassieModelTraits<kKind>::kNq + CassieModelTraits<kKind>::kNv + kCassieNumMotors>& dqdd_dx,
    Eigen::Matrix<double, cassie_domain_rows(kDomain),
                  CassieModelTraits<kKind>::kNq + CassieModelTraits<kKind>::kNv + kCassieNumMotors>& dlambda_dx,
    CassieDynamicsJacobianWorkspace<kChunk, kKind, kDomain>& ws) {
  using Ws = CassieDynamicsJacobianWorkspace<kChunk, kKind, kDomain>;
  using Derivatives = Eigen::Matrix<double, kChunk, 1>;
  constexpr int kNq = Ws::kNq, kNv = Ws::kNv, kNc = Ws::kNc;
  constexpr int kInputs = kNq + kNv + kCassieNumMotors;
  constexpr int kPasses = (kInputs + kChunk - 1) / kChunk;
  for (int pass = 0; pass < kPasses; ++pass) {
    const int first = pass * kChunk;
    auto seed = [first](typename Ws::AD& x, double value, int input) {
      x.value() = value;
      x.derivatives() = Derivatives::Zero();
      if (input >= first && input < first + kChunk) x.derivatives()(input - first) = 1.0;
    };
    for (int i = 0; i < kNq; ++i) seed(ws.q(i), q(i), i);
    for (int i = 0; i < kNv; ++i) seed(ws.v(i), v(i), kNq + i);
    for (int i = 0; i < kCassieNumMotors; ++i) seed(ws.u(i), u_Nm(i), kNq + kNv + i);
    const CassieDynamicsStatus status =
        cassie_forward_dynamics<typename Ws::AD, kKind, kDomain>(model, geometry, springs, ws.q, ws.v, ws.u, ws.qdd,
                                                                 ws.lambda, ws.dynamics);
    if (status != CassieDynamicsStatus::kOk) return status;
    const int columns = (kInputs - first) < kChunk ? (kInputs - first) : kChunk;
    for (int r = 0; r < kNv; ++r) {
      qdd(r) = ws.qdd(r).value();
      for (int c = 0; c < columns; ++c) dqdd_dx(r, first + c) = ws.qdd(r).derivatives()(c);
    }
    for (int r = 0; r < kNc; ++r) {
      lambda(r) = ws.lambda(r).value();
      for (int c = 0; c < columns; ++c) dlambda_dx(r, first + c) = ws.lambda(r).derivatives()(c);
    }
  }
  return CassieDynamicsStatus::kOk;
}

}  // namespace dynamics
