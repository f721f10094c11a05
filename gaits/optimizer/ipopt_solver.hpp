#pragma once
// IPOPT on a BlockNlp (host-only). Settings measured on this NLP (docs/gaits.md): MUMPS with its
// automatic ordering and single-threaded SCOTCH (deterministic), mumps_mem_percent 50, user
// scaling, L-BFGS Hessian with 20 pairs.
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
  // MUMPS's automatic choice (7). Debian's sequential MUMPS has no METIS (5 falls back to the
  // same choice); it picks AMF for the simple model's KKT system and SCOTCH for the full model's
  // (identical iterates to forcing 2 and 3). SCOTCH runs single-threaded (solve_with_ipopt sets
  // SCOTCH_PTHREAD_NUMBER=1), which makes both deterministic. Over the full model's first 30
  // iterations IPOPT took 1.9 s with SCOTCH, 4.5 s with PORD (4), 6.3 s with AMF (2), 22.4 s with
  // QAMD (6): docs/gaits.md.
  int mumps_pivot_order = 7;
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
