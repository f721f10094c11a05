// gait-bench: the paper's Table 1, side by side. Solves the stepping-in-place gait of each model
// from a cold start (the standing guess) with each Hessian model of the step
// (gaits/optimizer/ipopt_solver.hpp: Gauss-Newton, the default, then L-BFGS and, for the simple
// model, the exact Hessian), then the full model seeded by the simple solution (the seeding is
// counted in its time), and prints iterations, seconds inside IPOPT, seconds in our function
// evaluations and the total wall time next to FROST's figures (i7-6820HQ). One process, one
// thread: the figures are single-core.
//   build/host/gait-bench [--out build/bench/gaits.txt]
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>
#include <utility>
#include <vector>

#include "gaits/optimizer/gait_solve.hpp"
#include "hal/posix/cli_args.hpp"

namespace {

struct PaperRow {
  const char* model;
  int iterations;
  double ipopt_s, eval_s;
};
constexpr PaperRow kPaper[] = {{"simple", 275, 20.0, 78.0}, {"full", 773, 153.0, 755.0}};

std::string row(const char* label, const PaperRow& paper, const gaits::opt::GaitSolution& s, double total_s,
                int iterations) {
  char buf[512];
  const double paper_total = paper.ipopt_s + paper.eval_s;
  std::snprintf(buf, sizeof buf, "%-24s %5d %7.1f %7.1f %7.1f | %5d %7.2f %7.2f %7.2f | %6.0fx  %s, violation %.2g, cost %.6g",
                label, paper.iterations, paper.ipopt_s, paper.eval_s, paper_total, iterations, s.ipopt_seconds,
                s.eval_seconds, total_s, paper_total / total_s, s.status.c_str(), s.max_violation, s.cost);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gaits::opt;
  std::string out = "build/bench/gaits.txt";
  const char* const kUsage = "usage: gait-bench [--out FILE]\n";
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is_help()) {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (args.is("--out")) {
      args.take(&out);
    } else {
      args.unknown();
    }
  }
  if (!args.ok()) {
    std::fprintf(stderr, "gait-bench: %s\n%s", args.error().c_str(), kUsage);
    return 2;
  }
  SolverOptions options;
  options.print_level = 0;
  // The full model's L-BFGS cold solve took 1343 iterations at 31ecb93 (docs/gaits.md), and did not
  // finish in 15 min on the shared machine with issue 19's constraints: every row stops after 600 s
  // of CPU in IPOPT (the row then says Maximum_CpuTime_Exceeded), so that the table completes.
  options.max_iter = 3000;
  options.max_cpu_time_s = 600.0;
  const GaitSettings simple_settings = default_gait_settings(CassieModelKind::kSimple);
  const GaitSettings full_settings = default_gait_settings(CassieModelKind::kFull);
  // The exact Hessian only for the simple model: on the full model the cold solve took 246
  // iterations and 773 s (docs/gaits.md).
  struct Case {
    const char* label;
    CassieModelKind kind;
    HessianModel hessian;
    bool seeded;  // the full model seeded by the simple model on the full model's grid
    bool paper_objective = false;  // the simple model without its pelvis-rate weight (eq. opteqs alone)
  };
  const Case cases[] = {
      {"simple", CassieModelKind::kSimple, HessianModel::kGaussNewton, false},
      {"simple, paper objective", CassieModelKind::kSimple, HessianModel::kGaussNewton, false, true},
      {"simple, L-BFGS", CassieModelKind::kSimple, HessianModel::kLbfgs, false},
      {"simple, exact", CassieModelKind::kSimple, HessianModel::kExact, false},
      {"full", CassieModelKind::kFull, HessianModel::kGaussNewton, false},
      {"full, L-BFGS", CassieModelKind::kFull, HessianModel::kLbfgs, false},
      {"full, seeded by simple", CassieModelKind::kFull, HessianModel::kGaussNewton, true},
  };
  std::string report;
  report += "# make bench-gaits: Table 1 of the paper (FROST + IPOPT/ma57, i7-6820HQ) next to this optimizer\n";
  report += "# (IPOPT/MUMPS, one core of this machine; Hessian model Gauss-Newton unless the row says\n"
            "# otherwise). Seconds are wall time; 'eval' is inside our functions; 'cpu' is this process's CPU\n"
            "# time (on a shared machine wall time includes waiting for the core).\n";
  report += "#                          --------- paper ---------- | ----------- ours ----------- | speed-up\n";
  report += "# model (cold start)       iter   IPOPT    eval   total |  iter   IPOPT    eval   total |\n";
  std::fputs(report.c_str(), stdout);
  auto add = [&report](const std::string& line) {  // rows appear as they are measured
    report += line;
    std::fputs(line.c_str(), stdout);
    std::fflush(stdout);
  };
  bool cold_ok = true;
  for (const Case& c : cases) {
    SolverOptions o = options;
    o.hessian = c.hessian;
    GaitSettings settings = c.kind == CassieModelKind::kFull ? full_settings : simple_settings;
    if (c.paper_objective) settings.base_rate_weight = 0.0;
    const std::clock_t c0 = std::clock();
    GaitSolution seed;
    // The seed is mapped node by node, so the simple model is solved again on the full model's grid.
    if (c.seeded) seed = solve_gait(CassieModelKind::kSimple, full_settings, o);
    GaitSolution s = solve_gait(c.kind, settings, o, c.seeded ? &seed : nullptr);
    const double cpu_s = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    const double total_s = s.total_seconds + seed.total_seconds;
    const int iterations = s.iterations + seed.iterations;
    s.ipopt_seconds += seed.ipopt_seconds;
    s.eval_seconds += seed.eval_seconds;
    char cpu[128];
    std::snprintf(cpu, sizeof cpu, ", cpu %.2f s", cpu_s);
    if (c.seeded) {
      std::snprintf(cpu + std::strlen(cpu), sizeof cpu - std::strlen(cpu), ", seed %d it %.2f s", seed.iterations,
                    seed.total_seconds);
    }
    add(row(c.label, kPaper[c.kind == CassieModelKind::kFull ? 1 : 0], s, total_s, iterations) + cpu + "\n");
    if (!c.seeded && c.hessian == SolverOptions{}.hessian) cold_ok = cold_ok && s.optimal;
  }
  // Warm-started full-model library entries, as gait-library --predict --warm-duals 1e-2 1e-2
  // solves them (backwards first): v_x −0.15 warm from the cold v_x = 0 solve (primal and dual),
  // then 0.2, 0.4, 0.6, each from the secant through the two solved before it (−0.15 and 0 for
  // 0.2); the mean is over those four entries.
  {
    SolverOptions o = options;
    o.warm_start_duals = true;
    o.warm_mu_init = o.warm_bound_push = 1e-2;
    GaitSettings st = full_settings;
    std::vector<GaitSolution> line = {solve_gait(CassieModelKind::kFull, st, o)};
    double sum_s = 0.0;
    int sum_it = 0, entries = 0;
    std::string detail;
    bool ok = line.back().optimal;
    for (double vx : {-0.15, 0.2, 0.4, 0.6}) {
      st.vx_mps = vx;
      GaitSolution start = line.back();
      if (line.size() >= 2) {
        const GaitSolution& pa = line[line.size() - 2];
        const GaitSolution& pb = line.back();
        start = secant_prediction(pa, pb, (vx - pb.vx_mps) / (pb.vx_mps - pa.vx_mps));
      }
      line.push_back(solve_gait(CassieModelKind::kFull, st, o, &start));
      if (vx < 0.0) std::swap(line[0], line[1]);  // the line in increasing v_x: −0.15, 0
      const GaitSolution& g = vx < 0.0 ? line[0] : line.back();
      ok = ok && g.optimal;
      sum_s += g.total_seconds;
      sum_it += g.iterations;
      ++entries;
      char b[96];
      std::snprintf(b, sizeof b, "%s%+.2f: %d it %.2f s", detail.empty() ? "" : ", ", vx, g.iterations, g.total_seconds);
      detail += b;
    }
    char buf[512];
    std::snprintf(buf, sizeof buf, "# full, warm library entries (continuation from v_x = 0): mean %.1f it, %.2f s per entry (%s)%s\n",
                  static_cast<double>(sum_it) / entries, sum_s / entries, detail.c_str(), ok ? "" : ", NOT all optimal");
    add(buf);
  }
  add("# goals (issue 6, 19): simple <= 1 s, full <= 7 s total; a warm full library entry <= 3 s on average\n");
  if (std::FILE* f = std::fopen(out.c_str(), "w")) {
    std::fputs(report.c_str(), f);
    std::fclose(f);
  } else {
    std::fprintf(stderr, "cannot write %s\n", out.c_str());
    return 1;
  }
  // Exit status: the cold solves with the default Hessian model (what Table 1 compares); the other
  // rows are information.
  return cold_ok ? 0 : 1;
}
