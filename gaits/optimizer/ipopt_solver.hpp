#pragma once
// IPOPT on a BlockNlp (host-only). Settings measured on this NLP (docs/gaits.md): MUMPS with METIS
// ordering (5; SCOTCH, 3, is as fast but not deterministic run to run here, PORD, 4, slower; the
// default ordering is ≈ 15× slower per gait-design-facts), mumps_mem_percent 50, user scaling,
// L-BFGS Hessian with 20 pairs.
#include <string>
#include <vector>

#include "gaits/optimizer/nlp_blocks.hpp"

namespace gaits::opt {

struct SolverOptions {
  // L-BFGS: measured faster for the same optimum on this NLP (the FD-of-AD exact Hessian costs
  // ≈ 0.9 s per iteration and needs heavy inertia regularisation; docs/gaits.md).
  bool exact_hessian = false;
  int lbfgs_history = 20;  // IPOPT's default 6: 394 → 357 iterations on the full model
  double tol = 1e-6;
  double constr_viol_tol = 1e-6;
  int max_iter = 1000;
  int print_level = 5;  // IPOPT's per-iteration lines
  // METIS: deterministic on the simple model (SCOTCH, 3, is not run to run here), but not on the
  // full model's DS 32 / SS 20 KKT system, where two runs differ from the first iteration on
  // (AMD, 0, and PORD, 4, agree there; an AMD full solve took over 10 minutes): docs/gaits.md.
  int mumps_pivot_order = 5;
  bool user_scaling = true;   // BlockNlp::var_scale / row_scale instead of gradient-based scaling
  bool derivative_test = false;  // IPOPT's first- and second-order derivative checker
  double derivative_test_tol = 1e-4;
  std::string output_file;  // optional IPOPT log
  bool rank_report = false;  // after the solve: rank of the active constraints (active_rank.hpp)
};

struct SolveResult {
  std::vector<double> z;
  std::string status;
  bool optimal = false;
  int iterations = 0;
  double objective = 0;
  double max_violation = 0;   // max_violation() at the solution
  double total_seconds = 0;   // wall time of OptimizeTNLP
  double eval_seconds = 0;    // inside our function evaluations
  double ipopt_seconds = 0;   // total − eval
  int derivative_test_errors = -1;  // from IPOPT's output when derivative_test is on
};

SolveResult solve_with_ipopt(BlockNlp& nlp, const SolverOptions& options);

// Max violation at z: of the row bounds (absolute, in the row's unit) and of the variable bounds
// relative to max(1, |bound|) (IPOPT's own bound relaxation is relative).

double max_violation(const BlockNlp& nlp, const std::vector<double>& z);

// Prints the `count` most violated rows (label, value, bounds) to stdout.
void print_worst_rows(const BlockNlp& nlp, const std::vector<double>& z, int count);

}  // namespace gaits::opt
