// gait-library: solve the periodic step on a grid of forward speeds and bake the firmware's gait
// library (gaits/gait_library_table.cpp, gaits/gait_library.hpp).
//   build/host/gait-library [--model simple|full] [--vx-min 0] [--vx-max 0.4] [--vx-step 0.2]
//                           [--out gaits/gait_library_table.cpp] [--max-iter 3000] [--ds N] [--ss N] [--no-fallback]
//                           [--cold] [--dry-run] [--verbose] [--stepping-table FILE SYMBOL]
//
// vx = 0 is solved from the cold (standing) guess; the grid is then walked outward in both
// directions, each speed warm-started from its solved neighbour. If a speed does not converge,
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

}  // namespace

int main(int argc, char** argv) {
  // The simple model by default: the walking controller's gaits; its solves are about 7× faster than the
  // full model's (docs/gaits.md, Table 1).
  std::string model = "simple", out = "gaits/gait_library_table.cpp", stepping_file, stepping_symbol;
  // The grid where every entry passes the independent checker and neighbours stay close
  // (docs/gaits.md: solved on −0.4 … 0.8, the entries at −0.4, 0.6 and 0.8 m/s leave the checker on
  // pelvis roll with the simple model's SS 10 grid; −0.2 passes it, but its DS pelvis pitch starts
  // 0.11 rad from vx = 0's, beyond GaitLibrary.BakedStartCoefficientsAreContinuousInVx's bound).
  double vx_min = 0.0, vx_max = 0.4, vx_step = 0.2;
  bool fallback = true, cold = false, dry_run = false;
  int ds_intervals = 0, ss_intervals = 0;  // 0: the model's default settings
  Run run{CassieModelKind::kSimple, GaitSettings{}, SolverOptions{}};
  run.options.print_level = 0;
  // Measured (full model, vx 0 → 0.2 warm): 2035 iterations to optimal; at IPOPT's default 1000
  // the solve stops at violation 8.7e-4 (and a 0.1 bridge at 7.8e-6). Cold, vx = 0 takes 357.
  run.options.max_iter = 3000;
  std::string command = "build/host/gait-library";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has = i + 1 < argc;
    if (a == "--model" && has) model = argv[++i];
    else if (a == "--vx-min" && has) vx_min = std::atof(argv[++i]);
    else if (a == "--vx-max" && has) vx_max = std::atof(argv[++i]);
    else if (a == "--vx-step" && has) vx_step = std::atof(argv[++i]);
    else if (a == "--out" && has) out = argv[++i];
    else if (a == "--max-iter" && has) run.options.max_iter = std::atoi(argv[++i]);
    else if (a == "--ds" && has) ds_intervals = std::atoi(argv[++i]);
    else if (a == "--ss" && has) ss_intervals = std::atoi(argv[++i]);
    else if (a == "--no-fallback") fallback = false;
    else if (a == "--cold") cold = true;
    else if (a == "--dry-run") dry_run = true;
    else if (a == "--verbose") run.options.print_level = 5;
    else if (a == "--hessian" && has && parse_hessian_model(argv[i + 1], &run.options.hessian)) ++i;
    else if (a == "--stepping-table" && i + 2 < argc) {
      stepping_file = argv[++i];
      stepping_symbol = argv[++i];
      command += " " + a + " " + stepping_file + " " + stepping_symbol;
      continue;
    } else {
      std::fprintf(stderr,
                   "usage: %s [--model simple|full] [--vx-min V] [--vx-max V] [--vx-step V] [--out FILE]\n"
                   "          [--max-iter N] [--ds N] [--ss N] [--no-fallback] [--cold] [--dry-run] [--verbose]\n"
                   "          [--hessian lbfgs|exact|gauss-newton]\n"
                   "          [--stepping-table FILE SYMBOL]\n",
                   argv[0]);
      return 2;
    }
    command += " " + a;
    if (a != "--no-fallback" && a != "--cold" && a != "--dry-run" && a != "--verbose") command += std::string(" ") + argv[i];
  }
  if (model != "full" && model != "simple") {
    std::fprintf(stderr, "--model must be simple or full\n");
    return 2;
  }
  run.kind = model == "full" ? CassieModelKind::kFull : CassieModelKind::kSimple;
  run.settings = default_gait_settings(run.kind);
  if (ds_intervals > 0) run.settings.ds_intervals = ds_intervals;
  if (ss_intervals > 0) run.settings.ss_intervals = ss_intervals;
  if (!(vx_step > 0) || !(vx_max >= vx_min) || !(vx_min <= 0) || !(vx_max >= 0)) {
    std::fprintf(stderr, "need vx-step > 0 and vx-min <= 0 <= vx-max\n");
    return 2;
  }
  // Grid: 0 plus whole steps either side (so vx = 0 is always an entry).
  const int below = static_cast<int>(std::floor(-vx_min / vx_step + 1e-9));
  const int above = static_cast<int>(std::floor(vx_max / vx_step + 1e-9));
  const int n = below + above + 1;
  if (n > gaits::kMaxGaitLibraryEntries) {
    std::fprintf(stderr, "%d grid speeds exceed kMaxGaitLibraryEntries = %d\n", n, gaits::kMaxGaitLibraryEntries);
    return 2;
  }
  std::vector<double> grid(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) grid[static_cast<size_t>(i)] = (i - below) * vx_step;
  std::printf("%s model, %d speeds %+.3f .. %+.3f m/s step %.3f, %s Hessian, max_iter %d%s\n", model.c_str(), n,
              grid.front(), grid.back(), vx_step, hessian_model_name(run.options.hessian), run.options.max_iter,
              cold ? ", every speed cold" : "");
  std::vector<GaitSolution> sol(static_cast<size_t>(n));
  std::vector<LibraryEntryReport> rep(static_cast<size_t>(n));
  const size_t z = static_cast<size_t>(below);
  sol[z] = solve_entry(run, 0.0, nullptr, fallback, rep[z]);
  // Outward from 0, each direction warm from the nearest optimal solution towards 0.
  for (int dir = 1; dir >= -1; dir -= 2) {
    const GaitSolution* neighbour = sol[z].optimal ? &sol[z] : nullptr;
    for (int i = below + dir; i >= 0 && i < n; i += dir) {
      const size_t k = static_cast<size_t>(i);
      sol[k] = solve_entry(run, grid[k], cold ? nullptr : neighbour, fallback, rep[k]);
      if (sol[k].optimal) neighbour = &sol[k];
    }
  }
  std::printf("\n%s model summary (wall time per entry includes every fallback solve):\n", model.c_str());
  std::printf("  vx [m/s]  status                 it   seconds  max viol   cost         T_ds [s]  route\n");
  bool all = true;
  double total = 0;
  for (int i = 0; i < n; ++i) {
    const size_t k = static_cast<size_t>(i);
    const GaitSolution& s = sol[k];
    all = all && s.optimal;
    total += rep[k].seconds;
    std::printf("  %+6.3f    %-22s %4d  %7.1f  %9.3g  %-12.9g %.4f    %s\n", grid[k], s.status.c_str(), s.iterations,
                rep[k].seconds, s.max_violation, s.cost, s.ds_duration_s, rep[k].route.c_str());
  }
  std::printf("  %d solves, %.1f s total, %.1f s per entry\n", run.solves, total, total / n);
  if (!all) {
    std::fprintf(stderr, "not every speed is optimal; %s not written\n", out.c_str());
    return 1;
  }
  if (dry_run) return 0;
  if (!write_gait_library(sol, rep, command, out, static_cast<int>(z), stepping_symbol)) {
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
