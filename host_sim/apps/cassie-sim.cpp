// cassie-sim: the MuJoCo Cassie simulator on Agility's UDP protocol (host_sim/udp_server/,
// docs/udp.md). Thin main: options, signals, run, summary.
#include <csignal>
#include <cstdio>
#include <string>

#include "host_sim/udp_server/sim_server.hpp"
#include "host_sim/udp_server/sim_server_options.hpp"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
  using namespace host_sim::udp_server;
  ServerOptions options;
  std::string error;
  switch (parse_server_options(argc, argv, options, error)) {
    case ServerParseResult::kHelp:
      std::fputs(server_usage_text(), stdout);
      return 0;
    case ServerParseResult::kError:
      std::fprintf(stderr, "cassie-sim: %s\n%s", error.c_str(), server_usage_text());
      return 2;
    case ServerParseResult::kRun: break;
  }
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);

  ServerStats stats;
  if (run_sim_server(options, g_stop, stats, error) != 0) {
    std::fprintf(stderr, "cassie-sim: %s\n", error.c_str());
    return 1;
  }
  std::fputs(format_server_summary(stats).c_str(), stderr);
  return 0;
}
