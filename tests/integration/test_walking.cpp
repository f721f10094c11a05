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

namespace {

// Stand 2 s, then SB to "step" (radio channel 9 = +1), optionally a forward stick (channel 0).
// Stepping from 2 s; at `command_at_s` the stick `stick` on radio channel `channel` (0 LV forward,
// 1 LH lateral, positive = left).
host_sim::Scenario stepping(double duration_s, double stick, double command_at_s, int channel) {
  host_sim::Scenario s = standing(duration_s);
  s.name = "walking_test_step";
  s.imu_noise = true;
  host_sim::RadioEvent e{};
  e.time_s = 0.0;
  e.channel = 9;
  e.value = 0.0;
  s.radio_events.push_back(e);
  e.time_s = 2.0;
  e.value = 1.0;
  s.radio_events.push_back(e);
  if (stick != 0.0) {
    e.time_s = command_at_s;
    e.channel = channel;
    e.value = stick;
    s.radio_events.push_back(e);
  }
  return s;
}

// Pelvis x, y (truth) at the first logged row at or after t.
bool pelvis_xy_at(const Log& log, double t, double* x, double* y) {
  const int ct = log.column("time_s"), cx = log.column("pelvis_p_WB_x_m"), cy = log.column("pelvis_p_WB_y_m");
  if (ct < 0 || cx < 0 || cy < 0) return false;
  for (const std::vector<double>& row : log.rows) {
    if (row[ct] >= t) {
      *x = row[cx];
      *y = row[cy];
      return true;
    }
  }
  return false;
}

// Runs `s` (one log row per 20 ticks) and gives the pelvis's (truth) average velocity over [t0, t1].
struct AverageVelocity {
  bool fell = true, logged = false;
  double vx_mps = 0.0, vy_mps = 0.0;
};
AverageVelocity average_velocity(host_sim::Scenario s, double t0, double t1) {
  s.log_decimation = 20;
  std::string text;
  const host_sim::RunResult r = run_closed_loop(s, &text);
  const Log log = parse(text);
  AverageVelocity v;
  v.fell = r.fell;
  double x0 = 0.0, y0 = 0.0, x1 = 0.0, y1 = 0.0;
  v.logged = pelvis_xy_at(log, t0, &x0, &y0) && pelvis_xy_at(log, t1, &x1, &y1);
  v.vx_mps = (x1 - x0) / (t1 - t0);
  v.vy_mps = (y1 - y0) / (t1 - t0);
  return v;
}

}  // namespace

TEST(Walking, StepsInPlaceForTenSecondsWithoutAFall) {
  // Seed 1 of the step-in-place statistics in docs/walking.md (the full-model gait: 16 of 16 seeds
  // step the whole 12 s; the simple-model gait 6 of 8). Under the sanitisers 4.5 s: the launch ends
  // at 2.8 s, then a step every 0.43 s.
  const host_sim::RunResult r = run_closed_loop(stepping(kSanitized ? 4.5 : 12.0, 0.0, 0.0, 0));
  CHECK_FALSE(r.fell);
  CHECK(r.supervisor.mode == fw::Mode::kRun);
  CHECK(r.walking.steps >= (kSanitized ? 3u : 20u));
  UNSIGNED_LONGS_EQUAL(0, r.output.commands_rejected);
}

TEST(Walking, ForwardCommandWalksForward) {
  // Half stick (0.3 m/s with vx_max 0.6) from 4 s; the average over 6–11 s is the 0.2–0.4 m/s
  // (full-model gait, seeds 1–16: 0.25–0.29 m/s, none falls; docs/walking.md).
  if (kSanitized) return;  // 12 s of simulation: the plain build only
  const AverageVelocity v = average_velocity(stepping(11.5, 0.5, 4.0, 0), 6.0, 11.0);
  CHECK_FALSE(v.fell);
  CHECK(v.logged);
  CHECK_TEXT(v.vx_mps > 0.2 && v.vx_mps < 0.4, ("average forward speed " + std::to_string(v.vx_mps) + " m/s").c_str());
}

TEST(Walking, LateralCommandMovesSideways) {
  // Full stick left (0.1 m/s) from 5 s; the average over 7–11 s is towards the left without a fall
  // (full-model gait, seeds 1–16: 0.19–0.27 m/s, twice the command, none falls; docs/walking.md),
  // and the forward drift stays small beside it.
  if (kSanitized) return;  // 11.5 s of simulation: the plain build only
  const AverageVelocity v = average_velocity(stepping(11.5, 1.0, 5.0, 1), 7.0, 11.0);
  CHECK_FALSE(v.fell);
  CHECK(v.logged);
  CHECK_TEXT(v.vy_mps > 0.05 && v.vy_mps < 0.4, ("average lateral speed " + std::to_string(v.vy_mps) + " m/s").c_str());
  CHECK_TEXT(std::fabs(v.vy_mps) > std::fabs(v.vx_mps), ("forward drift " + std::to_string(v.vx_mps) + " m/s").c_str());
}
