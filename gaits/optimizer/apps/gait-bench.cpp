// gait-bench: the paper's Table 1, side by side. Solves the stepping-in-place gait of the simple
// model (L-BFGS, then the exact Hessian) and the full model from a cold start (the standing
// guess), then the full model seeded by the
// simple solution (the seeding is counted in its time), and prints iterations, seconds inside
// IPOPT, seconds in our function evaluations and the total wall time next to FROST's figures
// (i7-6820HQ). One process, one thread: the figures are single-core.
//   build/host/gait-bench [--out build/bench/gaits.txt]
#include <cstdio>
#include <ctime>
#include <string>

#include "gaits/optimizer/gait_solve.hpp"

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
  std::snprintf(buf, sizeof buf, "%-22s %5d %7.1f %7.1f %7.1f | %5d %7.2f %7.2f %7.2f | %6.0fx  %s, violation %.2g, cost %.6g",
                label, paper.iterations, paper.ipopt_s, paper.eval_s, paper_total, iterations, s.ipopt_seconds,
                s.eval_seconds, total_s, paper_total / total_s, s.status.c_str(), s.max_violation, s.cost);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace gaits::opt;
  std::string out = "build/bench/gaits.txt";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) {
      out = argv[++i];
    } else {
      std::fprintf(stderr, "usage: %s [--out FILE]\n", argv[0]);
      return 2;
    }
  }
  SolverOptions options;
  options.print_level = 0;
  // The full model at DS 32 / SS 20 took 638–753 iterations to optimal, and one run did not finish
  // in 1000: MUMPS's METIS ordering is not deterministic at that size (docs/gaits.md).
  options.max_iter = 3000;
  const GaitSettings simple_settings = default_gait_settings(CassieModelKind::kSimple);
  const GaitSettings full_settings = default_gait_settings(CassieModelKind::kFull);
  // CPU seconds of this process next to the wall times: on a shared machine wall time includes
  // waiting for the core, CPU time does not.
  double cpu_s[4];
  std::clock_t c0 = std::clock();
  const GaitSolution simple = solve_gait(CassieModelKind::kSimple, simple_settings, options);
  cpu_s[0] = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  // The simple model with the exact Hessian (the tape, gaits/optimizer/hessian_tape.hpp) as well:
  // it converges there in a fraction of L-BFGS's iterations. Not for the full model, where IPOPT's
  // factorisations of the denser KKT system made it slower (docs/gaits.md, Table 1).
  SolverOptions exact = options;
  exact.exact_hessian = true;
  c0 = std::clock();
  const GaitSolution simple_exact = solve_gait(CassieModelKind::kSimple, simple_settings, exact);
  cpu_s[3] = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  c0 = std::clock();
  const GaitSolution full = solve_gait(CassieModelKind::kFull, full_settings, options);
  cpu_s[1] = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  // The seed is mapped node by node, so the simple model is solved again on the full model's grid.
  c0 = std::clock();
  const GaitSolution seed = solve_gait(CassieModelKind::kSimple, full_settings, options);
  const GaitSolution seeded = solve_gait(CassieModelKind::kFull, full_settings, options, &seed);
  cpu_s[2] = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;

  std::string report;
  report += "# make bench-gaits: Table 1 of the paper (FROST + IPOPT/ma57, i7-6820HQ) next to this optimizer\n";
  report += "# (IPOPT/MUMPS, L-BFGS Hessian unless the row says exact, one core of this machine). Seconds are\n"
            "# wall time; 'eval' is inside our functions.\n";
  report += "#                        --------- paper ---------- | ----------- ours ----------- | speed-up\n";
  report += "# model                  iter   IPOPT    eval   total |  iter   IPOPT    eval   total |\n";
  report += row("simple (cold)", kPaper[0], simple, simple.total_seconds, simple.iterations) + "\n";
  report += row("simple (cold, exact)", kPaper[0], simple_exact, simple_exact.total_seconds, simple_exact.iterations) + "\n";
  report += row("full (cold)", kPaper[1], full, full.total_seconds, full.iterations) + "\n";
  GaitSolution both = seeded;
  both.ipopt_seconds += seed.ipopt_seconds;
  both.eval_seconds += seed.eval_seconds;
  report += row("full (seeded by simple)", kPaper[1], both, seed.total_seconds + seeded.total_seconds,
                seed.iterations + seeded.iterations) + "\n";
  char cpu[200];
  std::snprintf(cpu, sizeof cpu,
                "# CPU seconds of this process: simple %.2f, simple exact %.2f, full %.2f, full seeded (incl. simple) %.2f\n",
                cpu_s[0], cpu_s[3], cpu_s[1], cpu_s[2]);
  report += cpu;
  report += "# goals (issue 6): simple <= 1 s, full <= 10 s total\n";
  std::fputs(report.c_str(), stdout);
  if (std::FILE* f = std::fopen(out.c_str(), "w")) {
    std::fputs(report.c_str(), f);
    std::fclose(f);
  } else {
    std::fprintf(stderr, "cannot write %s\n", out.c_str());
    return 1;
  }
  // Exit status: the cold solves (what Table 1 compares); the seeded run is information.
  return simple.optimal && simple_exact.optimal && full.optimal ? 0 : 1;
}
