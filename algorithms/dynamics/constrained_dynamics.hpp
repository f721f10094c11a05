#pragma once
// Constrained forward dynamics and the perfectly inelastic impact map for a system with kNc
// holonomic constraints, given D(q), the constraint Jacobian J(q) and J̇(q, q̇) q̇.
//
// Forward dynamics (paper eq. eom): with r = B u + F_spring − h(q, q̇), solve the KKT system
//   [ D  −Jᵀ ] [ q̈ ]   [  r     ]
//   [ J   0  ] [ λ  ] = [ −J̇ q̇  ]
// by the range-space method: D = L Lᵀ (Cholesky), Y = L⁻¹ Jᵀ, z = L⁻¹ r, then the Schur complement
//   (J D⁻¹ Jᵀ) λ = −J̇ q̇ − J D⁻¹ r,   J D⁻¹ Jᵀ = Yᵀ Y,   J D⁻¹ r = Yᵀ z,
// and q̈ = D⁻¹ (r + Jᵀ λ) = L⁻ᵀ (z + Y λ). λ is the constraint force of eq. eom (Jᵀ λ enters the
// equations of motion with a plus sign).
//
// Impact map (perfectly inelastic, Grizzle et al. 2014; Hurmuzlu & Marghitu 1994): the impulse Λ
// makes the post-impact constraint velocity zero while q is continuous,
//   D (q̇⁺ − q̇⁻) = Jᵀ Λ,   J q̇⁺ = 0   ⇒   (J D⁻¹ Jᵀ) Λ = −J q̇⁻,   q̇⁺ = q̇⁻ + D⁻¹ Jᵀ Λ.
// q̇⁺ is the D-orthogonal projection of q̇⁻ onto the null space of J, so kinetic energy drops by
// exactly ½ (q̇⁺ − q̇⁻)ᵀ D (q̇⁺ − q̇⁻) ≥ 0.
//
// Failure modes are reported, never NaN: a mass matrix that is not positive definite, or a
// constraint Jacobian without full row rank (J D⁻¹ Jᵀ singular).
#include <Eigen/Core>

#include "algorithms/dynamics/dense_cholesky.hpp"

namespace dynamics {

enum class ConstrainedDynamicsStatus { kOk, kMassMatrixNotPositiveDefinite, kConstraintsRankDeficient };

template <typename S, int Nv, int Nc>
struct ConstrainedDynamicsWorkspace {
  Eigen::Matrix<S, Nv, Nv> L;   // Cholesky factor of D (lower triangle)
  Eigen::Matrix<S, Nv, Nc> Y;   // L⁻¹ Jᵀ
  Eigen::Matrix<S, Nv, 1> z;    // L⁻¹ r
  Eigen::Matrix<S, Nc, Nc> A;   // J D⁻¹ Jᵀ, then its Cholesky factor
  Eigen::Matrix<S, Nc, 1> b;
};

// q̈ and λ of the KKT system above. `D` is only read.
template <typename S, int Nv, int Nc>
ConstrainedDynamicsStatus constrained_forward_dynamics(
    const Eigen::Matrix<S, Nv, Nv>& D, const Eigen::Matrix<S, Nv, 1>& r,
    const Eigen::Matrix<S, Nc, Nv>& J, const Eigen::Matrix<S, Nc, 1>& Jdot_qdot,
    Eigen::Matrix<S, Nv, 1>& qdd, Eigen::Matrix<S, Nc, 1>& lambda,
    ConstrainedDynamicsWorkspace<S, Nv, Nc>& ws) {
  ws.L = D;
  if (cholesky_factor(ws.L) != CholeskyStatus::kOk) {
    return ConstrainedDynamicsStatus::kMassMatrixNotPositiveDefinite;
  }
  ws.Y = J.transpose();
  solve_lower(ws.L, ws.Y);
  ws.z = r;
  solve_lower(ws.L, ws.z);
  ws.A.noalias() = ws.Y.transpose().lazyProduct(ws.Y);
  ws.b = -Jdot_qdot;
  ws.b.noalias() -= ws.Y.transpose().lazyProduct(ws.z);
  if (cholesky_factor(ws.A) != CholeskyStatus::kOk) {
    return ConstrainedDynamicsStatus::kConstraintsRankDeficient;
  }
  solve_lower(ws.A, ws.b);
  solve_lower_transpose(ws.A, ws.b);
  lambda = ws.b;
  qdd = ws.z;
  qdd.noalias() += ws.Y.lazyProduct(lambda);
  solve_lower_transpose(ws.L, qdd);
  return ConstrainedDynamicsStatus::kOk;
}

// Unconstrained forward dynamics q̈ = D⁻¹ r (the kNc = 0 case, e.g. flight).
template <typename S, int Nv>
ConstrainedDynamicsStatus unconstrained_forward_dynamics(const Eigen::Matrix<S, Nv, Nv>& D,
                                                         const Eigen::Matrix<S, Nv, 1>& r,
                                                         Eigen::Matrix<S, Nv, 1>& qdd,
                                                         Eigen::Matrix<S, Nv, Nv>& L_workspace) {
  L_workspace = D;
  if (cholesky_factor(L_workspace) != CholeskyStatus::kOk) {
    return ConstrainedDynamicsStatus::kMassMatrixNotPositiveDefinite;
  }
  qdd = r;
  solve_lower(L_workspace, qdd);
  solve_lower_transpose(L_workspace, qdd);
  return ConstrainedDynamicsStatus::kOk;
}

// Post-impact velocity q̇⁺ and impulse Λ [N s, or N m s for moment rows] (see the file comment).
template <typename S, int Nv, int Nc>
ConstrainedDynamicsStatus inelastic_impact(const Eigen::Matrix<S, Nv, Nv>& D,
                                           const Eigen::Matrix<S, Nc, Nv>& J,
                                           const Eigen::Matrix<S, Nv, 1>& qd_minus,
                                           Eigen::Matrix<S, Nv, 1>& qd_plus,
                                           Eigen::Matrix<S, Nc, 1>& impulse,
                                           ConstrainedDynamicsWorkspace<S, Nv, Nc>& ws) {
  ws.L = D;
  if (cholesky_factor(ws.L) != CholeskyStatus::kOk) {
    return ConstrainedDynamicsStatus::kMassMatrixNotPositiveDefinite;
  }
  ws.Y = J.transpose();
  solve_lower(ws.L, ws.Y);
  ws.A.noalias() = ws.Y.transpose().lazyProduct(ws.Y);
  ws.b.noalias() = -J.lazyProduct(qd_minus);
  if (cholesky_factor(ws.A) != CholeskyStatus::kOk) {
    return ConstrainedDynamicsStatus::kConstraintsRankDeficient;
  }
  solve_lower(ws.A, ws.b);
  solve_lower_transpose(ws.A, ws.b);
  impulse = ws.b;
  ws.z.noalias() = ws.Y.lazyProduct(impulse);
  solve_lower_transpose(ws.L, ws.z);
  qd_plus = qd_minus + ws.z;
  return ConstrainedDynamicsStatus::kOk;
}

}  // namespace dynamics
