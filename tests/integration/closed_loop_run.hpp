#pragma once
// One closed-loop run of a scenario (firmware + in-process MuJoCo) for the integration suites:
// fails the calling test with the runner's message if the scenario could not run.
#include <string>

#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/scenario_run.hpp"

#include "CppUTest/TestHarness.h"

inline host_sim::RunResult run_closed_loop(const host_sim::Scenario& s, std::string* log = nullptr) {
  host_sim::RunOptions options;
  options.log_text = log;
  host_sim::RunResult result;
  std::string error;
  CHECK_TEXT(host_sim::run_scenario(s, options, &result, &error), error.c_str());
  return result;
}
