// Checks the baked gaits (gaits/gait_tables.hpp) with the independent closed-loop checker
// (host_sim/gait_check/gait_checker.hpp) and prints one report per table.
// Usage: build/host/gait-check [--step-ms MS] [--baumgarte RAD_PER_S]
//   exit status 0 only if every table passes (options: integrator convergence studies).
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "gaits/gait_tables.hpp"
#include "host_sim/gait_check/gait_checker.hpp"

int main(int argc, char** argv) {
  const gaits::GaitTable* tables[] = {&gaits::kGaitSteppingSimple, &gaits::kGaitSteppingFull};
  host_sim::GaitCheckConfig config;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--step-ms") == 0 && i + 1 < argc) {
      config.step_s = 1e-3 * std::atof(argv[++i]);
    } else if (std::strcmp(argv[i], "--baumgarte") == 0 && i + 1 < argc) {
      config.baumgarte_rate_radps = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr, "usage: %s [--step-ms MS] [--baumgarte RAD_PER_S]\n", argv[0]);
      return 2;
    }
  }
  bool all_pass = true;
  for (const gaits::GaitTable* t : tables) {
    const host_sim::GaitCheckReport report = host_sim::check_gait(*t, config);
    host_sim::print_gait_check_report(report, stdout);
    std::printf("\n");
    all_pass = all_pass && report.pass;
  }
  std::printf("gait-check: %s\n", all_pass ? "all tables pass" : "FAILED");
  return all_pass ? 0 : 1;
}
