// Dual active-set QP solver: KKT conditions checked from the returned x and multipliers on random
// feasible problems of the estimator's size and of a 40×32 size; known optima built from chosen
// multipliers (degenerate active sets included); every status; hot start on drifting sequences.
// Every check is computed here from the problem data, independently of the solver's internals.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#include "algorithms/qp/qp_dual_active_set.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using qp::QpActiveSet;
using qp::QpConfig;
using qp::QpConstraintId;
using qp::QpProblem;
using qp::QpSolution;
using qp::QpStatus;
using qp::QpWorkspace;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kKktTol = 1e-9;

// 10 000 random problems per size in the plain build. The sanitised build (ASan + UBSan, -O1) is
// ~8× slower, so there the same generators run 2 500 per size: it checks memory and UB on the
// same code paths; the 10 000-problem KKT acceptance is the plain build's.
#if defined(__SANITIZE_ADDRESS__)
constexpr int kRandomProblems = 2500;
#else
constexpr int kRandomProblems = 10000;
#endif

class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit_(engine_); }
  double normal() { return normal_(engine_); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(engine_); }

 private:
  std::mt19937_64 engine_;
  std::uniform_real_distribution<double> unit_{0.0, 1.0};
  std::normal_distribution<double> normal_{0.0, 1.0};
};

// Worst violation of each KKT condition of the problem of qp_problem.hpp at (x, λ, μ):
//   stationarity     ‖H x + g − Aᵀλ − μ‖∞
//   primal           how far x lies outside the box and the rows' intervals
//   dual             wrong-signed multiplier on a side that is infinite (no constraint to push)
//   complementarity  max over sides of (multiplier pushing from that side) × (distance to it)
struct KktErrors {
  double stationarity = 0.0;
  double primal = 0.0;
  double dual = 0.0;
  double complementarity = 0.0;
  double worst() const {
    return std::fmax(std::fmax(stationarity, primal), std::fmax(dual, complementarity));
  }
  void include(const KktErrors& o) {
    stationarity = std::fmax(stationarity, o.stationarity);
    primal = std::fmax(primal, o.primal);
    dual = std::fmax(dual, o.dual);
    complementarity = std::fmax(complementarity, o.complementarity);
  }
};

void side_errors(double value, double lo, double hi, double multiplier, KktErrors* e) {
  if (std::isfinite(lo)) {
    e->primal = std::fmax(e->primal, lo - value);
    e->complementarity = std::fmax(e->complementarity, std::fmax(multiplier, 0.0) * std::fabs(value - lo));
  } else {
    e->dual = std::fmax(e->dual, multiplier);  // no lower side: must not push up
  }
  if (std::isfinite(hi)) {
    e->primal = std::fmax(e->primal, value - hi);
    e->complementarity = std::fmax(e->complementarity, std::fmax(-multiplier, 0.0) * std::fabs(hi - value));
  } else {
    e->dual = std::fmax(e->dual, -multiplier);
  }
}

template <int N, int M>
KktErrors kkt_errors(const QpProblem<N, M>& p, const Eigen::Matrix<double, N, 1>& x,
                     const Eigen::Matrix<double, N, 1>& mu, const Eigen::Matrix<double, M, 1>& lambda) {
  KktErrors e;
  for (int i = 0; i < N; ++i) {
    double s = p.g(i) - mu(i);
    for (int j = 0; j < N; ++j) s += p.H(i, j) * x(j);
    for (int j = 0; j < M; ++j) s -= p.A(j, i) * lambda(j);
    e.stationarity = std::fmax(e.stationarity, std::fabs(s));
    side_errors(x(i), p.lower(i), p.upper(i), mu(i), &e);
  }
  for (int j = 0; j < M; ++j) {
    double ax = 0.0;
    for (int i = 0; i < N; ++i) ax += p.A(j, i) * x(i);
    side_errors(ax, p.b_lower(j), p.b_upper(j), lambda(j), &e);
  }
  return e;
}

template <int N, int M>
KktErrors kkt_errors(const QpProblem<N, M>& p, const QpSolution<N, M>& s) {
  return kkt_errors(p, s.x, s.bound_multiplier, s.row_multiplier);
}

// Residual (≥ 0 when satisfied) of a constraint named by a QpConstraintId, from the problem data.
template <int N, int M>
double residual_of(const QpProblem<N, M>& p, const Eigen::Matrix<double, N, 1>& x, const QpConstraintId& c) {
  const bool upper = c.side == QpConstraintId::Side::kUpper;
  if (c.kind == QpConstraintId::Kind::kBound) {
    return upper ? p.upper(c.index) - x(c.index) : x(c.index) - p.lower(c.index);
  }
  double ax = 0.0;
  for (int i = 0; i < N; ++i) ax += p.A(c.index, i) * x(i);
  return upper ? p.b_upper(c.index) - ax : ax - p.b_lower(c.index);
}

// Random symmetric positive definite H = B Bᵀ/N + αI, eigenvalues roughly in [α, 4 + α].
template <int N>
void random_spd(Rng& rng, Eigen::Matrix<double, N, N>& H, double alpha) {
  static Eigen::Matrix<double, N, N> B;
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < N; ++i) B(i, j) = rng.normal();
  }
  H.noalias() = B * B.transpose() / N;
  H.diagonal().array() += alpha;
}

template <int N, int M>
void clear_constraints(QpProblem<N, M>& p) {
  p.lower.setConstant(-kInf);
  p.upper.setConstant(kInf);
  p.A.setZero();
  p.b_lower.setConstant(-kInf);
  p.b_upper.setConstant(kInf);
}

// A random feasible problem: a point x̄ that satisfies every constraint by construction, bounds on
// the variables listed in `bounded` (or on a random ~30 % if bounded == nullptr), M random rows
// with one- or two-sided intervals around A x̄ (a few equalities), and an unconstrained minimiser
// x̄ + spread·noise so that many constraints end up active.
template <int N, int M>
void random_feasible_problem(Rng& rng, const int* bounded, int bounded_count, double spread,
                             QpProblem<N, M>& p, Eigen::Matrix<double, N, 1>* feasible_point = nullptr) {
  random_spd<N>(rng, p.H, rng.uniform(0.05, 1.0));
  clear_constraints(p);
  Eigen::Matrix<double, N, 1> xbar;
  for (int i = 0; i < N; ++i) xbar(i) = rng.uniform(-2.0, 2.0);
  const auto bound_variable = [&](int i) {
    const int kind = rng.integer(0, 5);
    if (kind != 1) p.lower(i) = xbar(i) - rng.uniform(0.0, 0.5);
    if (kind != 2) p.upper(i) = xbar(i) + rng.uniform(0.0, 0.5);
    if (kind == 3) p.upper(i) = xbar(i);  // the point on its bound (eq. contactcons' "≤ 0" side)
    if (kind == 4 && rng.chance(0.2)) p.lower(i) = p.upper(i) = xbar(i);  // a fixed variable
  };
  if (bounded != nullptr) {
    for (int k = 0; k < bounded_count; ++k) bound_variable(bounded[k]);
  } else {
    for (int i = 0; i < N; ++i) {
      if (rng.chance(0.3)) bound_variable(i);
    }
  }
  for (int j = 0; j < M; ++j) {
    double ax = 0.0;
    for (int i = 0; i < N; ++i) {
      p.A(j, i) = rng.normal();
      ax += p.A(j, i) * xbar(i);
    }
    const int kind = rng.integer(0, 19);
    if (kind == 0) {
      p.b_lower(j) = p.b_upper(j) = ax;  // equality row
    } else {
      if (kind % 3 != 1) p.b_lower(j) = ax - rng.uniform(0.0, 2.0);
      if (kind % 3 != 0) p.b_upper(j) = ax + rng.uniform(0.0, 2.0);
    }
  }
  Eigen::Matrix<double, N, 1> target;
  for (int i = 0; i < N; ++i) target(i) = xbar(i) + spread * rng.normal();
  p.g.noalias() = -(p.H * target);
  if (feasible_point != nullptr) *feasible_point = xbar;
}

constexpr int kEstimatorN = 27;
// The contact coordinates c_L, c_R: the last six of the state, the only bounded ones (eq. contactcons).
constexpr int kContactCoords[6] = {21, 22, 23, 24, 25, 26};

struct RunStats {
  KktErrors worst;
  int non_optimal = 0;
  long iterations = 0;
  long active = 0;
  int solved = 0;
};

template <int N, int M>
void run_random(Rng& rng, int count, const int* bounded, int bounded_count, RunStats* stats) {
  static QpProblem<N, M> p;
  static QpWorkspace<N, M> w;
  static QpSolution<N, M> s;
  const QpConfig config;
  for (int n = 0; n < count; ++n) {
    random_feasible_problem(rng, bounded, bounded_count, 2.0, p);
    if (qp::solve_qp(p, config, w, s) != QpStatus::kOptimal) {
      ++stats->non_optimal;
      continue;
    }
    stats->worst.include(kkt_errors(p, s));
    stats->iterations += s.iterations;
    stats->active += s.active_set.count;
    ++stats->solved;
  }
}

void print_stats(const char* name, const RunStats& st) {
  std::printf("\n  %s: %d solved, %d not optimal, mean iterations %.2f, mean active %.2f, "
              "worst KKT: stationarity %.1e primal %.1e dual %.1e complementarity %.1e\n",
              name, st.solved, st.non_optimal, double(st.iterations) / st.solved,
              double(st.active) / st.solved, st.worst.stationarity, st.worst.primal, st.worst.dual,
              st.worst.complementarity);
}

}  // namespace

TEST_GROUP(QpDualActiveSet) {};

TEST(QpDualActiveSet, RandomEstimatorSizeProblemsSatisfyKkt) {
  Rng rng(20240501);
  RunStats bounds_only;
  RunStats with_rows;
  run_random<kEstimatorN, 0>(rng, kRandomProblems / 2, kContactCoords, 6, &bounds_only);
  run_random<kEstimatorN, 3>(rng, kRandomProblems / 2, kContactCoords, 6, &with_rows);
  print_stats("27 vars, box on 6, M = 0", bounds_only);
  print_stats("27 vars, box on 6, M = 3", with_rows);
  LONGS_EQUAL(0, bounds_only.non_optimal + with_rows.non_optimal);
  CHECK(bounds_only.worst.worst() <= kKktTol);
  CHECK(with_rows.worst.worst() <= kKktTol);
  CHECK(bounds_only.active > bounds_only.solved);  // the bounds do bind: a meaningful test
}

TEST(QpDualActiveSet, Random40By32ProblemsSatisfyKkt) {
  Rng rng(777);
  RunStats st;
  run_random<40, 32>(rng, kRandomProblems, nullptr, 0, &st);
  print_stats("40 vars, 32 rows, box on ~30 %", st);
  LONGS_EQUAL(0, st.non_optimal);
  CHECK(st.worst.worst() <= kKktTol);
  CHECK(st.active > 5L * st.solved);
}

// The optimum is built first: choose x*, which constraints pass through it, and their multipliers
// (a third of them zero: active with zero multiplier), including duplicated rows and rows that are
// sums of other active rows (redundant, linearly dependent active constraints); then
// g = −H x* + Aᵀλ + μ makes x* the unique minimiser. The solver must find x*.
TEST(QpDualActiveSet, FindsKnownOptimaOfDegenerateProblems) {
  constexpr int N = 12;
  constexpr int M = 10;
  static QpProblem<N, M> p;
  static QpWorkspace<N, M> w;
  static QpSolution<N, M> s;
  Rng rng(99);
  double worst_x = 0.0;
  KktErrors worst;
  int non_optimal = 0;
  for (int n = 0; n < 2000; ++n) {
    random_spd<N>(rng, p.H, 0.2);
    clear_constraints(p);
    Eigen::Matrix<double, N, 1> xs;
    Eigen::Matrix<double, N, 1> mu = Eigen::Matrix<double, N, 1>::Zero();
    Eigen::Matrix<double, M, 1> lambda = Eigen::Matrix<double, M, 1>::Zero();
    for (int i = 0; i < N; ++i) xs(i) = rng.uniform(-1.0, 1.0);
    const auto multiplier = [&]() { return rng.chance(0.33) ? 0.0 : rng.uniform(0.1, 3.0); };
    for (int i = 0; i < 4; ++i) {  // active bounds: lower on 0, 1; upper on 2, 3
      if (i < 2) {
        p.lower(i) = xs(i);
        p.upper(i) = xs(i) + 1.0;
        mu(i) = multiplier();
      } else {
        p.lower(i) = xs(i) - 1.0;
        p.upper(i) = xs(i);
        mu(i) = -multiplier();
      }
    }
    for (int i = 4; i < 6; ++i) {  // inactive bounds
      p.lower(i) = xs(i) - 0.5;
      p.upper(i) = xs(i) + 0.5;
    }
    const auto set_row = [&](int j) {
      double ax = 0.0;
      for (int i = 0; i < N; ++i) ax += p.A(j, i) * xs(i);
      return ax;
    };
    for (int j = 0; j < M; ++j) {
      for (int i = 0; i < N; ++i) p.A(j, i) = rng.normal();
    }
    p.A.row(1) = p.A.row(0);               // duplicate of row 0
    p.A.row(3) = p.A.row(2) + p.A.row(0);  // redundant: sum of two other active rows
    p.A.row(4) = -p.A.row(5);              // two active rows, opposite normals (an equality pair)
    for (int j = 0; j < 6; ++j) {
      const double ax = set_row(j);
      if (j == 4) {
        p.b_upper(j) = ax;
        lambda(j) = -multiplier();
      } else {
        p.b_lower(j) = ax;
        lambda(j) = multiplier();
      }
    }
    for (int j = 6; j < M; ++j) {  // inactive rows
      const double ax = set_row(j);
      p.b_lower(j) = ax - rng.uniform(0.1, 1.0);
      p.b_upper(j) = rng.chance(0.5) ? kInf : ax + rng.uniform(0.1, 1.0);
    }
    p.g = -(p.H * xs) + p.A.transpose() * lambda + mu;
    if (qp::solve_qp(p, QpConfig{}, w, s) != QpStatus::kOptimal) {
      ++non_optimal;
      continue;
    }
    worst_x = std::fmax(worst_x, (s.x - xs).cwiseAbs().maxCoeff());
    worst.include(kkt_errors(p, s));
  }
  std::printf("\n  degenerate known optima: worst |x - x*| %.1e, worst KKT %.1e\n", worst_x, worst.worst());
  LONGS_EQUAL(0, non_optimal);
  CHECK(worst_x <= 1e-9);
  CHECK(worst.worst() <= kKktTol);
}

// Badly scaled and ill-conditioned data (the estimator's H = P⁻¹ + HᵀR⁻¹H spans many decades):
// H = Q diag(λ) Qᵀ with λ log-uniform over 10^±3 (condition 10⁶) times a common factor 10^±3
// (g follows, keeping the unconstrained minimiser). Stationarity and the multiplier conditions
// are measured relative to the data's scale (‖H‖(1 + ‖x‖) + ‖g‖), feasibility absolutely.
TEST(QpDualActiveSet, IllConditionedAndBadlyScaledProblemsSatisfyKkt) {
  constexpr int N = kEstimatorN;
  constexpr int M = 3;
  static QpProblem<N, M> p;
  static QpWorkspace<N, M> w;
  static QpSolution<N, M> s;
  static Eigen::Matrix<double, N, N> Q;
  Rng rng(2718);
  int non_optimal = 0;
  double worst = 0.0;
  for (int n = 0; n < 1000; ++n) {
    random_feasible_problem(rng, kContactCoords, 6, 2.0, p);
    // Orthogonal Q from the Gram–Schmidt of a random matrix; eigenvalues log-uniform.
    for (int j = 0; j < N; ++j) {
      for (int i = 0; i < N; ++i) Q(i, j) = rng.normal();
      for (int k = 0; k < j; ++k) Q.col(j) -= Q.col(k).dot(Q.col(j)) * Q.col(k);
      Q.col(j).normalize();
    }
    const double scale = std::pow(10.0, rng.uniform(-3.0, 3.0));
    Eigen::Matrix<double, N, 1> eig;
    for (int i = 0; i < N; ++i) eig(i) = scale * std::pow(10.0, rng.uniform(-3.0, 3.0));
    const Eigen::Matrix<double, N, 1> target = -p.H.llt().solve(p.g);
    p.H.noalias() = Q * eig.asDiagonal() * Q.transpose();
    p.H = 0.5 * (p.H + p.H.transpose()).eval();
    p.g.noalias() = -(p.H * target);
    if (qp::solve_qp(p, QpConfig{}, w, s) != QpStatus::kOptimal) {
      ++non_optimal;
      continue;
    }
    const KktErrors e = kkt_errors(p, s);
    const double data_scale = p.H.cwiseAbs().maxCoeff() * (1.0 + s.x.cwiseAbs().maxCoeff()) +
                              p.g.cwiseAbs().maxCoeff();
    worst = std::fmax(worst, std::fmax(e.stationarity / data_scale, e.primal));
    worst = std::fmax(worst, std::fmax(e.dual, e.complementarity) / data_scale);
  }
  std::printf("\n  ill-conditioned (cond 1e6), scaled 1e±3: worst relative KKT %.1e\n", worst);
  LONGS_EQUAL(0, non_optimal);
  CHECK(worst <= kKktTol);
}

// Heavy degeneracy at the 40×32 size: rows that duplicate an earlier row (or its multiple by −2),
// rows that are sums of two earlier ones, half the bounds and rows passing exactly through the
// feasible point x̄ (and some intervals of zero width), weakly convex H (smallest eigenvalue down
// to 0.01) and a far-away unconstrained minimiser: many dependent constraints compete to be active.
TEST(QpDualActiveSet, HeavilyDegenerate40By32ProblemsSatisfyKkt) {
  constexpr int N = 40;
  constexpr int M = 32;
  static QpProblem<N, M> p;
  static QpWorkspace<N, M> w;
  static QpSolution<N, M> s;
  Rng rng(5150);
  int non_optimal = 0;
  KktErrors worst;
  for (int n = 0; n < kRandomProblems / 5; ++n) {
    random_spd<N>(rng, p.H, rng.uniform(0.01, 1.0));
    clear_constraints(p);
    Eigen::Matrix<double, N, 1> xbar;
    for (int i = 0; i < N; ++i) xbar(i) = rng.normal();
    const auto gap = [&]() { return rng.chance(0.5) ? 0.0 : rng.uniform(0.0, 1.0); };
    for (int i = 0; i < N; ++i) {
      if (rng.chance(0.5)) {
        p.lower(i) = xbar(i) - gap();
        p.upper(i) = xbar(i) + gap();
      }
    }
    for (int j = 0; j < M; ++j) {
      const int kind = rng.integer(0, 3);
      if (j > 0 && kind == 0) {
        p.A.row(j) = p.A.row(rng.integer(0, j - 1)) * (rng.chance(0.5) ? 1.0 : -2.0);
      } else if (j > 1 && kind == 1) {
        p.A.row(j) = p.A.row(rng.integer(0, j - 1)) + p.A.row(rng.integer(0, j - 1));
      } else {
        for (int i = 0; i < N; ++i) p.A(j, i) = rng.normal();
      }
      const double ax = p.A.row(j).dot(xbar);
      p.b_lower(j) = ax - gap();
      p.b_upper(j) = rng.chance(0.5) ? kInf : ax + gap();
    }
    Eigen::Matrix<double, N, 1> target;
    for (int i = 0; i < N; ++i) target(i) = xbar(i) + 3.0 * rng.normal();
    p.g.noalias() = -(p.H * target);
    if (qp::solve_qp(p, QpConfig{}, w, s) != QpStatus::kOptimal) {
      ++non_optimal;
      continue;
    }
    worst.include(kkt_errors(p, s));
  }
  std::printf("\n  heavily degenerate 40x32: %d not optimal, worst KKT %.1e\n", non_optimal, worst.worst());
  LONGS_EQUAL(0, non_optimal);
  CHECK(worst.worst() <= kKktTol);
}

TEST(QpDualActiveSet, UnconstrainedOptimumInsideTheBoundsIsMinusHInverseG) {
  constexpr int N = kEstimatorN;
  constexpr int M = 3;
  static QpProblem<N, M> p;
  static QpWorkspace<N, M> w;
  static QpSolution<N, M> s;
  Rng rng(5);
  for (int n = 0; n < 50; ++n) {
    random_spd<N>(rng, p.H, 0.5);
    for (int i = 0; i < N; ++i) p.g(i) = rng.normal();
    const Eigen::Matrix<double, N, 1> x_ref = -p.H.llt().solve(p.g);
    clear_constraints(p);
    for (int k = 0; k < 6; ++k) {
      const int i = kContactCoords[k];
      p.lower(i) = x_ref(i) - rng.uniform(1e-6, 1.0);
      p.upper(i) = x_ref(i) + rng.uniform(1e-6, 1.0);
    }
    for (int j = 0; j < M; ++j) {
      for (int i = 0; i < N; ++i) p.A(j, i) = rng.normal();
      p.b_lower(j) = p.A.row(j).dot(x_ref) - 0.1;
    }
    CHECK(qp::solve_qp(p, QpConfig{}, w, s) == QpStatus::kOptimal);
    CHECK((s.x - x_ref).cwiseAbs().maxCoeff() <= 1e-12);
    LONGS_EQUAL(0, s.active_set.count);
    LONGS_EQUAL(0, s.iterations);
    CHECK(s.bound_multiplier.isZero(0.0));
    CHECK(s.row_multiplier.isZero(0.0));
    DOUBLES_EQUAL(0.5 * x_ref.dot(p.H * x_ref) + p.g.dot(x_ref), s.objective, 1e-12);
  }
}

TEST(QpDualActiveSet, BoundAtTheUnconstrainedOptimumIsSatisfiedWithZeroMultiplier) {
  static QpProblem<3, 1> p;
  static QpWorkspace<3, 1> w;
  static QpSolution<3, 1> s;
  p.H = Eigen::Matrix3d::Identity();
  p.g << -1.0, 0.0, 0.0;  // minimiser (1, 0, 0)
  clear_constraints(p);
  p.upper(0) = 1.0;                 // active at the optimum, multiplier 0
  p.A << 1.0, 1.0, 0.0;
  p.b_upper(0) = 1.0;               // also active with multiplier 0
  CHECK(qp::solve_qp(p, QpConfig{}, w, s) == QpStatus::kOptimal);
  CHECK((s.x - Eigen::Vector3d(1.0, 0.0, 0.0)).cwiseAbs().maxCoeff() <= 1e-15);
  CHECK(kkt_errors(p, s).worst() <= 1e-15);
  DOUBLES_EQUAL(0.0, s.bound_multiplier(0), 1e-15);
  DOUBLES_EQUAL(0.0, s.row_multiplier(0), 1e-15);
}

TEST(QpDualActiveSet, HandSolvedBoxProblemGivesItsMultipliers) {
  // min ½‖x‖² − 3x₀ + 2x₁ s.t. x₀ ≤ 1, x₁ ≥ −0.5: x = (1, −0.5), μ = (−2, 1.5) (H x + g = μ).
  static QpProblem<3, 0> p;
  static QpWorkspace<3, 0> w;
  static QpSolution<3, 0> s;
  p.H = Eigen::Matrix3d::Identity();
  p.g << -3.0, 2.0, 0.0;
  clear_constraints(p);
  p.upper(0) = 1.0;
  p.lower(1) = -0.5;
  CHECK(qp::solve_qp(p, QpConfig{}, w, s) == QpStatus::kOptimal);
  DOUBLES_EQUAL(1.0, s.x(0), 1e-15);
  DOUBLES_EQUAL(-0.5, s.x(1), 1e-15);
  DOUBLES_EQUAL(0.0, s.x(2), 1e-15);
  DOUBLES_EQUAL(-2.0, s.bound_multiplier(0), 1e-15);
  DOUBLES_EQUAL(1.5, s.bound_multiplier(1), 1e-15);
  LONGS_EQUAL(2, s.active_set.count);
}

TEST(QpDualActiveSet, ContradictoryConstraintsAreInfeasible) {
  static QpProblem<4, 3> p;
  static QpWorkspace<4, 3> w;
  static QpSolution<4, 3> s;
  p.H = Eigen::Matrix4d::Identity();
  p.g.setZero();
  // Two rows: x₀ + x₁ ≥ 2 and x₀ + x₁ ≤ 1 (written on separate rows, so not an invalid interval).
  clear_constraints(p);
  p.A.row(0) << 1, 1, 0, 0;
  p.A.row(1) << 1, 1, 0, 0;
  p.b_lower(0) = 2.0;
  p.b_upper(1) = 1.0;
  CHECK(qp::solve_qp(p, QpConfig{}, w, s) == QpStatus::kInfeasible);
  // Box against a row: x₀ ≤ 0, x₁ ≤ 0.5, x₀ + x₁ ≥ 1.
  clear_constraints(p);
  p.upper(0) = 0.0;
  p.upper(1) = 0.5;
  p.A.row(0) << 1, 1, 0, 0;
  p.b_lower(0) = 1.0;
  CHECK(qp::solve_qp(p, QpConfig{}, w, s) == QpStatus::kInfeasible);
  // Three rows whose sum contradicts: x₀ ≥ 1, x₁ − x₀ ≥ 1, −x₁ ≥ −1.5 (x₁ ≥ 2 and x₁ ≤ 1.5).
  clear_constraints(p);
  p.A.row(0) << 1, 0, 0, 0;
  p.A.row(1) << -1, 1, 0, 0;
  p.A.row(2) << 0, -1, 0, 0;
  p.b_lower << 1.0, 1.0, -1.5;
  CHECK(qp::solve_qp(p, QpConfig{}, w, s) == QpStatus::kInfeasible);
}

TEST(QpDualActiveSet, RandomProblemsWithAContradictoryCombinationAreInfeasible) {
  constexpr int N = 40;
  constexpr int M = 32;
  static QpProblem<N, M> p;
  static QpWorkspace<N, M> w;
  static QpSolution<N, M> s;
  Rng rng(31);
  int infeasible = 0;
  for (int n = 0; n < 200; ++n) {
    Eigen::Matrix<double, N, 1> xbar;
    random_feasible_problem(rng, nullptr, 0, 2.0, p, &xbar);
    // Row 31 ≥ −(sum of rows 0..2) + margin, while rows 0..2 ≥ their lower bounds: impossible.
    for (int j = 0; j < 3; ++j) {
      if (!std::isfinite(p.b_lower(j))) p.b_lower(j) = p.A.row(j).dot(xbar) - 0.5;
      if (p.b_upper(j) < p.b_lower(j)) p.b_upper(j) = p.b_lower(j);
    }
    p.A.row(31) = -(p.A.row(0) + p.A.row(1) + p.A.row(2));
    p.b_lower(31) = -(p.b_lower(0) + p.b_lower(1) + p.b_lower(2)) + 0.1;
    p.b_upper(31) = kInf;
    if (qp::solve_qp(p, QpConfig{}, w, s) == QpStatus::kInfeasible) ++infeasible;
  }
  LONGS_EQUAL(200, infeasible);
}

TEST(QpDualActiveSet, BadDataIsInvalidInput) {
  static QpProblem<3, 2> good;
  static QpProblem<3, 2> p;
  static QpWorkspace<3, 2> w;
  static QpSolution<3, 2> s;
  good.H = Eigen::Matrix3d::Identity();
  good.g << 1, 2, 3;
  clear_constraints(good);
  good.lower(0) = -1.0;
  good.A.setOnes();
  good.b_lower(0) = -5.0;
  CHECK(qp::solve_qp(good, QpConfig{}, w, s) == QpStatus::kOptimal);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto expect_invalid = [&](const char* what) {
    const QpStatus status = qp::solve_qp(p, QpConfig{}, w, s);
    if (status != QpStatus::kInvalidInput) FAIL(what);
    CHECK(s.status == QpStatus::kInvalidInput);
    CHECK(s.x.isZero(0.0));
    LONGS_EQUAL(0, s.active_set.count);
  };
  p = good; p.lower(1) = 2.0; p.upper(1) = 1.0; expect_invalid("lower > upper");
  p = good; p.b_lower(1) = 2.0; p.b_upper(1) = 1.0; expect_invalid("b_lower > b_upper");
  p = good; p.H(1, 2) = nan; expect_invalid("NaN in H");
  p = good; p.g(0) = nan; expect_invalid("NaN in g");
  p = good; p.H(0, 0) = kInf; expect_invalid("Inf in H");
  p = good; p.A(1, 1) = -kInf; expect_invalid("Inf in A");
  p = good; p.lower(2) = nan; expect_invalid("NaN bound");
  p = good; p.b_upper(0) = nan; expect_invalid("NaN row bound");
  p = good; p.lower(2) = kInf; expect_invalid("lower = +inf");
  p = good; p.b_upper(1) = -kInf; expect_invalid("b_upper = -inf");
  QpConfig bad_config;
  bad_config.feasibility_tolerance = -1.0;
  CHECK(qp::solve_qp(good, bad_config, w, s) == QpStatus::kInvalidInput);
  bad_config = QpConfig{};
  bad_config.dependence_tolerance = nan;
  CHECK(qp::solve_qp(good, bad_config, w, s) == QpStatus::kInvalidInput);
}

TEST(QpDualActiveSet, IndefiniteOrSingularHessianIsNotConvex) {
  static QpProblem<4, 1> p;
  static QpWorkspace<4, 1> w;
  static QpSolution<4, 1> s;
  clear_constraints(p);
  p.g.setOnes();
  p.H = Eigen::Vector4d(2.0, 1.0, -1.0, 3.0).asDiagonal();
  CHECK(qp::solve_qp(p, QpConfig{}, w, s) == QpStatus::kNotConvex);
  // Indefinite with a positive diagonal: [[1, 2], [2, 1]] has eigenvalues 3 and −1.
  p.H = Eigen::Matrix4d::Identity();
  p.H(0, 1) = p.H(1, 0) = 2.0;
  CHECK(qp::solve_qp(p, QpConfig{}, w, s) == QpStatus::kNotConvex);
  // Positive semidefinite of rank 1: the dual method needs strict convexity.
  const Eigen::Vector4d v(1.0, -2.0, 0.5, 1.0);
  p.H = v * v.transpose();
  CHECK(qp::solve_qp(p, QpConfig{}, w, s) == QpStatus::kNotConvex);
  p.H.setZero();
  CHECK(qp::solve_qp(p, QpConfig{}, w, s) == QpStatus::kNotConvex);
  CHECK(s.x.isZero(0.0));
}

TEST(QpDualActiveSet, NonSymmetricHessianIsReadAsItsSymmetricPart) {
  static QpProblem<3, 0> p;
  static QpProblem<3, 0> sym;
  static QpWorkspace<3, 0> w;
  static QpSolution<3, 0> s;
  static QpSolution<3, 0> s_sym;
  p.H << 2, 1, 0, 0, 3, 1, 0, -1, 4;  // symmetric part diag(2, 3, 4) + 0.5 at (0,1) and (1,0)
  p.g << 1, -2, 1;
  clear_constraints(p);
  p.lower(1) = 0.0;
  sym = p;
  sym.H = 0.5 * (p.H + p.H.transpose());
  CHECK(qp::solve_qp(p, QpConfig{}, w, s) == QpStatus::kOptimal);
  CHECK(qp::solve_qp(sym, QpConfig{}, w, s_sym) == QpStatus::kOptimal);
  CHECK((s.x - s_sym.x).cwiseAbs().maxCoeff() <= 1e-15);
  CHECK(kkt_errors(sym, s).worst() <= 1e-14);
}

// With too small a budget the solver stops with kIterationLimit and the documented dual iterate:
// stationarity and multiplier signs hold, the active constraints hold with equality, the objective
// is a lower bound on the optimum; handing the active set back as a warm start finishes the job.
TEST(QpDualActiveSet, IterationLimitReturnsTheDualIterateAndResumes) {
  constexpr int N = 40;
  constexpr int M = 32;
  static QpProblem<N, M> p;
  static QpWorkspace<N, M> w;
  static QpSolution<N, M> limited;
  static QpSolution<N, M> full;
  static QpSolution<N, M> resumed;
  Rng rng(4242);
  int tried = 0;
  for (int n = 0; n < 50; ++n) {
    random_feasible_problem(rng, nullptr, 0, 2.0, p);
    CHECK(qp::solve_qp(p, QpConfig{}, w, full) == QpStatus::kOptimal);
    if (full.iterations < 6) continue;
    ++tried;
    QpConfig tight;
    tight.max_iterations = full.iterations / 2;
    CHECK(qp::solve_qp(p, tight, w, limited) == QpStatus::kIterationLimit);
    LONGS_EQUAL(tight.max_iterations, limited.iterations);
    const KktErrors e = kkt_errors(p, limited);
    CHECK(e.stationarity <= kKktTol);
    CHECK(e.primal > 1e-6);  // not yet feasible
    for (int a = 0; a < limited.active_set.count; ++a) {
      CHECK(std::fabs(residual_of(p, limited.x, limited.active_set.ids[a])) <= 1e-9);
    }
    // Multiplier signs: each constraint pushes from its own side (λ ≥ 0 lower, ≤ 0 upper).
    for (int j = 0; j < M; ++j) {
      if (limited.row_multiplier(j) > 0.0) CHECK(std::isfinite(p.b_lower(j)));
      if (limited.row_multiplier(j) < 0.0) CHECK(std::isfinite(p.b_upper(j)));
    }
    for (int i = 0; i < N; ++i) {
      if (limited.bound_multiplier(i) > 0.0) CHECK(std::isfinite(p.lower(i)));
      if (limited.bound_multiplier(i) < 0.0) CHECK(std::isfinite(p.upper(i)));
    }
    CHECK(limited.objective <= full.objective + 1e-9);
    CHECK(qp::solve_qp(p, QpConfig{}, &limited.active_set, w, resumed) == QpStatus::kOptimal);
    CHECK(kkt_errors(p, resumed).worst() <= kKktTol);
    CHECK((resumed.x - full.x).cwiseAbs().maxCoeff() <= 1e-8);
  }
  CHECK(tried >= 20);
  QpConfig none;
  none.max_iterations = 0;
  CHECK(qp::solve_qp(p, none, w, limited) == QpStatus::kIterationLimit);
  LONGS_EQUAL(0, limited.iterations);
}

TEST(QpDualActiveSet, HotStartFromTheOptimalActiveSetNeedsNoIteration) {
  constexpr int N = 40;
  constexpr int M = 32;
  static QpProblem<N, M> p;
  static QpWorkspace<N, M> w;
  static QpSolution<N, M> cold;
  static QpSolution<N, M> hot;
  Rng rng(8);
  for (int n = 0; n < 100; ++n) {
    random_feasible_problem(rng, nullptr, 0, 2.0, p);
    CHECK(qp::solve_qp(p, QpConfig{}, w, cold) == QpStatus::kOptimal);
    hot.active_set = cold.active_set;
    // The warm start may alias the output's own active set.
    CHECK(qp::solve_qp(p, QpConfig{}, &hot.active_set, w, hot) == QpStatus::kOptimal);
    LONGS_EQUAL(0, hot.iterations);
    LONGS_EQUAL(cold.active_set.count, hot.warm_start_changes);
    CHECK((hot.x - cold.x).cwiseAbs().maxCoeff() <= 1e-10);
    CHECK(kkt_errors(p, hot).worst() <= kKktTol);
  }
}

TEST(QpDualActiveSet, HotStartIgnoresInvalidEntries) {
  constexpr int N = 10;
  constexpr int M = 4;
  static QpProblem<N, M> p;
  static QpWorkspace<N, M> w;
  static QpSolution<N, M> s;
  Rng rng(12);
  static QpActiveSet<N, M> junk;
  using Kind = QpConstraintId::Kind;
  using Side = QpConstraintId::Side;
  for (int n = 0; n < 200; ++n) {
    random_feasible_problem(rng, nullptr, 0, 2.0, p);
    junk.count = N;
    for (int i = 0; i < N; ++i) {
      junk.ids[i].kind = rng.chance(0.5) ? Kind::kBound : Kind::kRow;
      junk.ids[i].side = rng.chance(0.5) ? Side::kLower : Side::kUpper;
      junk.ids[i].index = static_cast<int16_t>(rng.integer(-2, N + 2));  // some out of range
    }
    junk.ids[1] = junk.ids[0];  // a repeat
    CHECK(qp::solve_qp(p, QpConfig{}, &junk, w, s) == QpStatus::kOptimal);
    CHECK(kkt_errors(p, s).worst() <= kKktTol);
  }
  junk.count = 1000;  // a corrupt count is clamped
  CHECK(qp::solve_qp(p, QpConfig{}, &junk, w, s) == QpStatus::kOptimal);
  junk.count = -3;
  CHECK(qp::solve_qp(p, QpConfig{}, &junk, w, s) == QpStatus::kOptimal);
}

namespace {

// Smoothly drifting sequences: H = B(t)B(t)ᵀ/N + αI with B(t) = B₀ + sin(ωt)B₁ (‖B₁‖ small), an
// unconstrained minimiser moving on a slow curve, bounds and row offsets drifting too. Each problem
// is solved cold and hot (warm start from the previous hot solution); both must satisfy the KKT
// conditions. Returns the total adds + drops of each (for the hot start including the changes
// spent installing the warm set).
struct HotColdTotals {
  long cold = 0;
  long hot_iterations = 0;
  long hot_warm_changes = 0;
  int failures = 0;
  double worst_kkt = 0.0;
};

template <int N, int M>
HotColdTotals run_drifting_sequence(uint64_t seed, const int* bounded, int bounded_count, int steps) {
  static QpProblem<N, M> p;
  static QpWorkspace<N, M> w;
  static QpSolution<N, M> cold;
  static QpSolution<N, M> hot;
  static Eigen::Matrix<double, N, N> B0, B1;
  static Eigen::Matrix<double, M, N> A0, A1;
  Rng rng(seed);
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < N; ++i) {
      B0(i, j) = rng.normal();
      B1(i, j) = 0.3 * rng.normal();
    }
  }
  for (int j = 0; j < N; ++j) {
    for (int i = 0; i < M; ++i) {
      A0(i, j) = rng.normal();
      A1(i, j) = 0.2 * rng.normal();
    }
  }
  Eigen::Matrix<double, N, 1> x_center, x_amp, bound_phase, target_phase;
  for (int i = 0; i < N; ++i) {
    x_center(i) = rng.uniform(-1.0, 1.0);
    x_amp(i) = rng.uniform(1.0, 3.0);
    bound_phase(i) = rng.uniform(0.0, 6.28);
    target_phase(i) = rng.uniform(0.0, 6.28);
  }
  bool is_bounded[N] = {};
  if (bounded != nullptr) {
    for (int k = 0; k < bounded_count; ++k) is_bounded[bounded[k]] = true;
  } else {
    for (int i = 0; i < N; ++i) is_bounded[i] = rng.chance(0.3);
  }
  HotColdTotals totals;
  hot.active_set.count = 0;
  for (int k = 0; k < steps; ++k) {
    const double t = 0.002 * k;  // a 500 Hz estimator tick
    static Eigen::Matrix<double, N, N> B;
    B = B0 + std::sin(3.0 * t) * B1;
    p.H.noalias() = B * B.transpose() / N;
    p.H.diagonal().array() += 0.3;
    clear_constraints(p);
    Eigen::Matrix<double, N, 1> xbar, target;
    for (int i = 0; i < N; ++i) {
      xbar(i) = x_center(i) + 0.2 * std::sin(2.0 * t + bound_phase(i));
      target(i) = xbar(i) + x_amp(i) * std::sin(1.5 * t + target_phase(i));
      if (is_bounded[i]) {
        p.lower(i) = xbar(i) - 0.3;
        p.upper(i) = xbar(i) + 0.3;
      }
    }
    p.A = A0 + std::cos(2.5 * t) * A1;
    for (int j = 0; j < M; ++j) {
      double ax = 0.0;
      for (int i = 0; i < N; ++i) ax += p.A(j, i) * xbar(i);
      p.b_lower(j) = ax - 0.5;
    }
    p.g.noalias() = -(p.H * target);
    if (qp::solve_qp(p, QpConfig{}, w, cold) != QpStatus::kOptimal) ++totals.failures;
    if (qp::solve_qp(p, QpConfig{}, &hot.active_set, w, hot) != QpStatus::kOptimal) ++totals.failures;
    totals.worst_kkt = std::fmax(totals.worst_kkt, kkt_errors(p, cold).worst());
    totals.worst_kkt = std::fmax(totals.worst_kkt, kkt_errors(p, hot).worst());
    totals.cold += cold.iterations + cold.warm_start_changes;
    totals.hot_iterations += hot.iterations;
    totals.hot_warm_changes += hot.warm_start_changes;
  }
  return totals;
}

void report_hot_cold(const char* name, const HotColdTotals& t, int steps) {
  std::printf("\n  hot start, %s, %d drifting problems: cold %.2f adds+drops/solve; hot %.2f "
              "iterations + %.2f warm-set installs/solve; hot/cold iterations %.3f, "
              "hot/cold all factorisation updates %.3f\n",
              name, steps, double(t.cold) / steps, double(t.hot_iterations) / steps,
              double(t.hot_warm_changes) / steps, double(t.hot_iterations) / t.cold,
              double(t.hot_iterations + t.hot_warm_changes) / t.cold);
}

}  // namespace

TEST(QpDualActiveSet, HotStartCutsIterationsOnSlowlyChangingEstimatorProblems) {
  const int steps = 1000;
  const HotColdTotals t = run_drifting_sequence<kEstimatorN, 0>(55, kContactCoords, 6, steps);
  report_hot_cold("27 vars, box on 6", t, steps);
  LONGS_EQUAL(0, t.failures);
  CHECK(t.worst_kkt <= kKktTol);
  CHECK(t.cold > steps);  // the bounds are active most of the time
  CHECK(t.hot_iterations <= t.cold);
}

TEST(QpDualActiveSet, HotStartCutsIterationsOnSlowlyChanging40By32Problems) {
  const int steps = 1000;
  const HotColdTotals t = run_drifting_sequence<40, 32>(66, nullptr, 0, steps);
  report_hot_cold("40 vars, 32 rows", t, steps);
  LONGS_EQUAL(0, t.failures);
  CHECK(t.worst_kkt <= kKktTol);
  CHECK(t.hot_iterations <= t.cold);
  CHECK(t.hot_iterations + t.hot_warm_changes <= t.cold);  // drops saved
}
