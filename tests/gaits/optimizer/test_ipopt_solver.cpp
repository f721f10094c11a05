// solve_with_ipopt (gaits/optimizer/ipopt_solver.cpp): a solve is a function of its NLP and options
// alone, not of the solves the process ran before it.
#include <cstring>
#include <vector>

#include "gaits/optimizer/gait_problem.hpp"
#include "gaits/optimizer/ipopt_solver.hpp"
#include "tests/support/test_harness_plugins.hpp"

#include "CppUTest/TestHarness.h"

namespace {

// The first 10 iterations of the simple model's stepping gait (≈ 0.5 s): the KKT system SCOTCH
// orders is the real one, and an iterate carries the rounding of every factorisation before it.
gaits::opt::SolveResult ten_iterations_of_the_simple_gait() {
  gaits::opt::GaitProblem<gaits::opt::CassieModelKind::kSimple> problem(
      gaits::opt::default_gait_settings(gaits::opt::CassieModelKind::kSimple));
  gaits::opt::SolverOptions options;
  options.print_level = 0;
  options.max_iter = 10;
  return gaits::opt::solve_with_ipopt(problem.nlp(), options);
}

}  // namespace

TEST_GROUP(IpoptSolver){};

// SCOTCH draws its orderings from one process-wide generator; without the reset before each solve
// the second solve here ordered differently and took another path (measured: the full model's
// cold solve, 55 iterations in a fresh process and 97 as gait-bench's fifth solve).
TEST(IpoptSolver, ASecondSolveInTheSameProcessIsBitIdenticalToTheFirst) {
  const test_support::ScopedAllowEigenHeap allow_heap;  // host-only NLP construction
  const gaits::opt::SolveResult first = ten_iterations_of_the_simple_gait();
  const gaits::opt::SolveResult second = ten_iterations_of_the_simple_gait();
  CHECK_EQUAL(10, first.iterations);
  CHECK_EQUAL(first.iterations, second.iterations);
  CHECK_EQUAL(first.status, second.status);
  CHECK_EQUAL(first.z.size(), second.z.size());
  CHECK_TRUE(std::memcmp(first.z.data(), second.z.data(), first.z.size() * sizeof(double)) == 0);
}
