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
#include "hal/posix/cli_args.hpp"
#include "gaits/optimizer/table_writer.hpp"

int main(int argc, char** argv) {
  using namespace gaits::opt;
  std::string model = "simple", table, symbol = "kGait";
  bool seed_simple = false;
  SolverOptions options;
  const char* const kUsage =
      "usage: gait-opt --model simple|full [--vx M_PER_S] [--vy M_PER_S] [--pelvis-z LO HI]\n"
      "          [--hessian lbfgs|exact|gauss-newton]\n"
      "          [--seed-simple] [--quiet]\n"
      "          [--check] [--max-iter N] [--ds N] [--ss N] [--lift UNLOAD_N MU] [--rank]\n"
      "          [--swing-spring-accel RAD_PER_S2] [--rate-weight W]\n"
      "          [--no-touchdown] [--no-envelope] [--no-damping] [--impact-friction]\n"
      "          [--table FILE --symbol NAME]\n";
  // The model first: the other options override its default settings.
  static const char* const kModels[] = {"simple", "full", nullptr};
  int model_index = 0;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--model") model = argv[i + 1];
  }
  std::string error;
  if (!cli::parse_choice("--model", model.c_str(), kModels, &model_index, &error)) {
    std::fprintf(stderr, "gait-opt: %s\n%s", error.c_str(), kUsage);
    return 2;
  }
  GaitSettings settings =
      default_gait_settings(model == "full" ? CassieModelKind::kFull : CassieModelKind::kSimple);
  // Ranges: what the model and the solver can mean (speeds beyond the library's, grids that fit
  // in memory, physical loads and friction), so a typo is an error and not a huge allocation.
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is_help()) {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (args.is("--model")) args.take(&model);
    else if (args.is("--table")) args.take(&table);
    else if (args.is("--symbol")) args.take(&symbol);
    else if (args.is("--vx")) args.take_double(-2.0, 2.0, &settings.vx_mps);
    else if (args.is("--vy")) args.take_double(-1.0, 1.0, &settings.vy_mps);
    else if (args.is("--rate-weight")) args.take_double(0.0, 1e6, &settings.base_rate_weight);
    else if (args.is("--pelvis-z")) {
      if (args.take_double(0.3, 1.5, &settings.pelvis_z_lo_m) && args.take_double(0.3, 1.5, &settings.pelvis_z_hi_m) &&
          !(settings.pelvis_z_lo_m < settings.pelvis_z_hi_m)) {
        args.fail("--pelvis-z: LO must be below HI");
      }
    } else if (args.is("--hessian")) {
      const char* name = nullptr;
      if (args.take(&name) && !parse_hessian_model(name, &options.hessian)) {
        args.fail(std::string("--hessian: '") + name + "' is not one of lbfgs, exact, gauss-newton");
      }
    } else if (args.is("--seed-simple")) seed_simple = true;
    else if (args.is("--quiet")) options.print_level = 0;
    else if (args.is("--rank")) options.rank_report = true;
    else if (args.is("--check")) {
      options.derivative_test = true;
      options.max_iter = 0;
    } else if (args.is("--max-iter")) args.take_int(0, 100000, &options.max_iter);
    else if (args.is("--ds")) args.take_int(2, 200, &settings.ds_intervals);
    else if (args.is("--ss")) args.take_int(2, 200, &settings.ss_intervals);
    else if (args.is("--lift")) {
      if (args.take_double(0.0, 2000.0, &settings.lift_unload_N)) args.take_double(0.0, 5.0, &settings.lift_friction_mu);
    } else if (args.is("--swing-spring-accel")) args.take_double(0.0, 1e7, &settings.swing_spring_max_accel_radps2);
    else if (args.is("--no-touchdown")) settings.touchdown_bounds = false;
    else if (args.is("--no-envelope")) settings.torque_speed_envelope = false;
    else if (args.is("--no-damping")) settings.joint_damping = false;
    else if (args.is("--impact-friction")) settings.impact_friction = true;
    else args.unknown();
  }
  if (!args.ok()) {
    std::fprintf(stderr, "gait-opt: %s\n%s", args.error().c_str(), kUsage);
    return 2;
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
                "total %.3f s, vy %+.3f, T_ds %.4f s, step width %.4f m, solution %016llx\n",
                model.c_str(), which.c_str(), g.status.c_str(), g.iterations, g.cost, g.max_violation,
                g.ipopt_seconds, g.eval_seconds, g.total_seconds, g.vy_mps, g.ds_duration_s, g.step_width_m, fingerprint);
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
