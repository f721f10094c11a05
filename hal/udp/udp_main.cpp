// main() of cassie-fw-udp: parse the command line, configure the UDP backend, run the firmware
// (firmware/main.cpp) until the tick limit or a signal, then print the link statistics after the
// firmware's own report.
#include <csignal>
#include <cstdio>

#include "firmware/firmware.hpp"
#include "hal/hal.hpp"
#include "hal/udp/udp_backend.hpp"
#include "hal/udp/udp_options.hpp"

int firmware_main();

namespace {
void on_signal(int) { hal::udp::request_stop(); }

// --estimate-log: the firmware's estimate, one line each time it is made from a newer frame, so a
// test can compare it with the simulator's truth at the same tick (cassie-sim --truth-log).
void log_estimate(void* context) {
  static uint32_t last_tick = 0;
  const fw::Estimate& e = fw::firmware_estimate();
  if (!e.valid || e.source_tick == last_tick) return;
  last_tick = e.source_tick;
  std::fprintf(static_cast<std::FILE*>(context), "%u %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g %.9g\n",
               static_cast<unsigned>(e.source_tick), e.p_WB_m[0], e.p_WB_m[1], e.p_WB_m[2], e.q_WB_wxyz[0],
               e.q_WB_wxyz[1], e.q_WB_wxyz[2], e.q_WB_wxyz[3], e.v_WB_W_m_s[0], e.v_WB_W_m_s[1], e.v_WB_W_m_s[2]);
}
}  // namespace

int main(int argc, char** argv) {
  hal::udp::Options options;
  char error[200] = "";
  switch (hal::udp::parse_options(argc, argv, options, error, sizeof error)) {
    case hal::udp::ParseResult::kHelp:
      std::fputs(hal::udp::usage_text(), stdout);
      return 0;
    case hal::udp::ParseResult::kError:
      std::fprintf(stderr, "cassie-fw-udp: %s\n%s", error, hal::udp::usage_text());
      return 2;
    case hal::udp::ParseResult::kRun: break;
  }
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);

  std::FILE* estimate_log = nullptr;
  if (options.estimate_log_path[0] != '\0') {
    estimate_log = std::fopen(options.estimate_log_path, "w");
    if (estimate_log == nullptr) {
      std::fprintf(stderr, "cassie-fw-udp: cannot write %s\n", options.estimate_log_path);
      return 2;
    }
    options.after_tick = log_estimate;
    options.after_tick_context = estimate_log;
  }
  hal::udp::configure(options);
  const int status = firmware_main();
  if (estimate_log != nullptr) std::fclose(estimate_log);
  if (status != 0) {
    std::fprintf(stderr, "cassie-fw-udp: %s\n", hal::udp::init_error());
    return status;
  }
  char line[400];
  hal::udp::format_link_stats(hal::udp::link_stats(), line, sizeof line);
  hal::console_write(line);
  return 0;
}
