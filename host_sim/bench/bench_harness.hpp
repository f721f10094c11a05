#pragma once
// Shared driver of the bench_* programs run by `make bench` (tools/bench.sh).
//
// A program lists its cases and calls bench::run(). Two measurements per case:
//  - wall time: repeated calls until ≥ 0.3 s, reported as µs per call (noisy; compare within a run),
//    and the worst of kWorstCalls calls timed one by one;
//  - instructions: under `valgrind --tool=callgrind --collect-atstart=no`, the program collects
//    exactly `kCallgrindCalls` calls of each case between client requests and dumps one profile
//    per case; tools/bench.sh divides the totals by the call count (repeatable to the instruction).
namespace bench {

struct Case {
  const char* name;
  void (*run_once)();
};

constexpr int kCallgrindCalls = 200;
constexpr int kWorstCalls = 20000;  // at most this many individually timed calls for the worst case

// Returns the process exit code. Prints "BENCH <name> us_per_call=<x> calls=<n> worst_us=<w> of <m>"
// lines (the worst of m individually timed calls: on a shared host it includes preemption).
int run(int argc, char** argv, const Case* cases, int count);

// Keeps a computed value alive so the optimiser cannot remove the work being measured.
void keep(double value);

}  // namespace bench
