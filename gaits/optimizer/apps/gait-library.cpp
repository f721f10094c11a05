// gait-library: solve the periodic step on a grid of forward and lateral speeds and bake one of the
// firmware's gait libraries (gaits/gait_library_{simple,full}_table.cpp, gaits/gait_library.hpp).
//   build/host/gait-library [--model simple|full] [--vx-min 0] [--vx-max 0.6] [--vx-step 0.2]
//                           [--vy-max 0.1] [--vy-step 0.1] [--vx-grid V,V,...] [--vy-grid V,...]
//                           [--rate-weight W] [--out FILE] [--symbol NAME] [--max-iter 3000] [--ds N]
//                           [--ss N] [--no-fallback] [--cold] [--dry-run] [--verbose]
//                           [--predict] [--warm-duals MU PUSH] [--acceptable-iter N]
//                           [--gauss-newton-cap N] [--seed-simple] [--impact-friction]
//                           [--touchdown-margin M] [--landing-tube S] [--lift UNLOAD_N MU] [--lift-zmp S]
//                           [--stepping-table FILE SYMBOL]
// --vx-grid / --vy-grid give the grid explicitly (v_x with 0 among them; the positive v_y). --predict
// starts each speed from the secant through the two solved before it on its grid line
// (secant_prediction), --warm-duals with their multipliers too (IPOPT's warm_start_init_point with
// barrier MU and bound pushes PUSH): docs/gaits.md, "Warm starts". --seed-simple solves v_x = 0 of
// the full model from the simple model's solution on the full grid. The settings options are
// GaitSettings' (gait_problem.hpp); --symbol names the library (default kGaitLibraryFull or
// kGaitLibrarySimple by --model).
//
// The v_y = 0 row first: vx = 0 is solved from the cold (standing) guess; the row is then walked
// outward in both directions, each speed warm-started from its solved neighbour. Then the lateral
// rows, outward in |v_y|: one two-step solve at (v_x, +v_y) gives both the entry at +v_y (step A)
// and the one at −v_y (step B, gait_problem.hpp), warm from the pair at the next smaller |v_y| (the
// v_y = 0 gait for both steps at the first); if that fails, warm from the solved pair of the
// neighbouring v_x nearer 0 at the same v_y, then cold. If a speed does not converge,
// in this order: (1) bridge — solve the halfway speed from the neighbour, then the speed from the
// halfway solution; (2) more iterations — 2 × max_iter from the best solution available; (3) cold —
// from the standing guess (measured, simple model, vx −0.4 warm from −0.2: restoration failed at
// violation 1e-8 three times, and cold it is optimal after 355 iterations). The table
// is written only if every grid speed is optimal (exit 1 otherwise). --cold solves every speed
// from the cold guess instead (to measure what the warm start buys); --dry-run writes nothing.
// --stepping-table also writes the vx = 0 solve as a stand-alone GaitTable (FILE, symbol SYMBOL),
// which the library's vx = 0 plan then points at: the stepping-in-place gait is the library's
// vx = 0 entry, so `make gaits` solves it once and the tables hold it once.
//
// Measured on the simple model (the default; output tube, 2026-12-13): vx = 0 cold 235 iterations,
// 0.2 and 0.4 warm 208 and 205, −0.2 532, 0.6 410; 0.8 failed warm, bridged and with 6000
// iterations (restoration failed at violation 1e-8) and was optimal cold after 152. Before the
// tube, warm starts took 629–1877 iterations where cold ones took 198–567.
// Measured on the full model before the undeflected-leg outputs (L-BFGS, 20 pairs; 2 shared cores): vx = 0 cold 357 iterations,
// 35–53 s. vx = 0.2 cold: 1000 iterations, violation 1.1 (far from feasible). vx = 0.2 warm from
// 0: 1000 iterations stop at violation 8.7e-4; the 0.1 bridge from 0 at 7.8e-6 (both not
// optimal); with 3000 allowed it is optimal after 2035 iterations (≈ 250–330 s). Starting IPOPT's
// barrier at mu_init 1e-4 with bound_push/bound_frac 1e-6 for the warm solves (through an
// ipopt.opt file) took 2245 iterations, so it is not used. Hence max_iter 3000 by default.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "gaits/gait_library.hpp"
#include "gaits/optimizer/gait_solve.hpp"
#include "gaits/optimizer/library_writer.hpp"
#include "gaits/optimizer/table_writer.hpp"
#include "hal/posix/cli_args.hpp"

namespace {

using namespace gaits::opt;

struct Run {
  CassieModelKind kind;
  GaitSettings settings;
  SolverOptions options;
  int solves = 0;
  double seconds = 0;
};

// One solve at vx (warm from `warm` if non-null), timed and printed.
GaitSolution solve_at(Run& run, double vx, const GaitSolution* warm, int max_iter, const char* what, double& seconds) {
  GaitSettings st = run.settings;
  st.vx_mps = vx;
  SolverOptions op = run.options;
  op.max_iter = max_iter;
  const auto t0 = std::chrono::steady_clock::now();
  GaitSolution s = solve_gait(run.kind, st, op, warm);
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  seconds += dt;
  ++run.solves;
  run.seconds += dt;
  std::printf("  vx %+6.3f  %-24s %-22s %5d it  %6.1f s  viol %9.3g  cost %.9g  T_ds %.4f\n", vx, what,
              s.status.c_str(), s.iterations, dt, s.max_violation, s.cost, s.ds_duration_s);
  std::fflush(stdout);
  return s;
}

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}

// Solves grid speed vx from its solved neighbour with the fallbacks of the file comment.
GaitSolution solve_entry(Run& run, double vx, const GaitSolution* neighbour, bool fallback, LibraryEntryReport& rep) {
  rep.vx_mps = vx;
  rep.seconds = 0;
  const int it = run.options.max_iter;
  if (neighbour == nullptr) {
    GaitSolution s = solve_at(run, vx, nullptr, it, "cold", rep.seconds);
    rep.route = "cold";
    if (s.optimal || !fallback) return s;
    GaitSolution m = solve_at(run, vx, &s, 2 * it, "more iterations (warm)", rep.seconds);
    rep.route = "cold, then " + std::to_string(2 * it) + " iterations from it";
    return m;
  }
  const std::string from = fmt("%+.3f", neighbour->vx_mps);
  GaitSolution s = solve_at(run, vx, neighbour, it, ("warm from " + from).c_str(), rep.seconds);
  rep.route = "warm from " + from;
  if (s.optimal || !fallback) return s;
  const double mid = 0.5 * (neighbour->vx_mps + vx);
  const GaitSolution b = solve_at(run, mid, neighbour, it, ("bridge " + fmt("%+.3f", mid)).c_str(), rep.seconds);
  const GaitSolution* best = neighbour;
  if (b.optimal) {
    best = &b;
    GaitSolution t = solve_at(run, vx, &b, it, ("warm from bridge " + fmt("%+.3f", mid)).c_str(), rep.seconds);
    rep.route = "warm from " + from + " failed; via " + fmt("%+.3f", mid);
    if (t.optimal) return t;
  }
  GaitSolution m = solve_at(run, vx, best, 2 * it, (std::to_string(2 * it) + " iterations").c_str(), rep.seconds);
  rep.route = "warm failed; " + std::to_string(2 * it) + " iterations from " + fmt("%+.3f", best->vx_mps);
  if (m.optimal) return m;
  GaitSolution c = solve_at(run, vx, nullptr, it, "cold", rep.seconds);
  rep.route = "warm, bridge and more iterations failed; cold";
  return c;
}

// The two-step solve at (vx, vy > 0) warm from one solution per step (null: cold), timed and
// printed; returns {A at +vy, B at −vy}.
std::vector<GaitSolution> solve_pair_at(Run& run, double vx, double vy, const GaitSolution* warm_a,
                                        const GaitSolution* warm_b, const std::string& what, double& seconds) {
  GaitSettings st = run.settings;
  st.vx_mps = vx;
  st.vy_mps = vy;
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<GaitSolution> s = solve_gait_steps(run.kind, st, run.options, {warm_a, warm_b});
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  seconds += dt;
  ++run.solves;
  run.seconds += dt;
  std::printf("  vx %+6.3f vy ±%5.3f %-24s %-22s %5d it  %6.1f s  viol %9.3g  cost %.9g + %.9g\n", vx, vy,
              what.c_str(), s[0].status.c_str(), s[0].iterations, dt, s[0].max_violation, s[0].cost, s[1].cost);
  std::fflush(stdout);
  return s;
}

// The pair at (vx, ±vy) with the fallbacks of the file comment. `inner` is the pair (or the
// v_y = 0 gait twice) at the next smaller |v_y|, `side` the solved pair at the neighbouring v_x
// nearer 0 at this v_y (null if none).
std::vector<GaitSolution> solve_pair_entry(Run& run, double vx, double vy, const GaitSolution* inner_a,
                                           const GaitSolution* inner_b, const GaitSolution* side_a,
                                           const GaitSolution* side_b, LibraryEntryReport& rep,
                                           const std::string& first_label = "") {
  rep.seconds = 0;
  const std::string from = first_label.empty() ? "warm from vy " + fmt("%.3f", inner_a->vy_mps) : first_label;
  std::vector<GaitSolution> s = solve_pair_at(run, vx, vy, inner_a, inner_b, from, rep.seconds);
  rep.route = "pair, " + from;
  if (s[0].optimal) return s;
  if (side_a != nullptr) {
    const std::string side = "warm from vx " + fmt("%+.3f", side_a->vx_mps);
    s = solve_pair_at(run, vx, vy, side_a, side_b, side, rep.seconds);
    rep.route = "pair, " + from + " failed; " + side;
    if (s[0].optimal) return s;
  }
  s = solve_pair_at(run, vx, vy, nullptr, nullptr, "cold", rep.seconds);
  rep.route = "pair, warm failed; cold";
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  // The simple model by default: the walking controller's gaits; its solves are about 7× faster than the
  // full model's (docs/gaits.md, Table 1).
  std::string model = "simple", out = "gaits/gait_library_simple_table.cpp", stepping_file, stepping_symbol, symbol;
  // The grid where every entry passes the independent checker (docs/gaits.md, measured with the
  // pelvis-rate weight on v_x −0.2 … 0.6 × v_y −0.2 … 0.2: every v_y ±0.2 entry fails on pelvis roll,
  // 0.27–0.30 rad off the plan at the end of SS, and so does (−0.2, −0.1); the rest pass).
  double vx_min = 0.0, vx_max = 0.6, vx_step = 0.2;
  double vy_max = 0.1, vy_step = 0.1;
  // Explicit grids instead (comma-separated speeds): --vx-grid with 0 among them, increasing;
  // --vy-grid the positive lateral speeds, increasing (the rows at −v_y come with them).
  std::string vx_list, vy_list;
  double rate_weight = -1.0;  // < 0: the model's default (GaitSettings::base_rate_weight)
  bool fallback = true, cold = false, dry_run = false, predict = false, impact_friction = false,
       seed_simple = false;
  double landing_tube = 1.0;       // GaitSettings::output_tube_landing_scale
  double lift_zmp = 1.0;           // GaitSettings::lift_zmp_scale
  double lift_unload_N = 0.0, lift_mu = -1.0;  // GaitSettings::lift_unload_N, lift_friction_mu (< 0: μ)
  double touchdown_margin = -1.0;  // < 0: the model's default (GaitSettings::touchdown_node_margin_mps)
  int ds_intervals = 0, ss_intervals = 0;  // 0: the model's default settings
  Run run{CassieModelKind::kSimple, GaitSettings{}, SolverOptions{}};
  run.options.print_level = 0;
  // Measured (full model, vx 0 → 0.2 warm): 2035 iterations to optimal; at IPOPT's default 1000
  // the solve stops at violation 8.7e-4 (and a 0.1 bridge at 7.8e-6). Cold, vx = 0 takes 357.
  run.options.max_iter = 3000;
  std::string command = "build/host/gait-library";
  const char* const kUsage =
      "usage: gait-library [--model simple|full] [--vx-min V] [--vx-max V] [--vx-step V] [--vy-max V] [--vy-step V]\n"
      "          [--vx-grid V,V,...] [--vy-grid V,...] [--rate-weight W] [--out FILE] [--symbol NAME]\n"
      "          [--max-iter N] [--ds N] [--ss N] [--no-fallback] [--cold] [--dry-run] [--verbose]\n"
      "          [--hessian lbfgs|exact|gauss-newton] [--predict] [--warm-duals MU PUSH] [--acceptable-iter N]\n"
      "          [--gauss-newton-cap N] [--seed-simple] [--impact-friction] [--touchdown-margin M]\n"
      "          [--landing-tube S] [--lift UNLOAD_N MU] [--lift-zmp S] [--stepping-table FILE SYMBOL]\n";
  // Ranges: speeds within ±2 m/s, grid steps of at least 0.01 m/s (at most 401 × 101 entries),
  // grids that fit in memory; a typo is an error, never a huge or negative grid.
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is_help()) {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (args.is("--model")) args.take(&model);
    else if (args.is("--vx-min")) args.take_double(-2.0, 0.0, &vx_min);
    else if (args.is("--vx-max")) args.take_double(0.0, 2.0, &vx_max);
    else if (args.is("--vx-step")) args.take_double(0.01, 2.0, &vx_step);
    else if (args.is("--vy-max")) args.take_double(0.0, 1.0, &vy_max);
    else if (args.is("--vy-step")) args.take_double(0.01, 1.0, &vy_step);
    else if (args.is("--vx-grid")) args.take(&vx_list);
    else if (args.is("--vy-grid")) args.take(&vy_list);
    else if (args.is("--rate-weight")) args.take_double(0.0, 1e6, &rate_weight);
    else if (args.is("--out")) args.take(&out);
    else if (args.is("--symbol")) args.take(&symbol);
    else if (args.is("--max-iter")) args.take_int(0, 100000, &run.options.max_iter);
    else if (args.is("--ds")) args.take_int(2, 200, &ds_intervals);
    else if (args.is("--ss")) args.take_int(2, 200, &ss_intervals);
    else if (args.is("--no-fallback")) fallback = false;
    else if (args.is("--cold")) cold = true;
    else if (args.is("--dry-run")) dry_run = true;
    else if (args.is("--verbose")) run.options.print_level = 5;
    else if (args.is("--warm-duals")) {
      run.options.warm_start_duals = true;
      if (args.take_double(1e-12, 1.0, &run.options.warm_mu_init)) args.take_double(1e-12, 1.0, &run.options.warm_bound_push);
    } else if (args.is("--no-warm-duals")) run.options.warm_start_duals = false;
    else if (args.is("--predict")) predict = true;
    else if (args.is("--impact-friction")) impact_friction = true;
    else if (args.is("--seed-simple")) seed_simple = true;
    else if (args.is("--touchdown-margin")) args.take_double(0.0, 0.05, &touchdown_margin);
    else if (args.is("--landing-tube")) args.take_double(1e-3, 1.0, &landing_tube);
    else if (args.is("--lift-zmp")) args.take_double(0.0, 1.0, &lift_zmp);
    else if (args.is("--lift")) {
      if (args.take_double(0.0, 2000.0, &lift_unload_N)) args.take_double(0.0, 5.0, &lift_mu);
    }
    else if (args.is("--acceptable-iter")) args.take_int(1, 1000, &run.options.polish_acceptable_iter);
    else if (args.is("--gauss-newton-cap")) args.take_int(1, 100000, &run.options.max_gauss_newton_iter);
    else if (args.is("--hessian")) {
      const char* name = nullptr;
      if (args.take(&name) && !parse_hessian_model(name, &run.options.hessian)) {
        args.fail(std::string("--hessian: '") + name + "' is not one of lbfgs, exact, gauss-newton");
      }
    } else if (args.is("--stepping-table")) {
      if (args.take(&stepping_file)) args.take(&stepping_symbol);
    } else {
      args.unknown();
    }
  }
  if (!args.ok()) {
    std::fprintf(stderr, "gait-library: %s\n%s", args.error().c_str(), kUsage);
    return 2;
  }
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];  // recorded in the table's header
  if (model != "full" && model != "simple") {
    std::fprintf(stderr, "--model must be simple or full\n");
    return 2;
  }
  run.kind = model == "full" ? CassieModelKind::kFull : CassieModelKind::kSimple;
  run.settings = default_gait_settings(run.kind);
  if (ds_intervals > 0) run.settings.ds_intervals = ds_intervals;
  if (ss_intervals > 0) run.settings.ss_intervals = ss_intervals;
  if (rate_weight >= 0.0) run.settings.base_rate_weight = rate_weight;
  if (impact_friction) run.settings.impact_friction = true;
  if (touchdown_margin >= 0.0) run.settings.touchdown_node_margin_mps = touchdown_margin;
  run.settings.output_tube_landing_scale = landing_tube;
  run.settings.lift_zmp_scale = lift_zmp;
  run.settings.lift_unload_N = lift_unload_N;
  if (lift_mu >= 0.0) run.settings.lift_friction_mu = lift_mu;
  if (!(vx_step > 0) || !(vx_max >= vx_min) || !(vx_min <= 0) || !(vx_max >= 0) || !(vy_step > 0) ||
      !(vy_max >= 0)) {
    std::fprintf(stderr, "need vx-step > 0, vx-min <= 0 <= vx-max, vy-step > 0 and vy-max >= 0\n");
    return 2;
  }
  // Grid: 0 plus whole steps either side (so vx = 0 is always an entry), or the explicit lists.
  auto parse_list = [](const std::string& list, std::vector<double>& speeds) {
    speeds.clear();
    size_t at = 0;
    while (at < list.size()) {
      const size_t comma = std::min(list.find(',', at), list.size());
      char* end = nullptr;
      const std::string item = list.substr(at, comma - at);
      const double v = std::strtod(item.c_str(), &end);
      if (item.empty() || end == nullptr || *end != '\0' || !(std::fabs(v) <= 2.0)) return false;
      if (!speeds.empty() && !(v > speeds.back())) return false;
      speeds.push_back(v);
      at = comma + 1;
    }
    return !speeds.empty();
  };
  std::vector<double> grid, lateral_speeds;
  if (!vx_list.empty()) {
    if (!parse_list(vx_list, grid) || std::count(grid.begin(), grid.end(), 0.0) != 1) {
      std::fprintf(stderr, "--vx-grid: increasing speeds within ±2 m/s, 0 among them\n");
      return 2;
    }
  } else {
    const int lo = static_cast<int>(std::floor(-vx_min / vx_step + 1e-9));
    const int hi = static_cast<int>(std::floor(vx_max / vx_step + 1e-9));
    for (int i = -lo; i <= hi; ++i) grid.push_back(i * vx_step);
  }
  if (!vy_list.empty()) {
    if (!parse_list(vy_list, lateral_speeds) || !(lateral_speeds.front() > 0.0)) {
      std::fprintf(stderr, "--vy-grid: increasing positive speeds\n");
      return 2;
    }
  } else {
    const int m = static_cast<int>(std::floor(vy_max / vy_step + 1e-9));
    for (int j = 1; j <= m; ++j) lateral_speeds.push_back(j * vy_step);
  }
  const int below = static_cast<int>(std::count_if(grid.begin(), grid.end(), [](double v) { return v < 0.0; }));
  const int n = static_cast<int>(grid.size());
  const int lateral = static_cast<int>(lateral_speeds.size());  // rows each side of v_y = 0
  const int rows = 2 * lateral + 1;
  if (n * rows > gaits::kMaxGaitLibraryEntries) {
    std::fprintf(stderr, "%d x %d grid speeds exceed kMaxGaitLibraryEntries = %d\n", n, rows,
                 gaits::kMaxGaitLibraryEntries);
    return 2;
  }
  std::printf("%s model, %d x %d speeds: vx %+.3f .. %+.3f m/s, vy ±%.3f m/s, %s Hessian, "
              "max_iter %d%s\n",
              model.c_str(), n, rows, grid.front(), grid.back(), lateral > 0 ? lateral_speeds.back() : 0.0,
              hessian_model_name(run.options.hessian), run.options.max_iter, cold ? ", every speed cold" : "");
  std::vector<GaitSolution> sol(static_cast<size_t>(n));
  std::vector<LibraryEntryReport> rep(static_cast<size_t>(n));
  const size_t z = static_cast<size_t>(below);
  if (seed_simple && run.kind == CassieModelKind::kFull) {
    // v_x = v_y = 0 seeded by the simple model's solution on the full model's grid (as `gait-opt
    // --seed-simple`, the full stepping table's solve: its optimum, 29.03, passes the checker; the
    // cold one, 28.49, lands 0.064 m/s fast in x against 0.06).
    GaitSettings st = run.settings;
    st.vx_mps = st.vy_mps = 0.0;
    const auto t0 = std::chrono::steady_clock::now();
    const GaitSolution seed = solve_gait(CassieModelKind::kSimple, st, run.options);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    run.seconds += dt;
    ++run.solves;
    std::printf("  vx +0.000  seed: simple model on the full grid %-22s %5d it  %6.1f s\n", seed.status.c_str(),
                seed.iterations, dt);
    sol[z] = solve_entry(run, 0.0, seed.optimal ? &seed : nullptr, fallback, rep[z]);
    rep[z].seconds += dt;
    if (seed.optimal) rep[z].route = "seeded by the simple model on the full grid";
  } else {
    sol[z] = solve_entry(run, 0.0, nullptr, fallback, rep[z]);
  }
  // Outward from 0, each direction warm from the nearest optimal solution towards 0.
  // Backwards first: the forward line's first step then has a secant too, through the first
  // backward speed and 0 (walking backwards and forwards are one family through v_x = 0).
  for (int dir = -1; dir <= 1; dir += 2) {
    const GaitSolution* neighbour = sol[z].optimal ? &sol[z] : nullptr;
    // The optimal solution before `neighbour` on this line.
    const GaitSolution* before = dir > 0 && below > 0 && sol[z - 1].optimal ? &sol[z - 1] : nullptr;
    for (int i = below + dir; i >= 0 && i < n; i += dir) {
      const size_t k = static_cast<size_t>(i);
      GaitSolution predicted;
      const GaitSolution* start = neighbour;
      if (predict && neighbour != nullptr && before != nullptr) {
        predicted = secant_prediction(*before, *neighbour, (grid[k] - neighbour->vx_mps) / (neighbour->vx_mps - before->vx_mps));
        start = &predicted;
      }
      sol[k] = solve_entry(run, grid[k], cold ? nullptr : start, fallback, rep[k]);
      if (sol[k].optimal) {
        before = neighbour;
        neighbour = &sol[k];
      }
    }
  }
  // The lateral rows: table[r][i] at v_y = (r − lateral) vy_step, v_x = grid[i]; row `lateral` is
  // the v_y = 0 row just solved.
  std::vector<std::vector<GaitSolution>> table(static_cast<size_t>(rows), std::vector<GaitSolution>(sol.size()));
  std::vector<std::vector<LibraryEntryReport>> report(static_cast<size_t>(rows),
                                                      std::vector<LibraryEntryReport>(sol.size()));
  const size_t mid = static_cast<size_t>(lateral);
  table[mid] = sol;
  report[mid] = rep;
  // v_x indices outward from v_x = 0, so the side neighbour is solved first; backwards first, as
  // on the v_y = 0 row.
  std::vector<int> order;
  for (int i = below; i >= 0; --i) order.push_back(i);
  for (int i = below + 1; i < n; ++i) order.push_back(i);
  for (int j = 1; j <= lateral; ++j) {
    const size_t up = mid + static_cast<size_t>(j), down = mid - static_cast<size_t>(j);
    const size_t in_up = up - 1, in_down = j == 1 ? mid : down + 1;  // the pair at the next smaller |v_y|
    for (const int i : order) {
      const size_t k = static_cast<size_t>(i);
      const size_t side = i > below ? k - 1 : k + 1;
      const bool has_side = i != below && table[up][side].optimal && table[down][side].optimal;
      const bool has_inner = !cold && table[in_up][k].optimal && table[in_down][k].optimal;
      LibraryEntryReport& r = report[up][k];
      std::vector<GaitSolution> pair;
      if (has_inner) {
        // The secant in v_y through the pair before the inner one (the v_y = 0 gait for both steps
        // at j = 2), when that is solved too.
        std::vector<GaitSolution> predicted;
        const GaitSolution* inner_a = &table[in_up][k];
        const GaitSolution* inner_b = &table[in_down][k];
        std::string label;
        // Better still, the secant along v_x through the two solved pairs before it in this row.
        // (The first forward pair's through the first backward one and v_x = 0.)
        const int side2_index = i > below ? i - 2 : i + 2;
        const bool has_side2 = side2_index >= 0 && side2_index < n;
        const size_t side2 = static_cast<size_t>(has_side2 ? side2_index : 0);
        if (predict && has_side && has_side2 && table[up][side2].optimal && table[down][side2].optimal) {
          const double ratio = (grid[k] - grid[side]) / (grid[side] - grid[side2]);
          predicted = {secant_prediction(table[up][side2], table[up][side], ratio),
                       secant_prediction(table[down][side2], table[down][side], ratio)};
          inner_a = &predicted[0];
          inner_b = &predicted[1];
          label = "secant in vx from " + fmt("%+.3f", grid[side2]) + ", " + fmt("%+.3f", grid[side]);
        } else if (predict && j >= 2) {
          const size_t up2 = in_up - 1, down2 = j == 2 ? mid : in_down + 1;
          const double v1 = lateral_speeds[static_cast<size_t>(j - 2)];
          const double v0 = j == 2 ? 0.0 : lateral_speeds[static_cast<size_t>(j - 3)];
          const double ratio = (lateral_speeds[static_cast<size_t>(j - 1)] - v1) / (v1 - v0);
          if (table[up2][k].optimal && table[down2][k].optimal) {
            predicted = {secant_prediction(table[up2][k], *inner_a, ratio), secant_prediction(table[down2][k], *inner_b, ratio)};
            inner_a = &predicted[0];
            inner_b = &predicted[1];
            label = "secant in vy from " + fmt("%.3f", v0) + ", " + fmt("%.3f", v1);
          }
        }
        pair = solve_pair_entry(run, grid[k], lateral_speeds[static_cast<size_t>(j - 1)], inner_a, inner_b,
                                has_side && fallback ? &table[up][side] : nullptr,
                                has_side && fallback ? &table[down][side] : nullptr, r, label);
      } else {
        r.seconds = 0;
        pair = solve_pair_at(run, grid[k], lateral_speeds[static_cast<size_t>(j - 1)], nullptr, nullptr, "cold", r.seconds);
        r.route = "pair, cold";
      }
      table[up][k] = pair[0];
      table[down][k] = pair[1];
      r.vx_mps = grid[k];
      r.vy_mps = lateral_speeds[static_cast<size_t>(j - 1)];
      report[down][k] = r;
      report[down][k].vy_mps = -lateral_speeds[static_cast<size_t>(j - 1)];
      report[down][k].route += " (step B)";
    }
  }
  std::printf("\n%s model summary (wall time per entry includes every fallback solve; a pair's is on both):\n",
              model.c_str());
  std::printf("  vx [m/s]  vy [m/s]  status                 it   seconds  max viol   cost         T_ds [s]  route\n");
  bool all = true;
  double total = 0;
  std::vector<GaitSolution> flat;
  std::vector<LibraryEntryReport> flat_report;
  for (size_t r = 0; r < table.size(); ++r) {
    for (size_t k = 0; k < table[r].size(); ++k) {
      const GaitSolution& s = table[r][k];
      all = all && s.optimal;
      if (r >= mid) total += report[r][k].seconds;
      std::printf("  %+6.3f    %+6.3f    %-22s %4d  %7.1f  %9.3g  %-12.9g %.4f    %s\n", grid[k], s.vy_mps,
                  s.status.c_str(), s.iterations, report[r][k].seconds, s.max_violation, s.cost, s.ds_duration_s,
                  report[r][k].route.c_str());
      flat.push_back(s);
      flat_report.push_back(report[r][k]);
    }
  }
  std::printf("  %d solves, %.1f s total, %.1f s per entry\n", run.solves, total, total / (n * rows));
  if (!all) {
    std::fprintf(stderr, "not every speed is optimal; %s not written\n", out.c_str());
    return 1;
  }
  if (dry_run) return 0;
  if (symbol.empty()) symbol = run.kind == CassieModelKind::kFull ? "kGaitLibraryFull" : "kGaitLibrarySimple";
  if (!write_gait_library(flat, flat_report, n, command, out, symbol, static_cast<int>(mid * sol.size() + z),
                          stepping_symbol)) {
    std::fprintf(stderr, "cannot write %s\n", out.c_str());
    return 1;
  }
  std::printf("wrote %s\n", out.c_str());
  if (!stepping_file.empty()) {
    if (!write_gait_table(sol[z], stepping_symbol, stepping_file, "build/host/gait-library")) {
      std::fprintf(stderr, "cannot write %s\n", stepping_file.c_str());
      return 1;
    }
    std::printf("wrote %s (%s: the vx = 0 entry)\n", stepping_file.c_str(), stepping_symbol.c_str());
  }
  return 0;
}
