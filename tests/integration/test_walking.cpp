// The walking controller closed-loop (firmware + MuJoCo, in process): standing up from the
// simulator's initial pose without a hold, torques always finite and within the drives' limits, the
// e-stop cutting torque within one tick, a push while standing. Long runs only in the plain build:
// under the sanitisers the simulated time is cut (kSanitized), the physics being the same.
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "firmware/firmware.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/scenario_run.hpp"
#include "tests/integration/closed_loop_run.hpp"

#include "CppUTest/TestHarness.h"

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

host_sim::Scenario standing(double duration_s) {
  host_sim::Scenario s;
  s.name = "walking_test_stand";
  s.duration_s = duration_s;
  s.seed = 1;
  s.hold_pelvis = false;
  return s;
}

// Columns of a log by name.
struct Log {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  int column(const std::string& name) const {
    for (size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return static_cast<int>(i);
    }
    return -1;
  }
};
Log parse(const std::string& text) {
  Log log;
  std::istringstream in(text);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::string cell;
    std::istringstream cells(line);
    while (std::getline(cells, cell, ',')) {
      if (header) {
        log.names.push_back(cell);
      } else {
        row.push_back(std::strtod(cell.c_str(), nullptr));
      }
    }
    if (!header) log.rows.push_back(row);
    header = false;
  }
  return log;
}

const char* kDrives[10] = {"left_hip_roll", "left_hip_yaw", "left_hip_pitch", "left_knee", "left_foot",
                           "right_hip_roll", "right_hip_yaw", "right_hip_pitch", "right_knee", "right_foot"};

}  // namespace

TEST_GROUP(Walking){};

TEST(Walking, StandsUpFromTheInitialPoseWithoutAHold) {
  const double duration = kSanitized ? 2.0 : 10.0;
  const host_sim::RunResult r = run_closed_loop(standing(duration));
  CHECK(r.supervisor.mode == fw::Mode::kRun);
  CHECK_FALSE(r.fell);
  // Standing height: the library's standing p̄_com height + 0.125 m, the springs loaded.
  CHECK(r.final_pelvis_height_m > 0.85);
  CHECK(r.final_pelvis_height_m < 1.0);
  UNSIGNED_LONGS_EQUAL(0, r.output.commands_rejected);
}

TEST(Walking, TorquesStayFiniteAndWithinTheDriveLimitsThroughStepsAndFalls) {
  // The walking scenario's first seconds: standing, the launch into stepping and (today) a fall and
  // its damping: every command the simulator applied is finite and within the joint torque limits.
  host_sim::Scenario s;
  std::string error;
  CHECK_TEXT(host_sim::load_scenario_file("host_sim/scenarios/walking.scn", &s, &error), error.c_str());
  s.duration_s = kSanitized ? 2.6 : 6.0;
  s.log_decimation = 1;
  std::string text;
  run_closed_loop(s, &text);
  const Log log = parse(text);
  CHECK(log.rows.size() > 1000);
  double worst_fraction = 0.0;
  for (int d = 0; d < 10; ++d) {
    const int c = log.column(std::string("cmd_") + kDrives[d] + "_Nm");
    CHECK(c >= 0);
    const double limit = cassie::joint_torque_limit_Nm(cassie::kLegActuators[d % 5]);
    for (const std::vector<double>& row : log.rows) {
      CHECK(std::isfinite(row[c]));
      worst_fraction = std::fmax(worst_fraction, std::fabs(row[c]) / limit);
    }
  }
  CHECK(worst_fraction <= 1.0 + 1e-12);
  CHECK(worst_fraction > 0.05);  // the controller did command torque
}

TEST(Walking, EStopWhileStandingCutsTorqueWithinOneTick) {
  host_sim::Scenario s = standing(1.6);
  s.log_decimation = 1;
  host_sim::RadioEvent e{};
  e.time_s = 1.5;
  e.channel = 8;
  e.value = -1.0;
  s.radio_events.push_back(e);
  std::string text;
  const host_sim::RunResult r = run_closed_loop(s, &text);
  CHECK(r.supervisor.mode == fw::Mode::kFaultStop);
  const Log log = parse(text);
  const int sa = log.column("radio_sa");
  const int t = log.column("time_s");
  CHECK(sa >= 0);
  size_t engaged = 0;
  while (engaged < log.rows.size() && log.rows[engaged][sa] > 0.0) ++engaged;
  CHECK(engaged > 10 && engaged + 1 < log.rows.size());
  double before = 0.0, after = 0.0;
  for (int d = 0; d < 10; ++d) {
    const int c = log.column(std::string("cmd_") + kDrives[d] + "_Nm");
    before = std::fmax(before, std::fabs(log.rows[engaged - 1][c]));
    // The row of the frame that carries the engaged SA still shows the command applied in that
    // step (computed from the frame before); from the next tick on the torque is zero.
    for (size_t i = engaged + 1; i < log.rows.size(); ++i) after = std::fmax(after, std::fabs(log.rows[i][c]));
  }
  CHECK(log.rows[engaged][t] >= 1.5);
  CHECK(before > 10.0);  // it was standing on its motors
  DOUBLES_EQUAL(0.0, after, 0.0);
}

TEST(Walking, StandingSurvivesASidewaysPush) {
  // 7 N·s sideways (35 N for 0.2 s) at 1.5 s while standing, then 2 s to recover (measured with
  // cassie-run: 8 N·s survived, 12 N·s not; standing has no stepping reflex).
  host_sim::Scenario s = standing(kSanitized ? 2.0 : 3.5);
  host_sim::Push p{};
  p.time_s = 1.5;
  p.force_W_N[1] = 35.0;
  p.duration_s = 0.2;
  s.pushes.push_back(p);
  const host_sim::RunResult r = run_closed_loop(s);
  CHECK_FALSE(r.fell);
  CHECK(r.supervisor.mode == fw::Mode::kRun);
}
