// gait-opt: solve the stepping-in-place gait of one model and (optionally) write its table.
//   build/host/gait-opt --model simple|full [--vx V] [--vy V] [--hessian lbfgs|exact|gauss-newton] [--seed-simple]
//                       [--table gaits/gait_table_stepping_simple.cpp --symbol kGaitSteppingSimple]
// --vy ≠ 0 solves the two-step orbit (gait_problem.hpp) and prints both steps; its tables are
// written by gait-library, so --table needs v_y = 0.
// --rank prints the numerical rank of the active constraints at the solution and the dependent
// rows (gaits/optimizer/active_rank.hpp).
// --hessian picks the step's Hessian model (gaits/optimizer/ipopt_solver.hpp; default gauss-newton).
// --check runs IPOPT's derivative checker at the initial point (first order; second order too with
// --hessian exact) and no iterations.
// --no-touchdown, --no-envelope, --no-damping drop issue 19's touchdown bounds, torque–speed
// envelope and joint damping (to measure what each costs).
// --ds, --ss, --lift and --swing-spring-accel override the model's default settings
// (gaits/optimizer/gait_problem.hpp has what each means and what was measured with it).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "gaits/optimizer/gait_solve.hpp"
#include "gaits/optimizer/table_writer.hpp"

int main(int argc, char** argv) {
  using namespace gaits::opt;
  std::string model = "simple", table, symbol = "kGait";
  bool seed_simple = false;
  SolverOptions options;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::string(argv[i]) == "--model") model = argv[i + 1];
  GaitSettings settings =
      default_gait_settings(model == "full" ? CassieModelKind::kFull : CassieModelKind::kSimple);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--model" && i + 1 < argc) model = argv[++i];
    else if (a == "--table" && i + 1 < argc) table = argv[++i];
    else if (a == "--symbol" && i + 1 < argc) symbol = argv[++i];
    else if (a == "--vx" && i + 1 < argc) settings.vx_mps = std::atof(argv[++i]);
    else if (a == "--vy" && i + 1 < argc) settings.vy_mps = std::atof(argv[++i]);
    else if (a == "--rate-weight" && i + 1 < argc) settings.base_rate_weight = std::atof(argv[++i]);
    else if (a == "--pelvis-z" && i + 2 < argc) {
      settings.pelvis_z_lo_m = std::atof(argv[++i]);
      settings.pelvis_z_hi_m = std::atof(argv[++i]);
    }
    else if (a == "--hessian" && i + 1 < argc && parse_hessian_model(argv[i + 1], &options.hessian)) ++i;
    else if (a == "--seed-simple") seed_simple = true;
    else if (a == "--quiet") options.print_level = 0;
    else if (a == "--rank") options.rank_report = true;
    else if (a == "--check") {
      options.derivative_test = true;
      options.max_iter = 0;
    }
    else if (a == "--max-iter" && i + 1 < argc) options.max_iter = std::atoi(argv[++i]);
    else if (a == "--ds" && i + 1 < argc) settings.ds_intervals = std::atoi(argv[++i]);
    else if (a == "--lift" && i + 2 < argc) {
      settings.lift_unload_N = std::atof(argv[++i]);
      settings.lift_friction_mu = std::atof(argv[++i]);
    }
    else if (a == "--ss" && i + 1 < argc) settings.ss_intervals = std::atoi(argv[++i]);
    else if (a == "--swing-spring-accel" && i + 1 < argc) settings.swing_spring_max_accel_radps2 = std::atof(argv[++i]);
    else if (a == "--no-touchdown") settings.touchdown_bounds = false;
    else if (a == "--no-envelope") settings.torque_speed_envelope = false;
    else if (a == "--no-damping") settings.joint_damping = false;
    else {
      std::fprintf(stderr, "usage: %s --model simple|full [--vx M_PER_S] [--vy M_PER_S] [--pelvis-z LO HI]\n"
                   "          [--hessian lbfgs|exact|gauss-newton]\n"
                   "          [--seed-simple] [--quiet]\n"
                   "          [--check] [--max-iter N] [--ds N] [--ss N] [--lift UNLOAD_N MU] [--rank]\n"
                   "          [--swing-spring-accel RAD_PER_S2] [--no-touchdown] [--no-envelope] [--no-damping]\n"
                   "          [--table FILE --symbol NAME]\n", argv[0]);
      return 2;
    }
  }
  const CassieModelKind kind = model == "full" ? CassieModelKind::kFull : CassieModelKind::kSimple;
  if (!table.empty() && settings.vy_mps != 0.0) {
    std::fprintf(stderr, "--table needs --vy 0 (lateral gaits are baked by gait-library)\n");
    return 2;
  }
  std::vector<GaitSolution> seed;
  std::vector<const GaitSolution*> warm;
  if (seed_simple && kind == CassieModelKind::kFull) {
    // On the full model's grid (the seed is mapped node by node).
    seed = solve_gait_steps(CassieModelKind::kSimple, settings, options);
    std::printf("seed: simple model %s, %d iterations, total %.3f s\n", seed[0].status.c_str(), seed[0].iterations,
                seed[0].total_seconds);
    for (const GaitSolution& g : seed) warm.push_back(g.z.empty() ? nullptr : &g);
  }
  const std::vector<GaitSolution> steps = solve_gait_steps(kind, settings, options, warm);
  for (size_t k = 0; k < steps.size(); ++k) {
    const GaitSolution& g = steps[k];
    // FNV-1a of the solution's bytes: two runs agree bit for bit iff their fingerprints agree.
    unsigned long long fingerprint = 1469598103934665603ull;
    for (const double v : g.z) {
      const unsigned char* b = reinterpret_cast<const unsigned char*>(&v);
      for (size_t j = 0; j < sizeof v; ++j) fingerprint = (fingerprint ^ b[j]) * 1099511628211ull;
    }
    const std::string which = steps.size() > 1 ? (k == 0 ? " step A" : " step B") : "";
    std::printf("%s model%s: %s, %d iterations, cost %.9g, max violation %.3g, IPOPT %.3f s, evaluation %.3f s, "
                "total %.3f s, vy %+.3f, T_ds %.4f s, solution %016llx\n",
                model.c_str(), which.c_str(), g.status.c_str(), g.iterations, g.cost, g.max_violation,
                g.ipopt_seconds, g.eval_seconds, g.total_seconds, g.vy_mps, g.ds_duration_s, fingerprint);
  }
  const GaitSolution& s = steps.front();
  if (!table.empty()) {
    if (!s.optimal) {
      std::fprintf(stderr, "not optimal; table not written\n");
      return 1;
    }
    std::string generator = "build/host/gait-opt";
    if (!seed.empty()) {
      char buf[160];
      std::snprintf(buf, sizeof buf, " (seeded by the simple model: %d iterations, %.1f s)", seed[0].iterations,
                    seed[0].total_seconds);
      generator += buf;
    }
    if (!write_gait_table(s, symbol, table, generator)) {
      std::fprintf(stderr, "cannot write %s\n", table.c_str());
      return 1;
    }
    std::printf("wrote %s\n", table.c_str());
  }
  return s.optimal ? 0 : 1;
}
