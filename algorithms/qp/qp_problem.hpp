#pragma once
// Data types of the dense convex QP
//
//     minimise    ½ xᵀ H x + gᵀ x
//     subject to  lower  ≤ x     ≤ upper        (box, one pair per variable)
//                 b_lower ≤ A x  ≤ b_upper      (general rows, two-sided)
//
// with H symmetric positive definite. Any bound may be infinite (−∞ for a lower bound, +∞ for an
// upper one) to switch that side off; an equal pair (lower = upper) is an equality. N (variables)
// and M (general rows) are template parameters, so every array is fixed-size and static. The
// solver is in qp_dual_active_set.hpp; these types are what a caller keeps and passes.
//
// Sign convention of the multipliers (the one the KKT conditions are written in):
//     H x + g − Aᵀ λ − μ = 0,
//     μ_i ≥ 0 where x_i = lower_i,  μ_i ≤ 0 where x_i = upper_i,  μ_i = 0 where neither is active,
//     λ_j ≥ 0 where (Ax)_j = b_lower_j, λ_j ≤ 0 where (Ax)_j = b_upper_j, λ_j = 0 otherwise.
#include <Eigen/Core>
#include <cstdint>

namespace qp {

enum class QpStatus : uint8_t {
  kOptimal,         // x and the multipliers satisfy the KKT conditions (to the tolerances)
  kIterationLimit,  // config.max_iterations active-set changes were not enough (see the solver)
  kInfeasible,      // the constraints have no common point (detected by the dual method)
  kNotConvex,       // H is not (numerically) positive definite: its Cholesky factorisation failed
  kInvalidInput,    // a non-finite H, g or A; a NaN bound; lower > upper; lower = +∞; upper = −∞;
                    // a negative or non-finite tolerance in QpConfig
};

constexpr const char* qp_status_name(QpStatus status) {
  switch (status) {
    case QpStatus::kOptimal:
      return "optimal";
    case QpStatus::kIterationLimit:
      return "iteration limit";
    case QpStatus::kInfeasible:
      return "infeasible";
    case QpStatus::kNotConvex:
      return "not convex";
    case QpStatus::kInvalidInput:
      return "invalid input";
  }
  return "?";
}

struct QpConfig {
  // Bound on the number of active-set changes (adds + drops) of the dual iteration; the solver's
  // only iterative loop with a data-dependent trip count runs at most this many times (+1).
  int max_iterations = 200;
  // A constraint counts as violated when its residual, divided by the norm of its normal, is below
  // −feasibility_tolerance · (1 + |bound| / ‖normal‖). Rounding at the optimum is ~1e-15·scale.
  double feasibility_tolerance = 1e-11;
  // A constraint normal n is linearly dependent on the active ones when the part of L⁻¹n outside
  // their span is shorter than dependence_tolerance · ‖L⁻¹n‖ (H = L Lᵀ).
  double dependence_tolerance = 1e-10;
  // The Cholesky factorisation fails (kNotConvex) when a pivot is ≤ pivot_tolerance · max_i H_ii.
  double pivot_tolerance = 1e-13;
};

// One constraint: a side of a variable's box or of a general row.
struct QpConstraintId {
  enum class Kind : uint8_t { kBound, kRow };
  enum class Side : uint8_t { kLower, kUpper };
  Kind kind = Kind::kBound;
  Side side = Side::kLower;
  int16_t index = 0;  // variable index (kBound) or row index (kRow)
};

// The active set of a solution, in the order it was built. The caller keeps it in its State and
// hands it back for a hot start; at most N constraints can be active (they are independent).
template <int N, int M>
struct QpActiveSet {
  int count = 0;
  QpConstraintId ids[N];
};

template <int N, int M>
struct QpProblem {
  static_assert(N >= 1 && N <= 1000, "QP size out of range");
  static_assert(M >= 0 && M <= 1000, "QP size out of range");
  Eigen::Matrix<double, N, N> H;  // symmetric positive definite; the solver uses (H + Hᵀ)/2
  Eigen::Matrix<double, N, 1> g;
  Eigen::Matrix<double, N, 1> lower;  // −∞ allowed
  Eigen::Matrix<double, N, 1> upper;  // +∞ allowed
  Eigen::Matrix<double, M, N> A;
  Eigen::Matrix<double, M, 1> b_lower;  // −∞ allowed
  Eigen::Matrix<double, M, 1> b_upper;  // +∞ allowed
};

template <int N, int M>
struct QpSolution {
  QpStatus status = QpStatus::kInvalidInput;
  Eigen::Matrix<double, N, 1> x;
  Eigen::Matrix<double, N, 1> bound_multiplier;  // μ, signed as in the header comment
  Eigen::Matrix<double, M, 1> row_multiplier;    // λ, signed as in the header comment
  double objective = 0.0;                        // ½ xᵀ H x + gᵀ x at the returned x
  QpActiveSet<N, M> active_set;
  int iterations = 0;          // active-set changes of the dual iteration (bounded by config)
  int warm_start_changes = 0;  // adds + drops spent installing the hot-start active set (≤ 2N)
};

}  // namespace qp
