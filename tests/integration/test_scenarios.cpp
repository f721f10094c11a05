// The shipped scenarios closed-loop: the firmware on the in-process backend reacts to each
// scenario's events and faults as docs/safety.md says, and fixed seeds give bit-identical logs.
// Durations are shortened where the outcome is decided early (the suite stays fast under ASan).
#include <cmath>
#include <cstdio>
#include <string>

#include "firmware/firmware.hpp"
#include "host_sim/log/sim_log.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/scenario_run.hpp"
#include "tests/integration/closed_loop_run.hpp"

#include "CppUTest/TestHarness.h"

namespace {

host_sim::Scenario load(const char* name, double duration_s = 0.0) {
  host_sim::Scenario s;
  std::string error;
  CHECK_TEXT(host_sim::load_scenario_file(std::string("host_sim/scenarios/") + name + ".scn", &s, &error), error.c_str());
  if (duration_s > 0.0) s.duration_s = duration_s;
  return s;
}


uint32_t faults(const host_sim::RunResult& r, fw::Fault f) { return r.supervisor.fault_count[static_cast<int>(f)]; }

}  // namespace

TEST_GROUP(Scenarios){};

TEST(Scenarios, HoldStandingStaysAtOneMetreInRun) {
  const host_sim::RunResult r = run_closed_loop(load("hold_standing", 1.0));
  UNSIGNED_LONGS_EQUAL(2000, r.sim_steps);
  UNSIGNED_LONGS_EQUAL(2000, r.input.frames_accepted);
  UNSIGNED_LONGS_EQUAL(0, r.input.frames_rejected);
  CHECK(r.supervisor.mode == fw::Mode::kRun);
  // Held where it starts (1.01 m, the model's initial pose); it sags a few mm on the springs.
  CHECK(r.min_pelvis_height_m > 0.99);
  CHECK(r.max_pelvis_height_m < 1.0101);
  CHECK_FALSE(r.fell);
}

TEST(Scenarios, UnpoweredDropFallsWithoutASensorFault) {
  const host_sim::RunResult r = run_closed_loop(load("drop_unpowered", 1.5));
  CHECK(r.final_pelvis_height_m < 0.3);
  CHECK(r.fell);
  UNSIGNED_LONGS_EQUAL(0, r.input.frames_rejected);
}

TEST(Scenarios, EStopAtOneSecondLatchesFaultStop) {
  const host_sim::RunResult r = run_closed_loop(load("estop", 1.1));
  CHECK(r.supervisor.mode == fw::Mode::kFaultStop);
  UNSIGNED_LONGS_EQUAL(1, faults(r, fw::Fault::kEStop));
  CHECK(r.supervisor.last_fault == fw::Fault::kEStop);
}

TEST(Scenarios, FiveMillisecondsOfNanGyroAreRejectedWithoutAStop) {
  const host_sim::RunResult r = run_closed_loop(load("sensor_nan", 1.1));
  UNSIGNED_LONGS_EQUAL(10, r.input.frames_rejected);
  UNSIGNED_LONGS_EQUAL(10, r.input.rejected_non_finite);
  UNSIGNED_LONGS_EQUAL(10, faults(r, fw::Fault::kSensorInvalid));
  UNSIGNED_LONGS_EQUAL(0, faults(r, fw::Fault::kSensorStale));
  CHECK(r.supervisor.mode == fw::Mode::kRun);
}

TEST(Scenarios, TwentyMillisecondsWithoutFramesTripTheStaleLimit) {
  const host_sim::RunResult r = run_closed_loop(load("lost_frames", 1.1));
  UNSIGNED_LONGS_EQUAL(40, r.frames_dropped);
  UNSIGNED_LONGS_EQUAL(40, r.input.ticks_without_frame);
  UNSIGNED_LONGS_EQUAL(1, faults(r, fw::Fault::kSensorStale));
  CHECK(r.supervisor.mode == fw::Mode::kFaultStop);
}

TEST(Scenarios, SensorFaultTourIsCountedPerCause) {
  const host_sim::RunResult r = run_closed_loop(load("sensor_faults", 2.1));
  UNSIGNED_LONGS_EQUAL(8, r.input.rejected_imu);             // imu_invalid 4 ms
  UNSIGNED_LONGS_EQUAL(6, r.input.rejected_out_of_range);    // knee 3 rad off for 3 ms
  UNSIGNED_LONGS_EQUAL(4, r.input.rejected_non_finite);      // NaN velocity 2 ms
  UNSIGNED_LONGS_EQUAL(0, r.input.ticks_without_frame);      // frozen frames still arrive
  CHECK(r.supervisor.mode == fw::Mode::kRun);
}

TEST(Scenarios, LogHasOneRowPerDecimatedTickAndRecordsTheMode) {
  host_sim::Scenario s = load("estop", 1.1);
  s.log_decimation = 10;
  std::string log;
  const host_sim::RunResult r = run_closed_loop(s, &log);
  UNSIGNED_LONGS_EQUAL(220, r.log_rows);
  size_t lines = 0;
  for (char c : log) lines += c == '\n';
  UNSIGNED_LONGS_EQUAL(221, lines);  // header + rows
  CHECK(log.compare(0, host_sim::sim_log_header().size(), host_sim::sim_log_header()) == 0);
  // The last row: FAULT_STOP (3) after the e-stop.
  const size_t last = log.rfind('\n', log.size() - 2);
  const std::string row = log.substr(last + 1);
  CHECK(row.find(",3,") != std::string::npos);
}

TEST(Scenarios, FixedSeedGivesBitIdenticalClosedLoopLogs) {
  host_sim::Scenario s = load("rough", 0.3);
  std::string first, second, other;
  run_closed_loop(s, &first);
  run_closed_loop(s, &second);
  s.seed += 1;
  run_closed_loop(s, &other);
  CHECK(first.size() > 10000);
  CHECK(first == second);
  CHECK(first != other);
}

TEST(Scenarios, SummaryNamesTheOutcome) {
  const host_sim::Scenario s = load("lost_frames", 1.1);
  const host_sim::RunResult r = run_closed_loop(s);
  const std::string j = host_sim::summary_json(s, r);
  CHECK(j.find("\"scenario\": \"lost_frames\"") != std::string::npos);
  CHECK(j.find("\"final_mode\": \"FAULT_STOP\"") != std::string::npos);
  CHECK(j.find("\"sensor_stale\": 1") != std::string::npos);
  CHECK(j.find("\"fell\": false") != std::string::npos);
  CHECK(j.find("\"real_time_factor\": ") != std::string::npos);
  CHECK(j.find("\"tasks\": \"sensor_input+estimator+control\"") != std::string::npos);
}

// issue 21 item 4: a held robot (no foot in contact: the EKF on the IMU alone) stays in RUN; before
// the fix its covariance passed the divergence limits after 8.1 s (estimator_divergence, DAMPING).
TEST(Scenarios, AHeldRobotIsNoEstimatorDivergence) {
  host_sim::Scenario s = load("hold_standing", 12.0);
  s.imu_noise = false;
  const host_sim::RunResult r = run_closed_loop(s);
  CHECK(r.supervisor.mode == fw::Mode::kRun);
  UNSIGNED_LONGS_EQUAL(0, faults(r, fw::Fault::kEstimatorDivergence));
  UNSIGNED_LONGS_EQUAL(0, r.supervisor.mode_changes - 1);  // STARTUP → RUN only
}

// issue 21 item 2: a simulation that goes unstable ends the run with an error naming the time and
// the cause, instead of MuJoCo resetting it every step forever. The parser refuses these values
// (host_sim/scenario/scenario.cpp); the runner is checked with them set directly.
TEST(Scenarios, AnUnstableSimulationStopsWithAClearError) {
  host_sim::Scenario s = load("hold_standing", 3.0);
  host_sim::Push p;
  p.time_s = 0.1;
  p.force_W_N[0] = 1e12;
  p.duration_s = 0.1;
  s.pushes.push_back(p);
  host_sim::RunOptions options;
  host_sim::RunResult result;
  std::string error;
  CHECK_FALSE(host_sim::run_scenario(s, options, &result, &error));
  std::printf("  [unstable push] %s\n", error.c_str());
  CHECK_TEXT(error.find("simulation unstable at t = 0.1") == 0, error.c_str());
  CHECK_TEXT(error.find("MuJoCo reset the simulation") != std::string::npos ||
                 error.find("non-finite") != std::string::npos,
             error.c_str());
}

// issue 21 item 5 closed loop: frozen frames and the radio's switches.
TEST(Scenarios, FrozenFramesStopTheMotors) {
  // Frozen from 0.5 s: the 200th identical frame at ≈ 0.600 s; frames past it are not used, so
  // the stale limit follows 10 ms later. Stopped in between, the stop is the frozen fault's.
  host_sim::RunResult r = run_closed_loop(load("frozen_frames", 0.595));
  CHECK(r.supervisor.mode == fw::Mode::kRun);
  r = run_closed_loop(load("frozen_frames", 0.605));
  CHECK(r.supervisor.mode == fw::Mode::kFaultStop);
  UNSIGNED_LONGS_EQUAL(1, faults(r, fw::Fault::kSensorFrozen));
  UNSIGNED_LONGS_EQUAL(0, faults(r, fw::Fault::kSensorStale));
  CHECK(r.supervisor.last_fault == fw::Fault::kSensorFrozen);
  CHECK(r.input.rejected_frozen > 0);
}

TEST(Scenarios, SbRecoversFromDampingAndAPartialSaStops) {
  host_sim::Scenario s = load("operator_sb", 1.4);
  host_sim::RunResult r = run_closed_loop(s);
  CHECK(r.supervisor.mode == fw::Mode::kRun);
  UNSIGNED_LONGS_EQUAL(1, r.supervisor.operator_stops);
  UNSIGNED_LONGS_EQUAL(1, r.supervisor.operator_resets);
  UNSIGNED_LONGS_EQUAL(4, r.supervisor.mode_changes);  // STARTUP→RUN→DAMPING→STARTUP→RUN
  r = run_closed_loop(load("operator_sb"));
  CHECK(r.supervisor.mode == fw::Mode::kFaultStop);
  UNSIGNED_LONGS_EQUAL(1, faults(r, fw::Fault::kEStop));
}
