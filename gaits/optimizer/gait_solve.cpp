#include "gaits/optimizer/gait_solve.hpp"

namespace gaits::opt {

namespace {
template <CassieModelKind kKind>
GaitSolution solve_model(const GaitSettings& settings, const SolverOptions& options, const GaitSolution* warm) {
  GaitProblem<kKind> problem(settings);
  if (warm != nullptr) problem.warm_start(*warm);
  const SolveResult r = solve_with_ipopt(problem.nlp(), options);
  GaitSolution s;
  if (!r.z.empty()) problem.extract(r.z, s);
  s.cost = r.objective;
  s.status = r.status;
  s.hessian = hessian_model_name(options.hessian);
  s.optimal = r.optimal;
  s.iterations = r.iterations;
  s.ipopt_seconds = r.ipopt_seconds;
  s.eval_seconds = r.eval_seconds;
  s.total_seconds = r.total_seconds;
  s.max_violation = r.max_violation;
  s.settings_hash = settings.hash();
  return s;
}
}  // namespace

GaitSolution solve_gait(CassieModelKind kind, const GaitSettings& settings, const SolverOptions& options,
                        const GaitSolution* warm) {
  return kind == CassieModelKind::kFull ? solve_model<CassieModelKind::kFull>(settings, options, warm)
                                        : solve_model<CassieModelKind::kSimple>(settings, options, warm);
}

}  // namespace gaits::opt
