#include "host_sim/udp_server/sim_server_options.hpp"

#include <getopt.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace host_sim::udp_server {

namespace {

bool parse_unsigned(const char* text, unsigned long long max, unsigned long long& value) {
  if (text == nullptr || *text == '\0' || *text == '-') return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtoull(text, &end, 10);
  return errno == 0 && *end == '\0' && value <= max;
}

bool parse_double(const char* text, double& value) {
  if (text == nullptr || *text == '\0') return false;
  char* end = nullptr;
  value = std::strtod(text, &end);
  return *end == '\0' && std::isfinite(value);
}

}  // namespace

const char* server_usage_text() {
  return "usage: cassie-sim [options]\n"
         "MuJoCo Cassie simulator serving Agility's UDP protocol: receives cassie_user_in (60-byte\n"
         "datagrams), replies cassie_out (699 bytes) to the source of the newest valid command.\n"
         "  -a ADDR              address to bind                         (default 127.0.0.1)\n"
         "  -p PORT              port to bind                            (default 25000)\n"
         "  -r                   real time: one step every 500 us with the newest command, inputs\n"
         "                       zeroed after 10 ms without a valid packet (default lockstep: one\n"
         "                       step per received command; waits for the first one either way)\n"
         "  -h                   hold the pelvis (springs on the floating base)\n"
         "  -l FILE              binary log, per step: packed cassie_out (697 B) then packed\n"
         "                       cassie_user_in (58 B) (docs/udp.md)\n"
         "  -q                   no start-up messages (the summary stays)\n"
         "  --scenario FILE      a scenario file's simulator (terrain, hold, IMU noise, mismatch,\n"
         "                       actuation delay, sensor latency, contact model, ...), its events\n"
         "                       (push, radio, estop) and sensor faults on the replies\n"
         "                       (docs/simulation.md); its duration is ignored\n"
         "  --set 'KEY VALUE..'  one scenario statement, after the file (repeatable), e.g.\n"
         "                       --set 'actuation_delay_ms 1' --set 'radio 2 9 1'\n"
         "  --truth-log FILE     text, per step: the tick of the reply it produces (its packet\n"
         "                       number, counted without wrap), then the true pelvis position (m),\n"
         "                       quaternion wxyz and velocity (m/s, world) the reply describes\n"
         "  --steps N            exit after N steps\n"
         "  --seconds S          exit after S seconds of simulated time\n"
         "  --idle-exit S        exit after S wall-clock seconds without a valid packet\n"
         "  --loss P             drop each reply with probability P (0..1)\n"
         "  --seed N             seed of the loss draws                  (default 1)\n"
         "  --blackout T0 T1     send no replies while T0 <= simulated time < T1 (seconds)\n"
         "  --help               this text\n"
         "At exit one summary line:\n"
         "  cassie-sim: steps=N received=N accepted=N wrong_size=N superseded=N in_order=N\n"
         "    repeated=N lost=N max_delay=N replies=N dropped_loss=N dropped_blackout=N ...\n";
}

ServerParseResult parse_server_options(int argc, char** argv, ServerOptions& o, std::string& error) {
  enum : int { kSteps = 1000, kSeconds, kIdleExit, kLoss, kSeed, kBlackout, kHelp, kTruthLog, kScenario, kSet };
  static const option kLong[] = {{"steps", required_argument, nullptr, kSteps},
                                 {"seconds", required_argument, nullptr, kSeconds},
                                 {"idle-exit", required_argument, nullptr, kIdleExit},
                                 {"loss", required_argument, nullptr, kLoss},
                                 {"seed", required_argument, nullptr, kSeed},
                                 {"blackout", required_argument, nullptr, kBlackout},
                                 {"help", no_argument, nullptr, kHelp},
                                 {"truth-log", required_argument, nullptr, kTruthLog},
                                 {"scenario", required_argument, nullptr, kScenario},
                                 {"set", required_argument, nullptr, kSet},
                                 {nullptr, 0, nullptr, 0}};
  optind = 0;  // 0, not 1: GNU getopt then also drops its pointer into the previous argv (found by fuzzing: a
              // second parse after one stopped inside "-ab" grouped options read freed memory)
  opterr = 0;
  for (;;) {
    int long_index = -1;
    const int c = getopt_long(argc, argv, ":a:p:rhl:q", kLong, &long_index);
    if (c == -1) break;
    const std::string name = c < 256 ? std::string("-") + static_cast<char>(c)
                                     : std::string("--") + (long_index >= 0 ? kLong[long_index].name : "?");
    unsigned long long n = 0;
    double x = 0.0;
    bool ok = true;
    switch (c) {
      case 'a': o.address = optarg; break;
      case 'p':
        ok = parse_unsigned(optarg, 65535, n) && n > 0;
        o.port = static_cast<uint16_t>(n);
        break;
      case 'r': o.real_time = true; break;
      case 'h': o.hold_pelvis = true; break;
      case 'l': o.log_path = optarg; break;
      case 'q': o.quiet = true; break;
      case kSteps:
        ok = parse_unsigned(optarg, 1ULL << 62, n);
        o.max_steps = n;
        break;
      case kSeconds: ok = parse_double(optarg, o.max_sim_time_s) && o.max_sim_time_s >= 0.0; break;
      case kIdleExit: ok = parse_double(optarg, o.idle_exit_s) && o.idle_exit_s >= 0.0; break;
      case kLoss:
        ok = parse_double(optarg, o.loss_probability) && o.loss_probability >= 0.0 && o.loss_probability <= 1.0;
        break;
      case kSeed:
        ok = parse_unsigned(optarg, ~0ULL, n);
        o.seed = n;
        break;
      case kBlackout:
        // Two values: T0 is this option's argument, T1 the next word.
        ok = parse_double(optarg, o.blackout_start_s) && optind < argc && parse_double(argv[optind], x) &&
             o.blackout_start_s >= 0.0 && x > o.blackout_start_s;
        if (ok) {
          o.blackout_end_s = x;
          ++optind;
        }
        break;
      case kTruthLog: o.truth_log_path = optarg; break;
      case kScenario: o.scenario_path = optarg; break;
      case kSet: o.scenario_lines.push_back(optarg); break;
      case kHelp: return ServerParseResult::kHelp;
      case ':': error = std::string("option ") + argv[optind - 1] + " needs a value"; return ServerParseResult::kError;
      default: error = std::string("unknown option ") + argv[optind - 1]; return ServerParseResult::kError;
    }
    if (!ok) {
      error = "bad value for " + std::string(c == kBlackout ? "--blackout (needs T0 T1, 0 <= T0 < T1)" : name);
      return ServerParseResult::kError;
    }
  }
  if (optind < argc) {
    error = std::string("unexpected argument '") + argv[optind] + "'";
    return ServerParseResult::kError;
  }
  return ServerParseResult::kRun;
}

}  // namespace host_sim::udp_server
