#pragma once
// IPOPT on a BlockNlp (host-only). Settings follow gait-design-facts "Measured on this kind of
// machine": MUMPS with pivot order 3 (SCOTCH; 4 = PORD is equally fast, the default is ≈ 15×
// slower), mumps_mem_percent 50, exact Hessian (17 vs 211 iterations against L-BFGS there).
#include <string>
#include <vector>

#include "gaits/optimizer/nlp_blocks.hpp"

namespace gaits::opt {

struct SolverOptions {
  bool exact_hessian = true;
  double tol = 1e-6;
  double constr_viol_tol = 1e-6;
  int max_iter = 1000;
  int print_level = 5;  // IPOPT's per-iteration lines
  int mumps_pivot_order = 5;  // METIS: deterministic (SCOTCH, 3, is not run to run here)
  bool user_scaling = true;   // BlockNlp::var_scale / row_scale instead of gradient-based scaling
  bool derivative_test = false;  // IPOPT's first- and second-order derivative checker
  double derivative_test_tol = 1e-4;
  std::string output_file;  // optional IPOPT log
};

struct SolveResult {
  std::vector<double> z;
  std::string status;
  bool optimal = false;
  int iterations = 0;
  double objective = 0;
  double max_violation = 0;   // max over rows of the bound violation, and of variable bounds
  double total_seconds = 0;   // wall time of OptimizeTNLP
  double eval_seconds = 0;    // inside our function evaluations
  double ipopt_seconds = 0;   // total − eval
  int derivative_test_errors = -1;  // from IPOPT's output when derivative_test is on
};

SolveResult solve_with_ipopt(BlockNlp& nlp, const SolverOptions& options);

// Max bound violation of the rows and variables at z.
double max_violation(const BlockNlp& nlp, const std::vector<double>& z);

// Prints the `count` most violated rows (label, value, bounds) to stdout.
void print_worst_rows(const BlockNlp& nlp, const std::vector<double>& z, int count);

}  // namespace gaits::opt
