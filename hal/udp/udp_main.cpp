// main() of cassie-fw-udp: parse the command line, configure the UDP backend, run the firmware
// (firmware/main.cpp) until the tick limit or a signal, then print the link statistics after the
// firmware's own report.
#include <csignal>
#include <cstdio>

#include "hal/hal.hpp"
#include "hal/udp/udp_backend.hpp"
#include "hal/udp/udp_options.hpp"

int firmware_main();

namespace {
void on_signal(int) { hal::udp::request_stop(); }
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

  hal::udp::configure(options);
  const int status = firmware_main();
  if (status != 0) {
    std::fprintf(stderr, "cassie-fw-udp: %s\n", hal::udp::init_error());
    return status;
  }
  char line[400];
  hal::udp::format_link_stats(hal::udp::link_stats(), line, sizeof line);
  hal::console_write(line);
  return 0;
}
