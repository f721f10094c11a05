// Benchmark of the dual active-set QP solver (algorithms/qp/qp_dual_active_set.hpp).
//
//   build/host/bench_qp [--case NAME]     (run by `make bench`: µs and instructions per solve)
//
// Solves a fixed, seeded set of problems of two sizes — the estimator's (27 variables, a box on
// the 6 contact coordinates, no general rows) and a 40-variable × 32-row one — cold, and as a
// drifting sequence both cold and hot-started from the previous active set; prints the mean
// iterations (adds + drops) per solve, then the bench harness's per-solve figures.
#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>

#include <valgrind/callgrind.h>

#include "algorithms/qp/qp_dual_active_set.hpp"
#include "host_sim/bench/bench_harness.hpp"

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kProblemsPerSet = 200;

template <int N, int M>
struct ProblemSet {
  qp::QpProblem<N, M> problems[kProblemsPerSet];
};

// Problem k of a sequence: H = B(t)B(t)ᵀ/N + 0.3 I, minimiser and constraint offsets moving with
// t = k·dt. dt = 0 → unrelated problems (fresh random data for each k); dt > 0 → a slow drift.
template <int N, int M>
void make_set(uint64_t seed, bool drifting, const int* bounded, int bounded_count, ProblemSet<N, M>& set) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  static Eigen::Matrix<double, N, N> B0, B1, B;
  static Eigen::Matrix<double, M, N> A0, A1;
  Eigen::Matrix<double, N, 1> center, phase;
  bool is_bounded[N] = {};
  for (int k = 0; k < bounded_count; ++k) is_bounded[bounded[k]] = true;
  if (bounded == nullptr) {
    for (int i = 0; i < N; ++i) is_bounded[i] = (rng() % 10) < 3;
  }
  for (int n = 0; n < kProblemsPerSet; ++n) {
    if (n == 0 || !drifting) {
      for (int j = 0; j < N; ++j) {
        for (int i = 0; i < N; ++i) {
          B0(i, j) = normal(rng);
          B1(i, j) = 0.3 * normal(rng);
        }
        for (int i = 0; i < M; ++i) {
          A0(i, j) = normal(rng);
          A1(i, j) = 0.2 * normal(rng);
        }
        center(j) = normal(rng);
        phase(j) = 6.28 * (rng() % 1000) / 1000.0;
      }
    }
    const double t = drifting ? 0.002 * n : 0.0;
    qp::QpProblem<N, M>& p = set.problems[n];
    B = B0 + std::sin(3.0 * t) * B1;
    p.H.noalias() = B * B.transpose() / N;
    p.H.diagonal().array() += 0.3;
    Eigen::Matrix<double, N, 1> xbar, target;
    for (int i = 0; i < N; ++i) {
      xbar(i) = center(i) + 0.2 * std::sin(2.0 * t + phase(i));
      target(i) = xbar(i) + 2.0 * std::sin(1.5 * t + 2.0 * phase(i));
      p.lower(i) = is_bounded[i] ? xbar(i) - 0.3 : -kInf;
      p.upper(i) = is_bounded[i] ? xbar(i) + 0.3 : kInf;
    }
    p.A = A0 + std::cos(2.5 * t) * A1;
    for (int j = 0; j < M; ++j) {
      double ax = 0.0;
      for (int i = 0; i < N; ++i) ax += p.A(j, i) * xbar(i);
      p.b_lower(j) = ax - 0.5;
      p.b_upper(j) = kInf;
    }
    p.g.noalias() = -(p.H * target);
  }
}

struct Timing {
  double us_per_solve = 0.0;
  double changes_per_solve = 0.0;  // adds + drops, hot-start installs included
  double iterations_per_solve = 0.0;
  int non_optimal = 0;
};

template <int N, int M>
Timing run(const ProblemSet<N, M>& set, bool hot, int repetitions) {
  static qp::QpWorkspace<N, M> w;
  static qp::QpSolution<N, M> s;
  const qp::QpConfig config;
  Timing timing;
  long changes = 0;
  long iterations = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int r = 0; r < repetitions; ++r) {
    s.active_set.count = 0;
    for (int n = 0; n < kProblemsPerSet; ++n) {
      const qp::QpStatus status = hot ? qp::solve_qp(set.problems[n], config, &s.active_set, w, s)
                                      : qp::solve_qp(set.problems[n], config, w, s);
      if (status != qp::QpStatus::kOptimal) ++timing.non_optimal;
      changes += s.iterations + s.warm_start_changes;
      iterations += s.iterations;
    }
  }
  const double elapsed_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count();
  const double solves = double(repetitions) * kProblemsPerSet;
  timing.us_per_solve = elapsed_us / solves;
  timing.changes_per_solve = changes / solves;
  timing.iterations_per_solve = iterations / solves;
  return timing;
}

void print(const char* name, const Timing& t) {
  std::printf("  %-44s %8.2f us/solve   %6.2f iterations   %6.2f adds+drops   %s\n", name,
              t.us_per_solve, t.iterations_per_solve, t.changes_per_solve,
              t.non_optimal == 0 ? "all optimal" : "SOME NOT OPTIMAL");
}

constexpr int kContactCoords[6] = {21, 22, 23, 24, 25, 26};

ProblemSet<27, 0> g_estimator_random;
ProblemSet<27, 0> g_estimator_drift;
ProblemSet<40, 32> g_large_random;
ProblemSet<40, 32> g_large_drift;

// Harness cases: one solve per call, cycling through a set (hot cases keep the previous active set).
template <int N, int M>
void solve_next(const ProblemSet<N, M>& set, bool hot) {
  static qp::QpWorkspace<N, M> w;
  static qp::QpSolution<N, M> s;
  static int next = 0;
  static const qp::QpConfig config;
  const qp::QpProblem<N, M>& p = set.problems[next];
  next = (next + 1) % kProblemsPerSet;
  if (hot) {
    qp::solve_qp(p, config, &s.active_set, w, s);
  } else {
    qp::solve_qp(p, config, w, s);
  }
  bench::keep(s.objective);
}

const bench::Case kCases[] = {
    {"qp.estimator_27x0.random_cold", [] { solve_next(g_estimator_random, false); }},
    {"qp.estimator_27x0.drifting_hot", [] { solve_next(g_estimator_drift, true); }},
    {"qp.dense_40x32.random_cold", [] { solve_next(g_large_random, false); }},
    {"qp.dense_40x32.drifting_cold", [] { solve_next(g_large_drift, false); }},
    {"qp.dense_40x32.drifting_hot", [] { solve_next(g_large_drift, true); }},
};

}  // namespace

int main(int argc, char** argv) {
  make_set(1, false, kContactCoords, 6, g_estimator_random);
  make_set(2, true, kContactCoords, 6, g_estimator_drift);
  make_set(3, false, nullptr, 0, g_large_random);
  make_set(4, true, nullptr, 0, g_large_drift);
  Eigen::internal::set_is_malloc_allowed(false);  // the solver must not allocate (asserts if it does)
  if (!RUNNING_ON_VALGRIND) {
    // Iteration counts (what hot start saves), from full passes over each set.
    print("27 vars, box on 6: random, cold", run(g_estimator_random, false, 2));
    print("27 vars, box on 6: drifting, cold", run(g_estimator_drift, false, 2));
    print("27 vars, box on 6: drifting, hot start", run(g_estimator_drift, true, 2));
    print("40 vars x 32 rows: random, cold", run(g_large_random, false, 2));
    print("40 vars x 32 rows: drifting, cold", run(g_large_drift, false, 2));
    print("40 vars x 32 rows: drifting, hot start", run(g_large_drift, true, 2));
  }
  return bench::run(argc, argv, kCases, static_cast<int>(sizeof kCases / sizeof kCases[0]));
}
