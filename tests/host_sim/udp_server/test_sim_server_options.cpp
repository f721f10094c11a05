// cassie-sim's simulator options: --scenario / --set carry scenario statements, --truth-log a path.
#include <string>
#include <vector>

#include "host_sim/udp_server/sim_server_options.hpp"

#include "CppUTest/TestHarness.h"

namespace {
host_sim::udp_server::ServerParseResult parse(std::vector<std::string> words,
                                              host_sim::udp_server::ServerOptions& options, std::string& error) {
  words.insert(words.begin(), "cassie-sim");
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(&w[0]);
  argv.push_back(nullptr);
  return host_sim::udp_server::parse_server_options(static_cast<int>(words.size()), argv.data(), options, error);
}
}  // namespace

TEST_GROUP(SimServerOptions){};

TEST(SimServerOptions, ScenarioSetAndTruthLog) {
  host_sim::udp_server::ServerOptions o;
  std::string error;
  CHECK(parse({"--scenario", "x.scn", "--set", "actuation_delay_ms 1", "--set", "joint_damping_scale 1.5",
               "--truth-log", "t.txt"},
              o, error) == host_sim::udp_server::ServerParseResult::kRun);
  STRCMP_EQUAL("x.scn", o.scenario_path.c_str());
  LONGS_EQUAL(2, o.scenario_lines.size());
  STRCMP_EQUAL("joint_damping_scale 1.5", o.scenario_lines[1].c_str());
  STRCMP_EQUAL("t.txt", o.truth_log_path.c_str());
  host_sim::udp_server::ServerOptions p;
  CHECK(parse({"--set"}, p, error) == host_sim::udp_server::ServerParseResult::kError);
}
