#pragma once
// Configuration and command line of the simulator server (build/host/cassie-sim), see
// server_usage_text() and docs/udp.md.
#include <cstdint>
#include <string>
#include <vector>

namespace host_sim::udp_server {

struct ServerOptions {
  std::string address = "127.0.0.1";  // Agility's cassiesim binds 0.0.0.0; we default to loopback
  uint16_t port = 25000;
  bool real_time = false;     // -r: 2 kHz steps from the clock; default lockstep
  bool hold_pelvis = false;   // -h
  std::string log_path;       // -l FILE: per cycle packed cassie_out (697 B) + packed user_in (58 B)
  bool quiet = false;
  std::string truth_log_path;
  // --scenario FILE / --set 'KEY VALUE...': a scenario's simulator (terrain, floor friction, seed,
  // hold, IMU noise, model and simulator mismatch; docs/simulation.md), its events (push, radio,
  // estop) and sensor faults on the replies; its duration is ignored (--seconds).
  std::string scenario_path;
  std::vector<std::string> scenario_lines;  // --truth-log FILE: the pelvis truth per step (sim_server.hpp)
  // Run limits (0 = none): steps, simulated seconds, wall seconds without a valid packet.
  uint64_t max_steps = 0;
  double max_sim_time_s = 0.0;
  double idle_exit_s = 0.0;
  // Fault injection on the replies (test-oriented).
  double loss_probability = 0.0;  // each reply dropped with this probability (seeded)
  uint64_t seed = 1;
  double blackout_start_s = -1.0;  // no replies while blackout_start_s <= sim time < blackout_end_s
  double blackout_end_s = -1.0;
};

enum class ServerParseResult : unsigned char { kRun, kHelp, kError };

ServerParseResult parse_server_options(int argc, char** argv, ServerOptions& options, std::string& error);

const char* server_usage_text();

}  // namespace host_sim::udp_server
