#include "hal/udp/udp_options.hpp"

#include <getopt.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace hal::udp {

namespace {

constexpr double kTicksPerSecond = 2000.0;

bool parse_unsigned(const char* text, unsigned long long max, unsigned long long& value) {
  if (text == nullptr || *text == '\0' || *text == '-') return false;
  errno = 0;
  char* end = nullptr;
  value = std::strtoull(text, &end, 10);
  return errno == 0 && *end == '\0' && value <= max;
}

bool parse_seconds(const char* text, double& value) {
  if (text == nullptr || *text == '\0') return false;
  char* end = nullptr;
  value = std::strtod(text, &end);
  return *end == '\0' && std::isfinite(value) && value > 0.0 && value < 1e9;
}

bool copy_address(const char* text, char* out, size_t out_size) {
  if (text == nullptr || std::strlen(text) >= out_size) return false;
  std::strcpy(out, text);
  return true;
}

}  // namespace

const char* usage_text() {
  return "usage: cassie-fw-udp [options]\n"
         "The Cassie firmware on Agility's UDP protocol (cassie_out 699-byte datagrams in,\n"
         "cassie_user_in 60-byte datagrams out), against the robot or a protocol simulator.\n"
         "  -a, --remote-address ADDR  robot / simulator address      (default 127.0.0.1)\n"
         "  -p, --remote-port PORT     robot / simulator port         (default 25000)\n"
         "  -b, --local-address ADDR   address to bind                (default 127.0.0.1)\n"
         "  -c, --local-port PORT      port to bind                   (default 25001)\n"
         "  -r, --realtime             real time: 2 kHz ticks from CLOCK_MONOTONIC\n"
         "                             (default lockstep: each reply drives the next tick)\n"
         "  -t, --timeout-us US        lockstep: wait this long for a reply before the tick\n"
         "                             runs without a frame                  (default 500)\n"
         "  -d, --duration SECONDS     stop after SECONDS x 2000 ticks       (default: run until\n"
         "  -n, --ticks N              stop after N ticks                     SIGINT/SIGTERM)\n"
         "  -q, --quiet                no start-up / connection messages (the report stays)\n"
         "  -e, --estimate-log FILE    one text line per new estimate: source tick, pelvis\n"
         "                             position (m), quaternion wxyz, velocity (m/s, world)\n"
         "  -h, --help                 this text\n"
         "On exit the firmware report is printed, then one line of link statistics:\n"
         "  udp: ticks=N sent=N resent=N received=N accepted=N wrong_size=N non_boolean=N\n"
         "       foreign=N superseded=N timeouts=N late_ticks=N in_order=N repeated=N lost=N\n"
         "       loss_events=N max_delay=N send_errors=N receive_errors=N\n"
         "Real robot (Agility's network, see docs/udp.md):\n"
         "  -a 10.10.10.3 -p 25000 -b 10.10.10.100 -c 25000   (lockstep: the robot's own 2 kHz\n"
         "                                                    datagrams then drive the ticks)\n";
}

ParseResult parse_options(int argc, char** argv, Options& options, char* error, unsigned error_size) {
  enum : int { kHelpOption = 1000 };
  static const option kLong[] = {
      {"remote-address", required_argument, nullptr, 'a'}, {"remote-port", required_argument, nullptr, 'p'},
      {"local-address", required_argument, nullptr, 'b'},  {"local-port", required_argument, nullptr, 'c'},
      {"realtime", no_argument, nullptr, 'r'},             {"timeout-us", required_argument, nullptr, 't'},
      {"duration", required_argument, nullptr, 'd'},       {"ticks", required_argument, nullptr, 'n'},
      {"quiet", no_argument, nullptr, 'q'},                {"help", no_argument, nullptr, kHelpOption},
      {"estimate-log", required_argument, nullptr, 'e'},
      {nullptr, 0, nullptr, 0}};
  optind = 0;  // 0, not 1: GNU getopt then also drops its pointer into the previous argv (found by fuzzing: a
              // second parse after one stopped inside "-ab" grouped options read freed memory)
  opterr = 0;
  for (;;) {
    int long_index = -1;
    const int c = getopt_long(argc, argv, ":a:p:b:c:rt:d:n:qhe:", kLong, &long_index);
    if (c == -1) break;
    unsigned long long value = 0;
    double seconds = 0.0;
    bool ok = true;
    switch (c) {
      case 'a': ok = copy_address(optarg, options.remote_address, sizeof options.remote_address); break;
      case 'b': ok = copy_address(optarg, options.local_address, sizeof options.local_address); break;
      case 'p':
        ok = parse_unsigned(optarg, 65535, value) && value > 0;
        options.remote_port = static_cast<uint16_t>(value);
        break;
      case 'c':
        ok = parse_unsigned(optarg, 65535, value);
        options.local_port = static_cast<uint16_t>(value);
        break;
      case 'r': options.real_time = true; break;
      case 't':
        ok = parse_unsigned(optarg, 10000000, value) && value > 0;
        options.reply_timeout_us = static_cast<uint32_t>(value);
        break;
      case 'd':
        ok = parse_seconds(optarg, seconds);
        options.tick_limit = static_cast<uint64_t>(std::llround(seconds * kTicksPerSecond));
        if (options.tick_limit == 0) options.tick_limit = 1;
        break;
      case 'n':
        ok = parse_unsigned(optarg, 1ULL << 62, value) && value > 0;
        options.tick_limit = value;
        break;
      case 'q': options.quiet = true; break;
      case 'e': ok = copy_address(optarg, options.estimate_log_path, sizeof options.estimate_log_path); break;
      case 'h':
      case kHelpOption: return ParseResult::kHelp;
      case ':':
        std::snprintf(error, error_size, "option %s needs a value", argv[optind - 1]);
        return ParseResult::kError;
      default:
        std::snprintf(error, error_size, "unknown option %s", argv[optind - 1]);
        return ParseResult::kError;
    }
    if (!ok) {
      // Every option with a value has a short form, so the option is named by its letter.
      std::snprintf(error, error_size, "bad value '%s' for -%c", optarg, static_cast<char>(c));
      return ParseResult::kError;
    }
  }
  if (optind < argc) {
    std::snprintf(error, error_size, "unexpected argument '%s'", argv[optind]);
    return ParseResult::kError;
  }
  return ParseResult::kRun;
}

}  // namespace hal::udp
