// The tape (gaits/optimizer/ad_tape.hpp) against independent references: its Jacobians against
// central differences of the functors evaluated in double, on every block of both models' gait
// NLPs; its Hessians against closed-form second derivatives of elementary functions and against
// central differences of the gradient (Block::hessian_columns, the generic fallback) on every
// nonlinear block.
#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "gaits/optimizer/gait_problem.hpp"
#include "gaits/optimizer/ad_tape.hpp"
#include "gaits/optimizer/nlp_blocks.hpp"
#include "tests/support/test_harness_plugins.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using gaits::opt::Block;
using gaits::opt::CassieModelKind;

// φ = μ0 (z0 z1 sin z2 + z0 / z1) + μ1 (atan2(z1, z0) + sqrt(z0² + z2²) exp z2)
//   + μ2 (asin(0.3 z2) − acos(0.2 z0) z1 + cos(z0) log(z1) + |z2| z0): every operation of the tape.
struct Elementary {
  static constexpr int kN = 3, kM = 3;
  template <class S>
  void operator()(const S* z, S* f) const {
    using std::abs, std::acos, std::asin, std::atan2, std::cos, std::exp, std::log, std::sin, std::sqrt;
    f[0] = z[0] * z[1] * sin(z[2]) + z[0] / z[1];
    f[1] = atan2(z[1], z[0]) + sqrt(z[0] * z[0] + z[2] * z[2]) * exp(z[2]);
    f[2] = asin(0.3 * z[2]) - acos(0.2 * z[0]) * z[1] + cos(z[0]) * log(z[1]) + abs(z[2]) * z[0] - 2.0 / z[1] + (1.0 - z[0]);
  }
};

// The same φ's Hessian in closed form, differentiated by hand term by term.
void elementary_hessian(const double* z, const double* mu, double H[3][3]) {
  const double x = z[0], y = z[1], w = z[2];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) H[i][j] = 0.0;
  // f0 = x y sin w + x / y
  H[0][1] += mu[0] * (std::sin(w) - 1.0 / (y * y));
  H[0][2] += mu[0] * y * std::cos(w);
  H[1][1] += mu[0] * 2.0 * x / (y * y * y);
  H[1][2] += mu[0] * x * std::cos(w);
  H[2][2] += mu[0] * -x * y * std::sin(w);
  // f1 = atan2(y, x) + r e^w, r = sqrt(x² + w²)
  const double q = x * x + y * y, r = std::sqrt(x * x + w * w), e = std::exp(w);
  H[0][0] += mu[1] * (2.0 * x * y / (q * q) + e * w * w / (r * r * r));
  H[0][1] += mu[1] * (y * y - x * x) / (q * q);
  H[1][1] += mu[1] * -2.0 * x * y / (q * q);
  H[0][2] += mu[1] * e * (x / r - x * w / (r * r * r));
  H[2][2] += mu[1] * e * (r + 2.0 * w / r + x * x / (r * r * r));
  // f2 = asin(0.3 w) − acos(0.2 x) y + cos x log y + |w| x − 2 / y + 1 − x
  const double a = 0.3 * w, c = 0.2 * x;
  H[2][2] += mu[2] * 0.09 * a / std::pow(1.0 - a * a, 1.5);
  H[0][0] += mu[2] * (0.04 * c / std::pow(1.0 - c * c, 1.5) * y - std::cos(x) * std::log(y));
  H[0][1] += mu[2] * (0.2 / std::sqrt(1.0 - c * c) - std::sin(x) / y);
  H[1][1] += mu[2] * (-std::cos(x) / (y * y) - 4.0 / (y * y * y));
  H[0][2] += mu[2] * (w < 0.0 ? -1.0 : 1.0);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < i; ++j) H[i][j] = H[j][i];
}

struct Linear {
  static constexpr int kN = 2, kM = 3;
  template <class S>
  void operator()(const S* z, S* f) const {
    f[0] = S(4.0);
    f[1] = z[0];
    f[2] = 3.0 * z[0] - z[1] / 2.0;
  }
};

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v) m = std::max(m, std::fabs(x));
  return m;
}

// Small grids (DS 2 / SS 2 intervals) contain every block kind of the NLP.
gaits::opt::GaitSettings small_grid_settings(CassieModelKind kind) {
  gaits::opt::GaitSettings st = gaits::opt::default_gait_settings(kind);
  st.ds_intervals = 2;
  st.ss_intervals = 2;
  return st;
}

// The NLP's initial point, every variable moved by up to ±0.02.
std::vector<double> perturbed_start(const gaits::opt::BlockNlp& nlp, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> x = nlp.x0;
  for (double& xi : x) xi += 0.02 * u(rng);
  return x;
}

// f = 2 z0 z1 + 3 z1 through a chain of operations that fold.
struct Folded {
  static constexpr int kN = 2, kM = 1;
  template <class S>
  void operator()(const S* z, S* f) const {
    const S zero(0.0), one(1.0);
    f[0] = (2.0 * z[0] * one + zero) * (z[1] + 0.0) + 3.0 * z[1] * 1.0 + z[0] * 0.0 - zero * z[1];
  }
};

}  // namespace

TEST_GROUP(AdTape){};

// All three columns in one group (K = 8 ≥ 3) and one column per group (K = 1, three pairs of
// sweeps over the same recording) equal the closed form.
TEST(AdTape, ElementaryFunctionsMatchTheClosedForm) {
  const double points[3][3] = {{0.7, 1.3, 0.4}, {-0.5, 2.1, -0.8}, {1.9, 0.6, 1.1}};
  const double mu[3] = {1.5, -0.7, 2.3};
  for (const auto& z : points) {
    double H_ref[3][3];
    elementary_hessian(z, mu, H_ref);
    double H8[9], H1[9];
    gaits::opt::hessian_columns<8>(Elementary{}, z, mu, 3, H8, 3);
    gaits::opt::hessian_columns<1>(Elementary{}, z, mu, 3, H1, 3);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) {
        DOUBLES_EQUAL(H_ref[i][j], H8[i * 3 + j], 1e-12 * (1.0 + std::fabs(H_ref[i][j])));
        DOUBLES_EQUAL(H_ref[i][j], H1[i * 3 + j], 1e-12 * (1.0 + std::fabs(H_ref[i][j])));
      }
    }
  }
}

// Outputs that are constants (no tape node) or inputs themselves are handled.
TEST(AdTape, ConstantAndLinearOutputsHaveZeroHessian) {
  const double z[2] = {0.3, -0.2}, mu[3] = {1.0, 2.0, 3.0};
  double H[4] = {1, 1, 1, 1};
  gaits::opt::hessian_columns<8>(Linear{}, z, mu, 2, H, 2);
  for (double h : H) DOUBLES_EQUAL(0.0, h, 0.0);
}

// Constant folding: operations by an exact 0 or 1, adding 0, or on constants only, record no node,
// and what is recorded still differentiates to the closed form (c = 2 z0 z1 + 3 z1 through a chain
// of folded operations).
TEST(AdTape, FoldedOperationsRecordNothingAndKeepTheDerivatives) {
  using gaits::opt::TapeScalar;
  gaits::opt::Tape& tape = gaits::opt::ad_tape();
  tape.node.assign(1, {0, 0, 0.0, 0.0});
  tape.curvature.assign(1, {0.0, 0.0, 0.0});
  const TapeScalar z0 = TapeScalar::input(0.7), z1 = TapeScalar::input(-1.3);
  const size_t inputs = tape.node.size();
  const TapeScalar zero(0.0), one(1.0), two(2.0);
  CHECK_EQUAL(z0.node(), (z0 * 1.0).node());
  CHECK_EQUAL(z0.node(), (1.0 * z0).node());
  CHECK_EQUAL(z0.node(), (z0 + 0.0).node());
  CHECK_EQUAL(z0.node(), (0.0 + z0).node());
  CHECK_EQUAL(z0.node(), (z0 - 0.0).node());
  CHECK_EQUAL(z0.node(), (z0 / 1.0).node());
  CHECK_EQUAL(z0.node(), (z0 * one).node());
  CHECK_EQUAL(z0.node(), (zero + z0).node());
  CHECK_TRUE((z0 * 0.0).is_constant());
  CHECK_TRUE((zero * z1).is_constant());
  CHECK_TRUE((two * one + zero).is_constant());
  CHECK_EQUAL(inputs, tape.node.size());
  DOUBLES_EQUAL(0.0, (z0 * 0.0).value(), 0.0);
  CHECK_TRUE(std::isnan((TapeScalar(std::nan("")) * 0.0).value()));  // the value is still a · 0

  const double z[2] = {0.7, -1.3}, mu[1] = {1.0};
  double f[1], J[2], H[4];
  gaits::opt::value_and_jacobian<8>(Folded{}, z, f, J);
  DOUBLES_EQUAL(2.0 * 0.7 * -1.3 + 3.0 * -1.3, f[0], 1e-15);
  DOUBLES_EQUAL(2.0 * -1.3, J[0], 1e-15);
  DOUBLES_EQUAL(2.0 * 0.7 + 3.0, J[1], 1e-15);
  gaits::opt::hessian_columns<8>(Folded{}, z, mu, 2, H, 2);
  DOUBLES_EQUAL(0.0, H[0], 0.0);
  DOUBLES_EQUAL(2.0, H[1], 1e-15);
  DOUBLES_EQUAL(2.0, H[2], 1e-15);
  DOUBLES_EQUAL(0.0, H[3], 0.0);
}

// Every block of the gait NLPs at a perturbed initial point: the tape's Jacobian against central
// differences of f, step 1e-5 · max(1, |z_j|): the full model's f carries ≈ 1e-12 of rounding
// noise from its loop-closure solve, which a step of 1e-6 turns into 1e-6 errors in the difference.
template <CassieModelKind kKind>
void check_every_jacobian() {
  const test_support::ScopedAllowEigenHeap allow_heap;  // host-only NLP construction
  gaits::opt::GaitProblem<kKind> problem(small_grid_settings(kKind));
  const gaits::opt::BlockNlp& nlp = problem.nlp();
  std::mt19937 rng(23);
  const std::vector<double> x = perturbed_start(nlp, rng);
  int checked = 0;
  for (const std::unique_ptr<Block>& b : nlp.blocks) {
    const int n = static_cast<int>(b->vars.size()), m = static_cast<int>(b->rows.size());
    std::vector<double> z(n), f(m), f_plain(m), fp(m), fm(m), J(static_cast<size_t>(m * n));
    for (int i = 0; i < n; ++i) z[i] = x[b->vars[i]];
    b->evaluate(z.data(), f.data(), J.data());
    b->evaluate(z.data(), f_plain.data(), nullptr);
    for (int r = 0; r < m; ++r) DOUBLES_EQUAL(f_plain[r], f[r], 1e-12 * (1.0 + std::fabs(f_plain[r])));
    for (int j = 0; j < n; ++j) {
      const double zj = z[j], eps = 1e-5 * std::max(1.0, std::fabs(zj));
      z[j] = zj + eps;
      b->evaluate(z.data(), fp.data(), nullptr);
      z[j] = zj - eps;
      b->evaluate(z.data(), fm.data(), nullptr);
      z[j] = zj;
      for (int r = 0; r < m; ++r) {
        const double fd = (fp[r] - fm[r]) / (2.0 * eps), tape = J[static_cast<size_t>(r * n + j)];
        if (std::fabs(tape - fd) > 1e-6 * std::max(1.0, std::fabs(fd))) {
          FAIL_TEST(("block rows " + nlp.row_label[b->rows[0]] + ", row " + std::to_string(r) + " column " +
                     std::to_string(j) + ": tape " + std::to_string(tape) + " vs differences " + std::to_string(fd))
                        .c_str());
        }
      }
    }
    ++checked;
  }
  CHECK(checked > 50);
}

TEST(AdTape, JacobianEqualsFiniteDifferencesOnEverySimpleModelBlock) {
  check_every_jacobian<CassieModelKind::kSimple>();
}

TEST(AdTape, JacobianEqualsFiniteDifferencesOnEveryFullModelBlock) {
  check_every_jacobian<CassieModelKind::kFull>();
}

// Every block of the gait NLPs with a nonlinear part, at a perturbed initial point with random
// multipliers: the tape's columns against central differences of the tape's gradient (their error
// is ≈ 1e-10 relative: kHessianStep 1e-5).
template <CassieModelKind kKind>
void check_every_block() {
  // Host-only code: building the NLP allocates.
  const test_support::ScopedAllowEigenHeap allow_heap;
  gaits::opt::GaitProblem<kKind> problem(small_grid_settings(kKind));
  const gaits::opt::BlockNlp& nlp = problem.nlp();
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::vector<double> x = perturbed_start(nlp, rng);
  int checked = 0;
  for (const std::unique_ptr<Block>& b : nlp.blocks) {
    const int nl = b->n_nonlinear;
    if (nl == 0) continue;
    const int n = static_cast<int>(b->vars.size()), m = static_cast<int>(b->rows.size());
    std::vector<double> z(n), mu(m), H_tape(static_cast<size_t>(n * nl)), H_fd(static_cast<size_t>(n * nl));
    for (int i = 0; i < n; ++i) z[i] = x[b->vars[i]];
    for (double& mi : mu) mi = 10.0 * u(rng);
    b->hessian_columns(z.data(), mu.data(), H_tape.data());
    b->Block::hessian_columns(z.data(), mu.data(), H_fd.data());
    const double scale = std::max(1.0, max_abs(H_fd));
    for (size_t e = 0; e < H_fd.size(); ++e) {
      if (std::fabs(H_tape[e] - H_fd[e]) > 1e-6 * scale) {
        FAIL_TEST(("block rows " + nlp.row_label[b->rows[0]] + ": tape " + std::to_string(H_tape[e]) + " vs differences " +
                   std::to_string(H_fd[e]))
                      .c_str());
      }
    }
    ++checked;
  }
  CHECK(checked > 20);
}

TEST(AdTape, EqualsFiniteDifferencesOnEverySimpleModelBlock) { check_every_block<CassieModelKind::kSimple>(); }

TEST(AdTape, EqualsFiniteDifferencesOnEveryFullModelBlock) { check_every_block<CassieModelKind::kFull>(); }
