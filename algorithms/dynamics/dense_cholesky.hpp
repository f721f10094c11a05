#pragma once
// Fixed-size dense Cholesky factorisation A = L Lᵀ with triangular solves, templated on the scalar
// so it can be differentiated with AutoDiffScalar. Fixed loop bounds, no heap, no pivoting (A is a
// mass matrix or a constraint Schur complement J D⁻¹ Jᵀ: symmetric positive definite when the
// model is physical and the constraints are independent).
//
// A pivot d_k = A_kk − Σ_{j<k} L_kj² must exceed `relative_tolerance` × max_k |A_kk| (and be > 0);
// otherwise the matrix is reported as not positive definite (singular mass matrix or redundant
// constraints) instead of producing NaNs.
#include <Eigen/Core>
#include <cmath>

#include "algorithms/dynamics/scalar_value.hpp"

namespace dynamics {

enum class CholeskyStatus { kOk, kNotPositiveDefinite };

// Factors the lower triangle of `A` in place into L (the strict upper triangle is left untouched).
template <typename S, int N>
CholeskyStatus cholesky_factor(Eigen::Matrix<S, N, N>& A, double relative_tolerance = 1e-13) {
  using std::sqrt;
  double scale = 0.0;
  for (int k = 0; k < N; ++k) {
    const double a = std::abs(static_cast<double>(value_of(A(k, k))));
    if (a > scale) scale = a;
  }
  const double threshold = relative_tolerance * scale;
  for (int k = 0; k < N; ++k) {
    S d = A(k, k);
    for (int j = 0; j < k; ++j) d -= A(k, j) * A(k, j);
    if (!(value_of(d) > threshold) || !(value_of(d) > 0.0)) return CholeskyStatus::kNotPositiveDefinite;
    const S l_kk = sqrt(d);
    A(k, k) = l_kk;
    for (int i = k + 1; i < N; ++i) {
      S s = A(i, k);
      for (int j = 0; j < k; ++j) s -= A(i, j) * A(k, j);
      A(i, k) = s / l_kk;
    }
  }
  return CholeskyStatus::kOk;
}

// Solves L Y = X in place (X overwritten by Y), L the lower triangle of `L`.
template <typename S, int N, int M>
void solve_lower(const Eigen::Matrix<S, N, N>& L, Eigen::Matrix<S, N, M>& X) {
  for (int c = 0; c < M; ++c) {
    for (int i = 0; i < N; ++i) {
      S s = X(i, c);
      for (int j = 0; j < i; ++j) s -= L(i, j) * X(j, c);
      X(i, c) = s / L(i, i);
    }
  }
}

// Solves Lᵀ Y = X in place.
template <typename S, int N, int M>
void solve_lower_transpose(const Eigen::Matrix<S, N, N>& L, Eigen::Matrix<S, N, M>& X) {
  for (int c = 0; c < M; ++c) {
    for (int i = N - 1; i >= 0; --i) {
      S s = X(i, c);
      for (int j = i + 1; j < N; ++j) s -= L(j, i) * X(j, c);
      X(i, c) = s / L(i, i);
    }
  }
}

}  // namespace dynamics
