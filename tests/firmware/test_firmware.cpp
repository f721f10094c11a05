// The whole firmware (input → estimator → control → gate) on the deterministic replay backend:
// each bad-input class gets its defined safe response, its counter, and never reaches the motors.
#include <cmath>
#include <limits>

#include "firmware/firmware.hpp"
#include "firmware/firmware_config.hpp"
#include "hal/hal.hpp"
#include "hal/replay/replay_backend.hpp"
#include "tests/support/sensor_frames.hpp"

#include "CppUTest/TestHarness.h"

namespace {

// What the scripted source does on a given tick.
enum class Script { kGood, kNaN, kLost, kEStop, kSlowInput, kEncoderJump, kPreempted };
Script (*g_script)(uint64_t tick) = nullptr;
double g_drive_velocity = 0.0;

bool scripted_source(uint64_t tick, hal::SensorFrame& frame) {
  frame = test_support::standing_frame();
  for (hal::DriveSample& d : frame.drive) d.velocity_rad_s = g_drive_velocity;
  frame.imu.a_I_m_s2[0] = 1e-4 * static_cast<double>(tick % 7);  // sensor noise: frames are never identical
  switch (g_script(tick)) {
    case Script::kGood: return true;
    case Script::kNaN: frame.imu.w_WI_I_rad_s[1] = std::numeric_limits<double>::quiet_NaN(); return true;
    case Script::kLost: return false;
    case Script::kEStop: frame.radio.channel[8] = -1.0; return true;
    case Script::kSlowInput: hal::replay::advance_us(400); return true;  // input task overruns
    case Script::kEncoderJump: frame.drive[3].position_rad = 3.0; return true;
    case Script::kPreempted: hal::replay::preempt_us(3000); return true;  // the OS ran others for 3 ms
  }
  return true;
}

void run_firmware(uint64_t ticks) {
  hal::replay::Options options;
  options.source = scripted_source;
  options.stop_after_ticks = ticks;
  hal::replay::configure(options);
  CHECK(hal::init() == hal::Status::kOk);
  fw::firmware_init();
  while (!hal::should_stop()) {
    hal::wait_next_tick();
    fw::firmware_tick();
    for (double t : hal::replay::last_command().torque_Nm) CHECK(std::isfinite(t));
  }
}

fw::Mode mode() { return fw::firmware_supervisor().mode; }
uint32_t faults(fw::Fault f) { return fw::firmware_supervisor().fault_count[static_cast<int>(f)]; }
bool all_torques_zero() {
  for (double t : hal::replay::last_command().torque_Nm) {
    if (t != 0.0) return false;
  }
  return true;
}

}  // namespace

TEST_GROUP(Firmware) {
  void setup() override { g_drive_velocity = 0.0; }
};

TEST(Firmware, GoodFramesReachRunAndSendEveryTick) {
  g_script = [](uint64_t) { return Script::kGood; };
  run_firmware(2000);
  CHECK(mode() == fw::Mode::kRun);
  UNSIGNED_LONGS_EQUAL(2000, fw::firmware_output_stats().commands_sent);
  UNSIGNED_LONGS_EQUAL(2000, fw::firmware_input_stats().frames_accepted);
  UNSIGNED_LONGS_EQUAL(500, fw::firmware_scheduler().stats(1).runs);  // estimator at 500 Hz
  UNSIGNED_LONGS_EQUAL(2000, hal::replay::commands_written());
}

TEST(Firmware, NonFiniteFrameIsRejectedCountedAndLastValidFrameKept) {
  g_script = [](uint64_t tick) { return tick >= 100 && tick < 105 ? Script::kNaN : Script::kGood; };
  run_firmware(200);
  CHECK(mode() == fw::Mode::kRun);
  UNSIGNED_LONGS_EQUAL(5, fw::firmware_input_stats().rejected_non_finite);
  UNSIGNED_LONGS_EQUAL(5, faults(fw::Fault::kSensorInvalid));
  CHECK(std::isfinite(fw::firmware_latest_valid_frame().imu.w_WI_I_rad_s[1]));
}

TEST(Firmware, EncoderJumpIsRejectedAsOutOfRange) {
  g_script = [](uint64_t tick) { return tick == 50 ? Script::kEncoderJump : Script::kGood; };
  run_firmware(100);
  UNSIGNED_LONGS_EQUAL(1, fw::firmware_input_stats().rejected_out_of_range);
  DOUBLES_EQUAL(-1.1997, fw::firmware_latest_valid_frame().drive[3].position_rad, 0.0);
  CHECK(mode() == fw::Mode::kRun);
}

TEST(Firmware, ShortPacketLossIsToleratedAndCounted) {
  g_script = [](uint64_t tick) { return tick >= 100 && tick < 110 ? Script::kLost : Script::kGood; };
  run_firmware(300);
  CHECK(mode() == fw::Mode::kRun);
  UNSIGNED_LONGS_EQUAL(10, fw::firmware_input_stats().ticks_without_frame);
  UNSIGNED_LONGS_EQUAL(0, faults(fw::Fault::kSensorStale));
}

TEST(Firmware, TenMillisecondsWithoutFramesStopsTheMotors) {
  g_drive_velocity = 2.0;  // so that damping would be non-zero: the stop must really be zero
  g_script = [](uint64_t tick) { return tick >= 100 ? Script::kLost : Script::kGood; };
  run_firmware(100 + fw::firmware_config().stale_limit_ticks - 1);
  CHECK(mode() == fw::Mode::kRun);
  run_firmware(100 + fw::firmware_config().stale_limit_ticks);
  CHECK(mode() == fw::Mode::kFaultStop);
  UNSIGNED_LONGS_EQUAL(1, faults(fw::Fault::kSensorStale));
  CHECK(all_torques_zero());
}

TEST(Firmware, EStopCutsTorqueAndLatches) {
  g_script = [](uint64_t tick) { return tick == 60 ? Script::kEStop : Script::kGood; };
  run_firmware(200);
  CHECK(mode() == fw::Mode::kFaultStop);
  UNSIGNED_LONGS_EQUAL(1, faults(fw::Fault::kEStop));
  CHECK(all_torques_zero());
}

TEST(Firmware, RepeatedOverrunsEscalateToDamping) {
  g_drive_velocity = 1.0;
  g_script = [](uint64_t tick) { return tick >= 100 && tick < 103 ? Script::kSlowInput : Script::kGood; };
  run_firmware(200);
  CHECK(mode() == fw::Mode::kDamping);
  UNSIGNED_LONGS_EQUAL(3, fw::firmware_scheduler().stats(0).overruns);
  UNSIGNED_LONGS_EQUAL(1, faults(fw::Fault::kTaskOverrun));
  const fw::CommandGateConfig& gate = fw::firmware_config().gate;
  for (int i = 0; i < hal::kNumDrives; ++i) {
    DOUBLES_EQUAL(-gate.damping_Nms_rad[i] * 1.0, hal::replay::last_command().torque_Nm[i], 1e-12);
  }
}

TEST(Firmware, NoTorqueBeforeSensingIsValid) {
  g_drive_velocity = 1.0;
  g_script = [](uint64_t tick) { return tick < 10 ? Script::kGood : Script::kNaN; };
  run_firmware(15);
  CHECK(mode() == fw::Mode::kStartup);
  CHECK(all_torques_zero());
}

TEST(Firmware, EStopIsRaisedOncePerEngagement) {
  g_script = [](uint64_t tick) { return tick >= 60 ? Script::kEStop : Script::kGood; };
  run_firmware(300);
  UNSIGNED_LONGS_EQUAL(1, faults(fw::Fault::kEStop));
}

// issue 21 item 3: the scheduler must time tasks with hal::task_clock_us, not hal::now_us. The
// replay backend's preemption moves only the wall clock: with the wrong clock each 3 ms pause
// would be a 3 ms "run" of the input task, three in a row escalate to DAMPING.
TEST(Firmware, PreemptionIsNotATaskOverrun) {
  g_script = [](uint64_t tick) { return tick >= 100 && tick < 110 ? Script::kPreempted : Script::kGood; };
  run_firmware(200);
  CHECK(mode() == fw::Mode::kRun);
  UNSIGNED_LONGS_EQUAL(0, fw::firmware_scheduler().stats(0).overruns);
  UNSIGNED_LONGS_EQUAL(0, faults(fw::Fault::kTaskOverrun));
  CHECK(fw::firmware_scheduler().stats(0).worst_us < 3000);
}
