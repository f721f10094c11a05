#include "host_sim/bench/bench_harness.hpp"

#include <valgrind/callgrind.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>

#include "hal/posix/cli_args.hpp"

namespace bench {

namespace {
volatile double g_sink = 0.0;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}
}  // namespace

void keep(double value) { g_sink = g_sink + value; }

int run(int argc, char** argv, const Case* cases, int count) {
  const char* only = nullptr;
  cli::Args args(argc, argv);
  while (args.next()) {
    if (args.is_help()) {
      std::printf("usage: %s [--case NAME]\ncases:", argv[0]);
      for (int c = 0; c < count; ++c) std::printf(" %s", cases[c].name);
      std::printf("\n");
      return 0;
    } else if (args.is("--case")) {
      if (args.take(&only)) {
        bool known = false;
        for (int c = 0; c < count; ++c) known = known || std::strcmp(only, cases[c].name) == 0;
        if (!known) args.fail(std::string("--case: no case '") + only + "'");
      }
    } else {
      args.unknown();
    }
  }
  if (!args.ok()) {
    std::fprintf(stderr, "%s: %s\nusage: %s [--case NAME]\n", argv[0], args.error().c_str(), argv[0]);
    return 2;
  }
  const bool under_valgrind = RUNNING_ON_VALGRIND != 0;
  for (int c = 0; c < count; ++c) {
    const Case& bench_case = cases[c];
    if (only != nullptr && std::strcmp(only, bench_case.name) != 0) continue;
    for (int i = 0; i < 3; ++i) bench_case.run_once();  // warm caches and lazy state
    if (under_valgrind) {
      CALLGRIND_ZERO_STATS;
      CALLGRIND_TOGGLE_COLLECT;
      for (int i = 0; i < kCallgrindCalls; ++i) bench_case.run_once();
      CALLGRIND_TOGGLE_COLLECT;
      CALLGRIND_DUMP_STATS_AT(bench_case.name);
      std::printf("BENCH %s callgrind_calls=%d\n", bench_case.name, kCallgrindCalls);
      continue;
    }
    long calls = 0;
    long batch = 1;
    const auto start = std::chrono::steady_clock::now();
    double elapsed = 0.0;
    while (elapsed < 0.3) {
      for (long i = 0; i < batch; ++i) bench_case.run_once();
      calls += batch;
      batch *= 2;
      elapsed = seconds_since(start);
    }
    // Worst case: calls timed one by one (the clock reads are not in the mean), at most as many as
    // the mean took (≤ 0.3 s more).
    const int worst_calls = calls < kWorstCalls ? static_cast<int>(calls) : kWorstCalls;
    double worst = 0.0;
    for (int i = 0; i < worst_calls; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      bench_case.run_once();
      const double dt = seconds_since(t0);
      worst = dt > worst ? dt : worst;
    }
    std::printf("BENCH %s us_per_call=%.3f calls=%ld worst_us=%.3f of %d\n", bench_case.name, 1e6 * elapsed / calls,
                calls, 1e6 * worst, worst_calls);
  }
  return 0;
}

}  // namespace bench
