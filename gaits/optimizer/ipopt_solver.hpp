#pragma once
// IPOPT on a BlockNlp (host-only). Settings measured on this NLP (docs/gaits.md): MUMPS with a
// single-threaded SCOTCH ordering (deterministic), mumps_mem_percent 50, the matching per model,
// user scaling, adaptive μ by the probing oracle with the affine corrector, and the Hessian model
// of the step (HessianModel below, Gauss-Newton by default).
#include <string>
#include <vector>

#include "gaits/optimizer/nlp_blocks.hpp"

namespace gaits::opt {

// What IPOPT's step uses for the Hessian of the Lagrangian L = σ f + Σ μ_i g_i:
//  - kLbfgs: IPOPT's limited-memory quasi-Newton approximation of ∇²L;
//  - kExact: ∇²L itself, the constraints' curvature by the tape (ad_tape.hpp);
//  - kGaussNewton: σ ∇²f only. The gait objective ½ Σ w_i z_i² is a sum of squares, so this is the
//    constrained Gauss-Newton method: the step minimises the objective's exact quadratic model
//    subject to the linearised constraints, and drops Σ μ_i ∇²g_i. The model is positive
//    semidefinite and constant (no second derivatives, no inertia correction for curvature), and
//    the KKT matrix is as sparse as the Jacobian makes it. Convergence is linear rather than
//    superlinear, at a rate set by the neglected curvature; IPOPT's filter line search keeps it
//    global, and the point it stops at is a KKT point of the same NLP (the optimality test uses
//    the true gradient of L). Measured fastest for the same optimum on both models (docs/gaits.md).
enum class HessianModel { kLbfgs, kExact, kGaussNewton };
const char* hessian_model_name(HessianModel h);          // "lbfgs", "exact", "gauss-newton"
bool parse_hessian_model(const std::string& name, HessianModel* h);

struct SolverOptions {
  HessianModel hessian = HessianModel::kGaussNewton;
  int lbfgs_history = 20;  // IPOPT's default 6: 394 → 357 iterations on the full model
  double tol = 1e-6;
  double constr_viol_tol = 1e-6;
  int max_iter = 1000;
  int print_level = 5;  // IPOPT's per-iteration lines
  // MUMPS's fill-reducing ordering (ICNTL(7)): SCOTCH (3). IPOPT seconds per Gauss-Newton
  // iteration (docs/gaits.md): simple model SCOTCH 44 ms, PORD (4) 41, AMF (2, MUMPS's automatic
  // choice for it) 65, AMD (0) 69, QAMD (6) 143; full model SCOTCH 69 ms (the automatic choice),
  // PORD 212. Debian's sequential MUMPS has no METIS. SCOTCH runs single-threaded (solve_with_ipopt
  // sets SCOTCH_PTHREAD_NUMBER=1), which makes it deterministic.
  int mumps_pivot_order = 3;
  // MUMPS's maximum-weight matching before the ordering (ICNTL(6), IPOPT's
  // mumps_permuting_scaling); −1: the model's own choice (solve_gait_steps), measured per model
  // (docs/gaits.md): 0 (none) for the simple model, whose solve's IPOPT time is a fifth shorter
  // without it (0.58 against 0.73 s, 25 iterations either way); IPOPT's default (7, automatic)
  // for the full model, whose cold solves under the bound_push probes took 46–85 iterations
  // without it against 42–50 with it.
  int mumps_permuting_scaling = -1;
  bool user_scaling = true;   // BlockNlp::var_scale / row_scale instead of gradient-based scaling
  bool derivative_test = false;  // IPOPT's first- and second-order derivative checker
  double derivative_test_tol = 1e-4;
  std::string output_file;  // optional IPOPT log
  bool rank_report = false;  // after the solve: rank of the active constraints (active_rank.hpp)
  // IPOPT's acceptable-level stop (0: IPOPT's defaults): after `acceptable_iter` consecutive iterates with the
  // constraint violation ≤ constr_viol_tol, the scaled NLP error ≤ acceptable_tol and the relative
  // objective change ≤ acceptable_obj_change_tol, stop with Solved_To_Acceptable_Level. What the
  // Gauss-Newton stage of a polished solve (gait_solve.hpp) ends with when it stalls.
  double acceptable_tol = 0.0;
  double acceptable_obj_change_tol = 1e20;
  int acceptable_iter = 15;
  // The barrier and the bound pushes of a primal-dual warm start (solve_with_ipopt with `warm`):
  // 1e-9 for the Newton finish of a nearly optimal iterate (gait_solve.hpp); a neighbouring gait's
  // point (the library's continuation, gait_solve.hpp) is further from its optimum.
  double warm_mu_init = 1e-9;
  double warm_bound_push = 1e-9;
  // solve_gait_steps: start from the warm solutions' multipliers too (a primal-dual warm start with
  // warm_mu_init, warm_bound_push) when every step has a source of its own layout.
  bool warm_start_duals = false;
  // The acceptable iterates in a row after which a Gauss-Newton stage stops for the exact-Hessian
  // finish (gait_solve.hpp).
  int polish_acceptable_iter = 10;
  // The most Gauss-Newton iterations before the exact-Hessian finish (gait_solve.hpp).
  int max_gauss_newton_iter = 100;
  // IPOPT's max_cpu_time per call [s] (0: none): make bench-gaits bounds its slowest rows with it.
  double max_cpu_time_s = 0.0;
};

struct SolveResult {
  std::vector<double> z;
  // IPOPT's final multipliers: of the lower and upper variable bounds and of the rows (a warm start).
  std::vector<double> bound_lo_mult, bound_hi_mult, row_mult;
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

// Solves from nlp.x0; with `warm` (a previous result at or near nlp.x0 with its multipliers) IPOPT
// starts from that primal-dual point (warm_start_init_point) with a small barrier, for a Newton
// finish of an iterate that is nearly optimal already.
SolveResult solve_with_ipopt(BlockNlp& nlp, const SolverOptions& options, const SolveResult* warm = nullptr);

// Max violation at z: of the row bounds (absolute, in the row's unit) and of the variable bounds
// relative to max(1, |bound|) (IPOPT's own bound relaxation is relative).

double max_violation(const BlockNlp& nlp, const std::vector<double>& z);

// Prints the `count` most violated rows (label, value, bounds) to stdout.
void print_worst_rows(const BlockNlp& nlp, const std::vector<double>& z, int count);

}  // namespace gaits::opt
