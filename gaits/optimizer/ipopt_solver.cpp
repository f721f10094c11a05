#include "gaits/optimizer/ipopt_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <dlfcn.h>
#include <malloc.h>

#include "gaits/optimizer/active_rank.hpp"

namespace gaits::opt {

namespace {

class Adapter : public Ipopt::TNLP {
 public:
  Adapter(BlockNlp& nlp, SolveResult& result, bool gauss_newton, const SolveResult* warm)
      : nlp_(nlp), result_(result), gauss_newton_(gauss_newton), warm_(warm) {
    for (int i = 0; i < nlp_.num_vars && gauss_newton_; ++i) {
      if (nlp_.objective_weight[static_cast<size_t>(i)] > 0.0) objective_diagonal_.push_back(i);
    }
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = nlp_.num_vars;
    m = nlp_.num_rows;
    nnz_jac = static_cast<Ipopt::Index>(nlp_.jac_row.size());
    nnz_h = static_cast<Ipopt::Index>(gauss_newton_ ? objective_diagonal_.size() : nlp_.hess_row.size());
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m, Ipopt::Number* g_l,
                       Ipopt::Number* g_u) override {
    std::copy(nlp_.x_lo.begin(), nlp_.x_lo.begin() + n, x_l);
    std::copy(nlp_.x_hi.begin(), nlp_.x_hi.begin() + n, x_u);
    std::copy(nlp_.g_lo.begin(), nlp_.g_lo.begin() + m, g_l);
    std::copy(nlp_.g_hi.begin(), nlp_.g_hi.begin() + m, g_u);
    return true;
  }
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_l,
                          Ipopt::Number* z_u, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override {
    if (init_z || init_lambda) {  // asked for by warm_start_init_point only, i.e. with warm_ set
      if (warm_ == nullptr) return false;
      if (init_z) {
        std::copy(warm_->bound_lo_mult.begin(), warm_->bound_lo_mult.begin() + n, z_l);
        std::copy(warm_->bound_hi_mult.begin(), warm_->bound_hi_mult.begin() + n, z_u);
      }
      if (init_lambda) std::copy(warm_->row_mult.begin(), warm_->row_mult.begin() + m, lambda);
    }
    if (init_x) {
      for (Ipopt::Index i = 0; i < n; ++i) {
        x[i] = std::min(std::max(nlp_.x0[static_cast<size_t>(i)], nlp_.x_lo[static_cast<size_t>(i)]),
                        nlp_.x_hi[static_cast<size_t>(i)]);
      }
    }
    return true;
  }
  bool get_scaling_parameters(Ipopt::Number& obj_scaling, bool& use_x_scaling, Ipopt::Index n,
                              Ipopt::Number* x_scaling, bool& use_g_scaling, Ipopt::Index m,
                              Ipopt::Number* g_scaling) override {
    obj_scaling = 1.0;
    use_x_scaling = true;
    use_g_scaling = true;
    std::copy(nlp_.var_scale.begin(), nlp_.var_scale.begin() + n, x_scaling);
    std::copy(nlp_.row_scale.begin(), nlp_.row_scale.begin() + m, g_scaling);
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = nlp_.objective(x);
    return true;
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    nlp_.objective_gradient(x, g);
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    nlp_.constraints(x, g);
    for (int i = 0; i < nlp_.num_rows; ++i) {
      if (!std::isfinite(g[i])) return false;
    }
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* iRow,
                  Ipopt::Index* jCol, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (size_t k = 0; k < nlp_.jac_row.size(); ++k) {
        iRow[k] = nlp_.jac_row[k];
        jCol[k] = nlp_.jac_col[k];
      }
    } else {
      nlp_.jacobian_values(x, values);
    }
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number sigma, Ipopt::Index,
              const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
              Ipopt::Number* values) override {
    if (gauss_newton_) {  // σ ∇²f = σ diag(w) on the weighted variables (HessianModel::kGaussNewton)
      for (size_t k = 0; k < objective_diagonal_.size(); ++k) {
        const int i = objective_diagonal_[k];
        if (values == nullptr) {
          iRow[k] = i;
          jCol[k] = i;
        } else {
          values[k] = sigma * nlp_.objective_weight[static_cast<size_t>(i)];
        }
      }
      return true;
    }
    if (values == nullptr) {
      for (size_t k = 0; k < nlp_.hess_row.size(); ++k) {
        iRow[k] = nlp_.hess_row[k];
        jCol[k] = nlp_.hess_col[k];
      }
    } else {
      nlp_.hessian_values(x, sigma, lambda, values);
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x, const Ipopt::Number* z_l,
                         const Ipopt::Number* z_u, Ipopt::Index m, const Ipopt::Number*, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    result_.z.assign(x, x + n);
    result_.bound_lo_mult.assign(z_l, z_l + n);
    result_.bound_hi_mult.assign(z_u, z_u + n);
    result_.row_mult.assign(lambda, lambda + m);
    result_.objective = obj_value;
    result_.optimal = status == Ipopt::SUCCESS;
    switch (status) {
      case Ipopt::SUCCESS: result_.status = "Solve_Succeeded"; break;
      case Ipopt::STOP_AT_ACCEPTABLE_POINT: result_.status = "Solved_To_Acceptable_Level"; break;
      case Ipopt::MAXITER_EXCEEDED: result_.status = "Maximum_Iterations_Exceeded"; break;
      case Ipopt::LOCAL_INFEASIBILITY: result_.status = "Infeasible_Problem_Detected"; break;
      case Ipopt::RESTORATION_FAILURE: result_.status = "Restoration_Failed"; break;
      default: result_.status = "Failed(" + std::to_string(static_cast<int>(status)) + ")"; break;
    }
  }

 private:
  BlockNlp& nlp_;
  SolveResult& result_;
  bool gauss_newton_;
  const SolveResult* warm_;
  std::vector<int> objective_diagonal_;  // kGaussNewton: the variables with w > 0
};

}  // namespace

const char* hessian_model_name(HessianModel h) {
  switch (h) {
    case HessianModel::kLbfgs: return "lbfgs";
    case HessianModel::kExact: return "exact";
    case HessianModel::kGaussNewton: return "gauss-newton";
  }
  return "?";
}

bool parse_hessian_model(const std::string& name, HessianModel* h) {
  for (HessianModel m : {HessianModel::kLbfgs, HessianModel::kExact, HessianModel::kGaussNewton}) {
    if (name == hessian_model_name(m)) {
      *h = m;
      return true;
    }
  }
  return false;
}

double max_violation(const BlockNlp& nlp, const std::vector<double>& z) {
  std::vector<double> g(static_cast<size_t>(nlp.num_rows));
  nlp.constraints(z.data(), g.data());
  double worst = 0.0;
  for (int i = 0; i < nlp.num_rows; ++i) {
    worst = std::max({worst, nlp.g_lo[static_cast<size_t>(i)] - g[static_cast<size_t>(i)],
                      g[static_cast<size_t>(i)] - nlp.g_hi[static_cast<size_t>(i)]});
  }
  for (int i = 0; i < nlp.num_vars; ++i) {
    const size_t k = static_cast<size_t>(i);
    worst = std::max({worst, (nlp.x_lo[k] - z[k]) / std::max(1.0, std::fabs(nlp.x_lo[k])),
                      (z[k] - nlp.x_hi[k]) / std::max(1.0, std::fabs(nlp.x_hi[k]))});
  }
  return worst;
}

void print_worst_rows(const BlockNlp& nlp, const std::vector<double>& z, int count) {
  std::vector<double> g(static_cast<size_t>(nlp.num_rows));
  nlp.constraints(z.data(), g.data());
  std::vector<std::pair<double, int>> v;
  for (int i = 0; i < nlp.num_rows; ++i) {
    const size_t k = static_cast<size_t>(i);
    v.push_back({std::max({0.0, nlp.g_lo[k] - g[k], g[k] - nlp.g_hi[k]}), i});
  }
  for (int i = 0; i < nlp.num_vars; ++i) {
    const size_t k = static_cast<size_t>(i);
    v.push_back({std::max({0.0, (nlp.x_lo[k] - z[k]) / std::max(1.0, std::fabs(nlp.x_lo[k])),
                           (z[k] - nlp.x_hi[k]) / std::max(1.0, std::fabs(nlp.x_hi[k]))}),
                 nlp.num_rows + i});
  }
  std::sort(v.rbegin(), v.rend());
  for (int i = 0; i < count && i < static_cast<int>(v.size()); ++i) {
    const size_t k = static_cast<size_t>(v[static_cast<size_t>(i)].second);
    if (k >= static_cast<size_t>(nlp.num_rows)) {
      const size_t j = k - static_cast<size_t>(nlp.num_rows);
      std::printf("  variable %-19zu x %+.4e  [%+.3e, %+.3e]  viol %.3e\n", j, z[j], nlp.x_lo[j], nlp.x_hi[j],
                  v[static_cast<size_t>(i)].first);
      continue;
    }
    std::printf("  %-28s g %+.4e  [%+.3e, %+.3e]  viol %.3e\n", nlp.row_label[k].c_str(), g[k], nlp.g_lo[k],
                nlp.g_hi[k], v[static_cast<size_t>(i)].first);
  }
}

namespace {
// SCOTCH's ordering draws from one process-wide pseudo-random generator (fixed seed), so the n-th
// solve of a process ordered its KKT system differently from the first: a solve's rounding, hence
// its iteration count and, between local optima, its result, depended on how many solves the
// process had run before (the full model's cold solve: 55 iterations in gait-opt, 97 as the fifth
// solve of gait-bench). Resetting the generator before each solve makes every solve the same as
// in a fresh process. Looked up at run time: MUMPS links SCOTCH, the optimizer does not, and a
// MUMPS built with another ordering library needs no reset.
void reset_scotch_random_state() {
  using ResetFn = void (*)();
  static const ResetFn reset = reinterpret_cast<ResetFn>(dlsym(RTLD_DEFAULT, "SCOTCH_randomReset"));
  if (reset != nullptr) reset();
}
}  // namespace

SolveResult solve_with_ipopt(BlockNlp& nlp, const SolverOptions& o, const SolveResult* warm) {
  SolveResult result;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::OptionsList& opt = *app->Options();
  opt.SetNumericValue("tol", o.tol);
  opt.SetNumericValue("constr_viol_tol", o.constr_viol_tol);
  opt.SetIntegerValue("max_iter", o.max_iter);
  opt.SetIntegerValue("print_level", o.print_level);
  opt.SetStringValue("linear_solver", "mumps");
  opt.SetIntegerValue("mumps_pivot_order", o.mumps_pivot_order);
  opt.SetIntegerValue("mumps_mem_percent", 50);
  if (o.mumps_permuting_scaling >= 0) opt.SetIntegerValue("mumps_permuting_scaling", o.mumps_permuting_scaling);
  opt.SetStringValue("hessian_approximation", o.hessian == HessianModel::kLbfgs ? "limited-memory" : "exact");
  opt.SetIntegerValue("limited_memory_max_history", o.lbfgs_history);
  opt.SetStringValue("mu_strategy", "adaptive");
  // Adaptive μ by Mehrotra's probing heuristic with the affine-scaling corrector, without the
  // fall-back to monotone mode, and no least-squares estimate of the initial constraint
  // multipliers (they start at 0). Measured (docs/gaits.md, cold solves under the bound_push
  // probes): simple 34–36 → 25–29 iterations, full 39–46 → 42–50, the seeded full solve's seed
  // 108 → 72, the library 35 → 19 s; same optima.
  opt.SetStringValue("mu_oracle", "probing");
  opt.SetStringValue("corrector_type", "affine");
  opt.SetStringValue("adaptive_mu_globalization", "never-monotone-mode");
  opt.SetNumericValue("constr_mult_init_max", 0.0);
  if (o.user_scaling) opt.SetStringValue("nlp_scaling_method", "user-scaling");
  opt.SetStringValue("fixed_variable_treatment", "make_parameter");
  // IPOPT relaxes every bound by bound_relax_factor (1e-8) × max(1, |bound|) and by default projects
  // the final x back onto the original bounds, which moves a torque at its 195 N·m limit by up to
  // 2e-6 N·m and so breaks the equations of motion by as much. Return IPOPT's own iterate instead:
  // rows hold to the tolerance, bounds to 1e-8 relative (max_violation measures exactly this).
  opt.SetStringValue("honor_original_bounds", "no");
  if (!o.output_file.empty()) opt.SetStringValue("output_file", o.output_file);
  if (o.max_cpu_time_s > 0.0) opt.SetNumericValue("max_cpu_time", o.max_cpu_time_s);
  if (o.acceptable_tol > 0.0) {
    opt.SetNumericValue("acceptable_tol", o.acceptable_tol);
    opt.SetNumericValue("acceptable_constr_viol_tol", o.constr_viol_tol);
    opt.SetNumericValue("acceptable_obj_change_tol", o.acceptable_obj_change_tol);
    opt.SetIntegerValue("acceptable_iter", o.acceptable_iter);
  }
  const bool warm_ok = warm != nullptr && warm->bound_lo_mult.size() == static_cast<size_t>(nlp.num_vars) &&
                       warm->row_mult.size() == static_cast<size_t>(nlp.num_rows);
  if (warm_ok) {
    // Start at the given primal-dual point, barely pushed off the bounds, with a barrier small
    // enough not to pull it back to the centre: the iterate is nearly optimal already.
    opt.SetStringValue("warm_start_init_point", "yes");
    opt.SetNumericValue("mu_init", o.warm_mu_init);
    opt.SetNumericValue("warm_start_bound_push", o.warm_bound_push);
    opt.SetNumericValue("warm_start_bound_frac", o.warm_bound_push);
    opt.SetNumericValue("warm_start_slack_bound_push", o.warm_bound_push);
    opt.SetNumericValue("warm_start_slack_bound_frac", o.warm_bound_push);
    opt.SetNumericValue("warm_start_mult_bound_push", o.warm_bound_push);
  }
  if (o.derivative_test) {
    opt.SetStringValue("derivative_test", o.hessian == HessianModel::kExact ? "second-order" : "first-order");
    opt.SetNumericValue("derivative_test_tol", o.derivative_test_tol);
    opt.SetStringValue("derivative_test_print_all", "no");
    opt.SetNumericValue("derivative_test_perturbation", 1e-7);
    // At a random point near the initial guess (IPOPT's fixed-seed perturbation, relative 0.01):
    // exactly at the symmetric standing guess, IPOPT's finite differences of six full-model
    // dynamics entries in the base yaw column disagree with AD by 1.6e-3 relative (step 1e-7);
    // at the perturbed point every entry of both models agrees within 1e-4.
    opt.SetNumericValue("point_perturbation_radius", 0.01);
  }
  if (app->Initialize() != Ipopt::Solve_Succeeded) {
    result.status = "IPOPT initialisation failed";
    return result;
  }
  nlp.eval_seconds = 0.0;
  nlp.eval_calls = 0;
  Ipopt::SmartPtr<Ipopt::TNLP> tnlp =
      new Adapter(nlp, result, o.hessian == HessianModel::kGaussNewton, warm_ok ? warm : nullptr);
  // Deterministic ordering: SCOTCH 7 orders with threads by default, and their interleaving
  // changes the ordering, hence the factors' rounding, run to run (the full model's iterate after
  // one iteration differed in every run). One thread makes it bit-identical and is no slower on
  // this NLP (IPOPT 1.90 vs 1.97 s over the full model's first 30 iterations). SCOTCH reads the
  // variable when it orders, i.e. inside OptimizeTNLP.
  setenv("SCOTCH_PTHREAD_NUMBER", "1", 1);
  // MUMPS allocates its factor workspace (≈ 7 MB on the simple model) for every factorisation and
  // frees it after. Above glibc's mmap threshold each is a fresh mapping whose pages fault in as
  // the fronts are cleared (4 % of the simple solve's samples in perf); below it, with no trimming,
  // the heap keeps them. The threshold's maximum is 32 MiB (64-bit glibc).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  reset_scotch_random_state();
  const auto t0 = std::chrono::steady_clock::now();
  const Ipopt::ApplicationReturnStatus st = app->OptimizeTNLP(tnlp);
  result.total_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  result.eval_seconds = nlp.eval_seconds;
  result.ipopt_seconds = result.total_seconds - result.eval_seconds;
  if (Ipopt::IsValid(app->Statistics())) result.iterations = app->Statistics()->IterationCount();
  if (st == Ipopt::Solve_Succeeded) result.optimal = true;
  if (!result.z.empty()) result.max_violation = max_violation(nlp, result.z);
  if (!result.z.empty() && o.print_level > 0 && (!result.optimal || result.max_violation > o.constr_viol_tol)) {
    print_worst_rows(nlp, result.z, 15);
  }
  if (o.rank_report && !result.z.empty()) {
    // Active within 1e-6 (relative), rank cut at 1e-9 of the largest pivot.
    print_active_rank(active_constraint_rank(nlp, result.z, 1e-6, 1e-9), 40);
  }
  return result;
}

}  // namespace gaits::opt
