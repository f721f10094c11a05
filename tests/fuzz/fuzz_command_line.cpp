// Fuzz target: the command-line parsers of the host programs, with the input split at NUL bytes
// into an argv of at most 16 words: the UDP firmware's options (hal/udp/udp_options.hpp), the sim
// server's (host_sim/udp_server/sim_server_options.hpp) and the shared strict value parsers every
// other program uses (hal/posix/cli_args.hpp). Properties (a violation traps): an accepted command
// line gives values inside the documented ranges; a rejected one says why; nothing reads past argv.
// tools/fuzz.sh builds it with libFuzzer; the unit tests replay tests/fuzz/corpus/command_line/.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "hal/posix/cli_args.hpp"
#include "hal/udp/udp_options.hpp"
#include "host_sim/udp_server/sim_server_options.hpp"

namespace {
void require(bool condition) {
  if (!condition) __builtin_trap();
}
}  // namespace

int fuzz_command_line(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;
  std::vector<std::string> words = {"prog"};
  std::string current;
  for (size_t i = 0; i < size && words.size() < 16; ++i) {
    if (data[i] == 0) {
      words.push_back(current);
      current.clear();
    } else {
      current += static_cast<char>(data[i]);
    }
  }
  if (words.size() < 16) words.push_back(current);
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(&w[0]);
  argv.push_back(nullptr);
  const int argc = static_cast<int>(words.size());

  hal::udp::Options udp;
  char error[160] = "";
  const hal::udp::ParseResult r = hal::udp::parse_options(argc, argv.data(), udp, error, sizeof error);
  if (r == hal::udp::ParseResult::kError) require(error[0] != '\0');
  if (r == hal::udp::ParseResult::kRun) require(udp.remote_port > 0 && udp.reply_timeout_us > 0);

  host_sim::udp_server::ServerOptions server;
  std::string server_error;
  const host_sim::udp_server::ServerParseResult s =
      host_sim::udp_server::parse_server_options(argc, argv.data(), server, server_error);
  if (s == host_sim::udp_server::ServerParseResult::kError) require(!server_error.empty());
  if (s == host_sim::udp_server::ServerParseResult::kRun) {
    require(server.port > 0 && server.loss_probability >= 0.0 && server.loss_probability <= 1.0);
    require(std::isfinite(server.max_sim_time_s) && server.max_sim_time_s >= 0.0);
  }

  cli::Args args(argc, argv.data());
  double x = 0.0;
  int n = 0;
  while (args.next()) {
    if (args.is("--x")) args.take_double(-1.0, 1.0, &x);
    else if (args.is("--n")) args.take_int(-5, 5, &n);
    else if (args.is_help()) break;
    else args.unknown();
  }
  if (args.ok()) require(x >= -1.0 && x <= 1.0 && n >= -5 && n <= 5);
  if (!args.ok()) require(!args.error().empty());
  for (const std::string& w : words) {
    double v = 0.0;
    long long k = 0;
    uint64_t u = 0;
    std::string why;
    if (cli::parse_double("v", w.c_str(), -1e300, 1e300, &v, &why)) require(std::isfinite(v));
    if (cli::parse_int("k", w.c_str(), -1000LL, 1000LL, &k, &why)) require(k >= -1000 && k <= 1000);
    if (cli::parse_uint64("u", w.c_str(), 1000000, &u, &why)) require(u <= 1000000);
  }
  return 0;
}

#if defined(CASSIE_FUZZ_ENTRY)
extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) { return fuzz_command_line(data, size); }
#endif
