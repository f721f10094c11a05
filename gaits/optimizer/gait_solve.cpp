#include "gaits/optimizer/gait_solve.hpp"

#include <algorithm>
#include <string>

namespace gaits::opt {

namespace {

// The solve of gait_solve.hpp's "Newton finish": Gauss-Newton until IPOPT's acceptable level (or
// optimal), then, if not optimal, the exact Hessian from that primal-dual point.
struct PolishedResult : SolveResult {
  std::string hessian;
};
PolishedResult newton_polished(BlockNlp& nlp, const SolverOptions& options, const SolveResult* warm) {
  const bool polish = options.hessian == HessianModel::kGaussNewton && options.max_iter > 0;
  SolverOptions first = options;
  if (polish) {
    first.acceptable_tol = 1.0;  // the scaled dual error is what stalls; the other two decide
    first.acceptable_obj_change_tol = 1e-8;
    first.acceptable_iter = options.polish_acceptable_iter;
    // Measured (simple model, v_x 0.6, v_y ±0.1, warm from v_y = 0): 3000 Gauss-Newton iterations
    // (478 s) without reaching the acceptable level, then the exact Hessian was optimal in 6. Its
    // Gauss-Newton stage is on the optimum's cost by iteration ~50 and then wanders (constraint
    // violation 1e-5 … 2e-3): with the cap at 400, 403 iterations / 80 s (`gait-opt --model
    // simple --vx 0.6 --vy 0.1`); at 100, 103 / 13.3 s to the same cost (2e-6). Every other
    // Gauss-Newton solve measured ends before 100 (the longest, the simple model on the full grid
    // that seeds the full table: 111 before, now 100 + 6 exact).
    first.max_iter = std::min(options.max_iter, options.max_gauss_newton_iter);
  }
  PolishedResult r;
  static_cast<SolveResult&>(r) = solve_with_ipopt(nlp, first, warm);
  r.hessian = hessian_model_name(options.hessian);
  if (!polish || r.optimal || r.z.empty()) return r;
  nlp.x0 = r.z;
  SolverOptions second = options;
  second.hessian = HessianModel::kExact;
  second.warm_mu_init = second.warm_bound_push = 1e-9;  // the Newton finish of a nearly optimal iterate
  const SolveResult p = solve_with_ipopt(nlp, second, &r);
  const int gn_iterations = r.iterations;
  const double gn_ipopt = r.ipopt_seconds, gn_eval = r.eval_seconds, gn_total = r.total_seconds;
  static_cast<SolveResult&>(r) = p;
  r.iterations += gn_iterations;
  r.ipopt_seconds += gn_ipopt;
  r.eval_seconds += gn_eval;
  r.total_seconds += gn_total;
  r.hessian = std::string(hessian_model_name(options.hessian)) + " (" + std::to_string(gn_iterations) +
              " it), then exact (" + std::to_string(p.iterations) + " it)";
  return r;
}

template <CassieModelKind kKind>
std::vector<GaitSolution> solve_model(const GaitSettings& settings, const SolverOptions& options,
                                      const std::vector<const GaitSolution*>& warm) {
  GaitProblem<kKind> problem(settings);
  SolverOptions own_options = options;  // the model's MUMPS matching (SolverOptions::mumps_permuting_scaling)
  if (kKind == CassieModelKind::kSimple && own_options.mumps_permuting_scaling < 0) {
    own_options.mumps_permuting_scaling = 0;
  }
  const int n_steps = static_cast<int>(problem.steps.size());
  for (int i = 0; i < n_steps && i < static_cast<int>(warm.size()); ++i) {
    if (warm[static_cast<size_t>(i)] != nullptr) problem.warm_start(*warm[static_cast<size_t>(i)], i);
  }
  SolveResult duals;
  const bool warm_duals = own_options.warm_start_duals && problem.warm_start_multipliers(warm, duals);
  const PolishedResult r = newton_polished(problem.nlp(), own_options, warm_duals ? &duals : nullptr);
  std::vector<GaitSolution> out(static_cast<size_t>(n_steps));
  for (int i = 0; i < n_steps; ++i) {
    GaitSolution& s = out[static_cast<size_t>(i)];
    const StepVars& step = problem.steps[static_cast<size_t>(i)];
    s.cost = r.objective;
    if (!r.z.empty()) {
      problem.extract(r.z, s, i);
      problem.extract_multipliers(r, s, i);
      if (n_steps > 1) {
        s.cost = 0.0;
        const BlockNlp& nlp = problem.nlp();
        for (int k = step.first_var; k < step.first_var + step.num_vars; ++k) {
          const double zk = r.z[static_cast<size_t>(k)];
          s.cost += 0.5 * nlp.objective_weight[static_cast<size_t>(k)] * zk * zk;
        }
      }
    }
    s.status = r.status;
    s.hessian = r.hessian;
    s.optimal = r.optimal;
    s.iterations = r.iterations;
    s.ipopt_seconds = r.ipopt_seconds;
    s.eval_seconds = r.eval_seconds;
    s.total_seconds = r.total_seconds;
    s.max_violation = r.max_violation;
    GaitSettings own = settings;
    own.vy_mps = step.vy_mps;
    s.settings_hash = own.hash();
  }
  return out;
}
}  // namespace

std::vector<GaitSolution> solve_gait_steps(CassieModelKind kind, const GaitSettings& settings,
                                           const SolverOptions& options, const std::vector<const GaitSolution*>& warm) {
  return kind == CassieModelKind::kFull ? solve_model<CassieModelKind::kFull>(settings, options, warm)
                                        : solve_model<CassieModelKind::kSimple>(settings, options, warm);
}

GaitSolution solve_gait(CassieModelKind kind, const GaitSettings& settings, const SolverOptions& options,
                        const GaitSolution* warm) {
  GaitSettings one = settings;
  one.vy_mps = 0.0;
  return solve_gait_steps(kind, one, options, {warm}).front();
}

GaitSolution secant_prediction(const GaitSolution& a, const GaitSolution& b, double r) {
  GaitSolution p = b;
  if (a.z.size() != b.z.size() || a.row_mult.size() != b.row_mult.size() ||
      a.bound_lo_mult.size() != b.bound_lo_mult.size() || a.bound_hi_mult.size() != b.bound_hi_mult.size() ||
      a.close_row_mult.size() != b.close_row_mult.size()) {
    return p;
  }
  auto extrapolate = [r](const std::vector<double>& va, std::vector<double>& vb, bool nonnegative) {
    for (size_t i = 0; i < vb.size(); ++i) {
      vb[i] += r * (vb[i] - va[i]);
      if (nonnegative && vb[i] < 0.0) vb[i] = 0.0;
    }
  };
  extrapolate(a.z, p.z, false);
  extrapolate(a.bound_lo_mult, p.bound_lo_mult, true);
  extrapolate(a.bound_hi_mult, p.bound_hi_mult, true);
  extrapolate(a.row_mult, p.row_mult, false);
  extrapolate(a.close_row_mult, p.close_row_mult, false);
  return p;
}

}  // namespace gaits::opt
