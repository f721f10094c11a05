// Fixed-size Cholesky (algorithms/dynamics/dense_cholesky.hpp) against independent references:
// Eigen's LLT for the factor, A x = b for the two triangular solves, a hand-made matrix that is
// positive definite only up to a chosen pivot for the status, and central differences for the
// derivative carried by AutoDiffScalar.
#include <Eigen/Cholesky>
#include <Eigen/QR>
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <random>
#include <unsupported/Eigen/AutoDiff>

#include "algorithms/dynamics/dense_cholesky.hpp"

#include "CppUTest/TestHarness.h"

using namespace dynamics;

namespace {

constexpr int kN = 6;
using Mat = Eigen::Matrix<double, kN, kN>;
using Vec = Eigen::Matrix<double, kN, 1>;

// A random symmetric positive definite matrix with condition number ~1e3 (eigenvalues 1 … 1e3).
Mat random_spd(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Mat G;
  for (int i = 0; i < kN; ++i)
    for (int j = 0; j < kN; ++j) G(i, j) = u(rng);
  const Eigen::HouseholderQR<Mat> qr(G);
  const Mat Q = qr.householderQ();
  Vec lambda;
  for (int i = 0; i < kN; ++i) lambda(i) = std::pow(10.0, 3.0 * i / (kN - 1));
  return Q * lambda.asDiagonal() * Q.transpose();
}

// x = A⁻¹ b through the factor: L y = b, Lᵀ x = y.
template <typename S>
Eigen::Matrix<S, kN, 1> solve(Eigen::Matrix<S, kN, kN> A, Eigen::Matrix<S, kN, 1> b) {
  CHECK(cholesky_factor(A) == CholeskyStatus::kOk);
  solve_lower(A, b);
  solve_lower_transpose(A, b);
  return b;
}

}  // namespace

TEST_GROUP(DenseCholesky){};

TEST(DenseCholesky, FactorEqualsEigensLltAndSolvesTheSystem) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const Mat A = random_spd(rng);
    Mat F = A;
    CHECK(cholesky_factor(F) == CholeskyStatus::kOk);
    const Mat L = F.triangularView<Eigen::Lower>();
    const Mat L_ref = Eigen::LLT<Mat>(A).matrixL();
    CHECK((L - L_ref).cwiseAbs().maxCoeff() < 1e-12 * A.cwiseAbs().maxCoeff());
    // The strict upper triangle is left as it was (callers keep data there).
    for (int i = 0; i < kN; ++i)
      for (int j = i + 1; j < kN; ++j) DOUBLES_EQUAL(A(i, j), F(i, j), 0.0);
    Vec b;
    for (int i = 0; i < kN; ++i) b(i) = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
    const Vec x = solve<double>(A, b);
    CHECK((A * x - b).cwiseAbs().maxCoeff() < 1e-10);
  }
}

TEST(DenseCholesky, SolvesSeveralRightHandSidesAtOnce) {
  std::mt19937 rng(11);
  const Mat A = random_spd(rng);
  Mat F = A;
  CHECK(cholesky_factor(F) == CholeskyStatus::kOk);
  Eigen::Matrix<double, kN, 3> B = Eigen::Matrix<double, kN, 3>::Random();
  const Eigen::Matrix<double, kN, 3> B0 = B;
  solve_lower(F, B);
  solve_lower_transpose(F, B);
  CHECK((A * B - B0).cwiseAbs().maxCoeff() < 1e-10);
}

// A 3×3 matrix whose pivots are 4, 9 and d. d > 0 factors; d = 0, d < 0 and a d below the
// relative tolerance (1e-13 of the largest diagonal entry) are reported, not turned into NaN.
TEST(DenseCholesky, ReportsMatricesThatAreNotPositiveDefinite) {
  using M3 = Eigen::Matrix3d;
  auto status = [](double d) {
    M3 A;
    A << 4, 2, 0, 2, 10, 3, 0, 3, 1 + d;  // pivots 4, 9, then 1 + d − 1 = d
    return cholesky_factor(A);
  };
  CHECK(status(1e-3) == CholeskyStatus::kOk);
  CHECK(status(0.0) == CholeskyStatus::kNotPositiveDefinite);
  CHECK(status(-0.5) == CholeskyStatus::kNotPositiveDefinite);
  CHECK(status(1e-14) == CholeskyStatus::kNotPositiveDefinite);  // below 1e-13 × 10
  M3 zero = M3::Zero();
  CHECK(cholesky_factor(zero) == CholeskyStatus::kNotPositiveDefinite);
}

TEST(DenseCholesky, NanOrInfEntriesAreReportedNotFactored) {
  std::mt19937 rng(3);
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    for (int where = 0; where < kN; ++where) {
      Mat A = random_spd(rng);
      A(where, where) = bad;
      CHECK(cholesky_factor(A) == CholeskyStatus::kNotPositiveDefinite);
      Mat B = random_spd(rng);
      B(kN - 1, where) = B(where, kN - 1) = std::numeric_limits<double>::quiet_NaN();
      CHECK(cholesky_factor(B) == CholeskyStatus::kNotPositiveDefinite);
    }
  }
}

// The constrained dynamics are differentiated through this factorisation (the gait optimizer's
// Jacobians): d/dt of x(t) = A(t)⁻¹ b(t) from AutoDiffScalar against central differences.
TEST(DenseCholesky, AutoDiffDerivativeOfTheSolveMatchesFiniteDifferences) {
  using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;
  std::mt19937 rng(5);
  const Mat A0 = random_spd(rng);
  const Mat A1 = random_spd(rng);  // A(t) = A0 + t A1 stays positive definite for t ≥ 0
  const Vec b0 = Vec::Random(), b1 = Vec::Random();
  const double t = 0.3;
  Eigen::Matrix<AD, kN, kN> A;
  Eigen::Matrix<AD, kN, 1> b;
  for (int i = 0; i < kN; ++i) {
    b(i) = AD(b0(i) + t * b1(i), Eigen::Matrix<double, 1, 1>(b1(i)));
    for (int j = 0; j < kN; ++j) A(i, j) = AD(A0(i, j) + t * A1(i, j), Eigen::Matrix<double, 1, 1>(A1(i, j)));
  }
  const Eigen::Matrix<AD, kN, 1> x = solve<AD>(A, b);
  const double h = 1e-6;
  const Vec xp = solve<double>(A0 + (t + h) * A1, b0 + (t + h) * b1);
  const Vec xm = solve<double>(A0 + (t - h) * A1, b0 + (t - h) * b1);
  const Vec x_ref = solve<double>(A0 + t * A1, b0 + t * b1);
  for (int i = 0; i < kN; ++i) {
    DOUBLES_EQUAL(x_ref(i), x(i).value(), 1e-12);
    DOUBLES_EQUAL((xp(i) - xm(i)) / (2 * h), x(i).derivatives()(0), 1e-6);
  }
}
