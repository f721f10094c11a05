#include "firmware/supervisor.hpp"

#include "CppUTest/TestHarness.h"

namespace {
fw::SupervisorState running_supervisor() {
  fw::SupervisorState s;
  fw::SupervisorConfig c;
  for (uint32_t i = 0; i < c.valid_frames_to_run; ++i) fw::supervisor_report_frame(s, c, true);
  return s;
}
}  // namespace

TEST_GROUP(Supervisor){};

TEST(Supervisor, StartsInStartupAndRunsAfterConsecutiveValidFrames) {
  fw::SupervisorState s;
  fw::SupervisorConfig c;
  c.valid_frames_to_run = 5;
  CHECK(s.mode == fw::Mode::kStartup);
  for (int i = 0; i < 4; ++i) fw::supervisor_report_frame(s, c, true);
  fw::supervisor_report_frame(s, c, false);  // a gap restarts the count
  for (int i = 0; i < 4; ++i) fw::supervisor_report_frame(s, c, true);
  CHECK(s.mode == fw::Mode::kStartup);
  fw::supervisor_report_frame(s, c, true);
  CHECK(s.mode == fw::Mode::kRun);
}

TEST(Supervisor, DampingFaultsMoveRunToDamping) {
  const fw::Fault damping_faults[] = {fw::Fault::kTaskOverrun, fw::Fault::kCommandInvalid,
                                      fw::Fault::kEstimatorDivergence};
  for (fw::Fault f : damping_faults) {
    fw::SupervisorState s = running_supervisor();
    fw::supervisor_raise(s, f);
    CHECK(s.mode == fw::Mode::kDamping);
    UNSIGNED_LONGS_EQUAL(1, s.fault_count[static_cast<int>(f)]);
    CHECK(s.last_fault == f);
  }
}

TEST(Supervisor, StopFaultsLatchFaultStop) {
  const fw::Fault stop_faults[] = {fw::Fault::kSensorStale, fw::Fault::kEStop};
  for (fw::Fault f : stop_faults) {
    fw::SupervisorState s = running_supervisor();
    fw::supervisor_raise(s, f);
    CHECK(s.mode == fw::Mode::kFaultStop);
    CHECK_FALSE(fw::supervisor_reset(s));  // latched
    fw::SupervisorConfig c;
    for (int i = 0; i < 100; ++i) fw::supervisor_report_frame(s, c, true);
    CHECK(s.mode == fw::Mode::kFaultStop);
  }
}

TEST(Supervisor, NeverLeavesFaultStopForDamping) {
  fw::SupervisorState s = running_supervisor();
  fw::supervisor_raise(s, fw::Fault::kEStop);
  fw::supervisor_raise(s, fw::Fault::kTaskOverrun);
  CHECK(s.mode == fw::Mode::kFaultStop);
}

TEST(Supervisor, RejectedFramesAreCountedWithoutModeChange) {
  fw::SupervisorState s = running_supervisor();
  fw::supervisor_raise(s, fw::Fault::kSensorInvalid);
  fw::supervisor_raise(s, fw::Fault::kSensorInvalid);
  CHECK(s.mode == fw::Mode::kRun);
  UNSIGNED_LONGS_EQUAL(2, s.fault_count[static_cast<int>(fw::Fault::kSensorInvalid)]);
}

TEST(Supervisor, ResetFromDampingRequiresValidSensingAgain) {
  fw::SupervisorState s = running_supervisor();
  fw::supervisor_raise(s, fw::Fault::kTaskOverrun);
  CHECK(fw::supervisor_reset(s));
  CHECK(s.mode == fw::Mode::kStartup);
  fw::SupervisorConfig c;
  for (uint32_t i = 0; i + 1 < c.valid_frames_to_run; ++i) fw::supervisor_report_frame(s, c, true);
  CHECK(s.mode == fw::Mode::kStartup);
  fw::supervisor_report_frame(s, c, true);
  CHECK(s.mode == fw::Mode::kRun);
}

TEST(Supervisor, DampingFaultInStartupIsCountedButTorqueStaysZero) {
  fw::SupervisorState s;
  fw::supervisor_raise(s, fw::Fault::kTaskOverrun);
  CHECK(s.mode == fw::Mode::kStartup);
  UNSIGNED_LONGS_EQUAL(1, s.fault_count[static_cast<int>(fw::Fault::kTaskOverrun)]);
}

TEST(Supervisor, IgnoresOutOfRangeFaultValues) {
  fw::SupervisorState s = running_supervisor();
  fw::supervisor_raise(s, fw::Fault::kCount);
  CHECK(s.mode == fw::Mode::kRun);
  STRCMP_EQUAL("none", fw::fault_name(fw::Fault::kCount));
  STRCMP_EQUAL("FAULT_STOP", fw::mode_name(fw::Mode::kFaultStop));
}

// issue 21: stop faults latch only once torque was commanded; the SB recovery rule.
TEST(Supervisor, StopFaultsInStartupDoNotLatch) {
  const fw::Fault faults[] = {fw::Fault::kSensorStale, fw::Fault::kEStop, fw::Fault::kSensorFrozen};
  for (fw::Fault f : faults) {
    fw::SupervisorState s;
    fw::supervisor_raise(s, f);
    CHECK(s.mode == fw::Mode::kStartup);
    UNSIGNED_LONGS_EQUAL(1, s.fault_count[static_cast<int>(f)]);
  }
  fw::SupervisorState s = running_supervisor();
  fw::supervisor_raise(s, fw::Fault::kSensorFrozen);
  CHECK(s.mode == fw::Mode::kFaultStop);
}

TEST(Supervisor, ModeSwitchDecodesNearestPosition) {
  CHECK(fw::decode_mode_switch(-1.0) == fw::ModeSwitch::kNull);
  CHECK(fw::decode_mode_switch(-0.6) == fw::ModeSwitch::kNull);
  CHECK(fw::decode_mode_switch(-0.4) == fw::ModeSwitch::kStand);
  CHECK(fw::decode_mode_switch(0.0) == fw::ModeSwitch::kStand);
  CHECK(fw::decode_mode_switch(0.6) == fw::ModeSwitch::kWalk);
}

TEST(Supervisor, DampingIsLeftThroughSbNullThenStand) {
  fw::SupervisorState s = running_supervisor();
  fw::supervisor_raise(s, fw::Fault::kRadioLost);
  CHECK(s.mode == fw::Mode::kDamping);
  for (int i = 0; i < 10; ++i) fw::supervisor_mode_switch(s, fw::ModeSwitch::kStand);
  CHECK(s.mode == fw::Mode::kDamping);  // no reset without the null position
  fw::supervisor_mode_switch(s, fw::ModeSwitch::kNull);
  CHECK(s.mode == fw::Mode::kDamping);
  fw::supervisor_mode_switch(s, fw::ModeSwitch::kWalk);
  CHECK(s.mode == fw::Mode::kStartup);
  UNSIGNED_LONGS_EQUAL(1, s.operator_resets);
  UNSIGNED_LONGS_EQUAL(0, s.consecutive_valid_frames);
}

TEST(Supervisor, SbNullStopsRunAndFaultStopIgnoresSb) {
  fw::SupervisorState s = running_supervisor();
  fw::supervisor_mode_switch(s, fw::ModeSwitch::kNull);
  CHECK(s.mode == fw::Mode::kDamping);
  UNSIGNED_LONGS_EQUAL(1, s.operator_stops);
  fw::supervisor_mode_switch(s, fw::ModeSwitch::kStand);
  CHECK(s.mode == fw::Mode::kStartup);  // the stop armed the reset
  fw::SupervisorState stopped = running_supervisor();
  fw::supervisor_raise(stopped, fw::Fault::kEStop);
  fw::supervisor_mode_switch(stopped, fw::ModeSwitch::kNull);
  fw::supervisor_mode_switch(stopped, fw::ModeSwitch::kStand);
  CHECK(stopped.mode == fw::Mode::kFaultStop);
}
