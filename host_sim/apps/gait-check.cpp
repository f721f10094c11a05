// Checks the baked gaits (gaits/gait_tables.hpp, and every gait of the library: gaits/gait_library.hpp)
// with the independent closed-loop checker (host_sim/gait_check/gait_checker.hpp) and prints one
// report per table, then a one-line verdict per table.
// Usage: build/host/gait-check [--step-ms MS] [--baumgarte RAD_PER_S]
//   exit status 0 only if every table passes (options: integrator convergence studies).
#include <algorithm>
#include <cstdio>
#include <vector>

#include "gaits/gait_library.hpp"
#include "gaits/gait_tables.hpp"
#include "hal/posix/cli_args.hpp"
#include "host_sim/gait_check/gait_checker.hpp"

int main(int argc, char** argv) {
  std::vector<const gaits::GaitTable*> tables = {&gaits::kGaitSteppingSimple, &gaits::kGaitSteppingFull};
  // Library plans that are one of the stepping tables (the simple library's vx = 0) are checked once.
  for (int i = 0; i < gaits::kGaitLibraryPlans.num_tables; ++i) {
    const gaits::GaitTable* t = gaits::kGaitLibraryPlans.tables[i];
    if (t != &gaits::kGaitSteppingSimple && t != &gaits::kGaitSteppingFull) tables.push_back(t);
  }
  host_sim::GaitCheckConfig config;
  const char* const kUsage = "usage: gait-check [--step-ms MS] [--baumgarte RAD_PER_S]\n"
                             "  --step-ms MS          integrator step, 0.001 .. 10 ms\n"
                             "  --baumgarte RATE      constraint stabilisation rate, 0 .. 1e4 rad/s\n";
  cli::Args args(argc, argv);
  while (args.next()) {
    double step_ms = 0.0;
    if (args.is_help()) {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (args.is("--step-ms")) {
      if (args.take_double(1e-3, 10.0, &step_ms)) config.step_s = 1e-3 * step_ms;
    } else if (args.is("--baumgarte")) {
      args.take_double(0.0, 1e4, &config.baumgarte_rate_radps);
    } else {
      args.unknown();
    }
  }
  if (!args.ok()) {
    std::fprintf(stderr, "gait-check: %s\n%s", args.error().c_str(), kUsage);
    return 2;
  }
  std::vector<bool> passed;
  for (const gaits::GaitTable* t : tables) {
    // A lateral gait's impact leads into the other step of its two-step orbit.
    const gaits::GaitTable* next = host_sim::next_step_plan(gaits::kGaitLibraryPlans, *t);
    if (next == nullptr) {
      std::printf("gait check %s: FAIL (no library plan at the mirrored lateral speed)\n\n", t->name);
      passed.push_back(false);
      continue;
    }
    const host_sim::GaitCheckReport report = host_sim::check_gait(*t, config, next);
    host_sim::print_gait_check_report(report, stdout);
    std::printf("\n");
    passed.push_back(report.pass);
  }
  const bool all_pass = std::find(passed.begin(), passed.end(), false) == passed.end();
  for (size_t i = 0; i < tables.size(); ++i) std::printf("  %-4s %s\n", passed[i] ? "ok" : "FAIL", tables[i]->name);
  std::printf("gait-check: %s\n", all_pass ? "all tables pass" : "FAILED");
  return all_pass ? 0 : 1;
}
