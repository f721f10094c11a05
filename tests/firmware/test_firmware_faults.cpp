// issue 21: the fault classes added to the firmware's input stage and supervisor, each on the
// deterministic replay backend with the tick at which its response is reached, its counter, and
// that nothing non-finite or beyond a drive's limit is ever written: frozen frames, the radio
// (link loss, SA's whole range, SB's recovery rule), the robot's status (calibration, drive
// status words, diagnostic codes), encoder jumps inside the mechanical range, non-finite values
// in every field, a firmware started before its robot, and a held robot (no contacts) that must
// not be called an estimator divergence.
#include <cmath>
#include <cstdint>
#include <limits>

#include "firmware/estimator_stage.hpp"
#include "firmware/firmware.hpp"
#include "firmware/firmware_config.hpp"
#include "hal/hal.hpp"
#include "hal/replay/replay_backend.hpp"
#include "tests/support/sensor_frames.hpp"

#include "CppUTest/TestHarness.h"

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr uint64_t kMaxTicks = 50000;

// Per test: what happens to the frame of a tick (return false = no frame that tick).
bool (*g_edit)(uint64_t tick, hal::SensorFrame& frame) = nullptr;
fw::Mode g_mode_at[kMaxTicks];  // the supervisor's mode after each tick
double g_velocity = 0.0;

bool source(uint64_t tick, hal::SensorFrame& frame) {
  frame = test_support::standing_frame();
  for (hal::DriveSample& d : frame.drive) d.velocity_rad_s = g_velocity;
  frame.imu.a_I_m_s2[0] = 1e-4 * static_cast<double>(tick % 7);  // sensor noise
  frame.has_link_counter = true;
  frame.link_counter = static_cast<uint8_t>(tick);
  return g_edit == nullptr || g_edit(tick, frame);
}

void run_ticks(uint64_t ticks) {
  CHECK(ticks <= kMaxTicks);
  hal::replay::Options options;
  options.source = source;
  options.stop_after_ticks = ticks;
  hal::replay::configure(options);
  CHECK(hal::init() == hal::Status::kOk);
  fw::firmware_init();
  const fw::CommandGateConfig& gate = fw::firmware_config().gate;
  uint64_t tick = 0;
  while (!hal::should_stop()) {
    hal::wait_next_tick();
    fw::firmware_tick();
    const hal::CommandFrame& sent = hal::replay::last_command();
    for (int i = 0; i < hal::kNumDrives; ++i) {
      CHECK(std::isfinite(sent.torque_Nm[i]));
      CHECK(std::fabs(sent.torque_Nm[i]) <= gate.torque_limit_Nm[i]);
    }
    g_mode_at[tick++] = fw::firmware_supervisor().mode;
  }
}

// The first tick after which the mode was `mode` (-1: never).
long first_tick_in(fw::Mode mode, uint64_t ticks) {
  for (uint64_t t = 0; t < ticks; ++t) {
    if (g_mode_at[t] == mode) return static_cast<long>(t);
  }
  return -1;
}

fw::Mode mode() { return fw::firmware_supervisor().mode; }
uint32_t faults(fw::Fault f) { return fw::firmware_supervisor().fault_count[static_cast<int>(f)]; }
bool torques_zero() {
  for (double t : hal::replay::last_command().torque_Nm) {
    if (t != 0.0) return false;
  }
  return true;
}
bool torques_damping() {
  const fw::CommandGateConfig& gate = fw::firmware_config().gate;
  for (int i = 0; i < hal::kNumDrives; ++i) {
    if (std::fabs(hal::replay::last_command().torque_Nm[i] + gate.damping_Nms_rad[i] * g_velocity) > 1e-12) return false;
  }
  return true;
}
constexpr long kRunTick = 19;  // 20 ready frames: ticks 0..19

}  // namespace

TEST_GROUP(FirmwareFaults) {
  void setup() override {
    g_edit = nullptr;
    g_velocity = 1.0;  // so that damping is distinguishable from zero torque
  }
};

TEST(FirmwareFaults, ReferenceRunReachesRunAtTick19AndStays) {
  run_ticks(1000);
  LONGS_EQUAL(kRunTick, first_tick_in(fw::Mode::kRun, 1000));
  CHECK(mode() == fw::Mode::kRun);
  for (int f = 0; f < fw::kFaultCount; ++f) UNSIGNED_LONGS_EQUAL(0, faults(static_cast<fw::Fault>(f)));
}

// --- frozen frames ---------------------------------------------------------------------------

TEST(FirmwareFaults, IdenticalFramesStopTheMotorsAtTheFrozenLimit) {
  g_edit = [](uint64_t tick, hal::SensorFrame& f) {
    if (tick >= 100) {  // the content of tick 99 from now on (the link counter still advances)
      f.imu.a_I_m_s2[0] = 1e-4 * static_cast<double>(99 % 7);
    }
    return true;
  };
  run_ticks(400);
  const long limit = static_cast<long>(fw::firmware_config().validation.frozen_identical_frames);
  LONGS_EQUAL(99 + limit, first_tick_in(fw::Mode::kFaultStop, 400));
  CHECK(g_mode_at[98 + limit] == fw::Mode::kRun);
  UNSIGNED_LONGS_EQUAL(1, faults(fw::Fault::kSensorFrozen));
  CHECK(torques_zero());
  CHECK(fw::firmware_input_stats().rejected_frozen > 0);
}

TEST(FirmwareFaults, AStuckRobotCounterStopsTheMotorsAfterTwentyFrames) {
  g_edit = [](uint64_t tick, hal::SensorFrame& f) {
    if (tick >= 100) f.link_counter = 99;
    return true;
  };
  run_ticks(300);
  const long limit = static_cast<long>(fw::firmware_config().validation.frozen_counter_frames);
  LONGS_EQUAL(99 + limit, first_tick_in(fw::Mode::kFaultStop, 300));
  UNSIGNED_LONGS_EQUAL(1, faults(fw::Fault::kSensorFrozen));
  CHECK(torques_zero());
}

TEST(FirmwareFaults, AShortlyRepeatedCounterIsTolerated) {
  g_edit = [](uint64_t tick, hal::SensorFrame& f) {
    if (tick % 50 < 5) f.link_counter = static_cast<uint8_t>(tick - tick % 50);  // 5 repeats in 50
    return true;
  };
  run_ticks(1000);
  CHECK(mode() == fw::Mode::kRun);
  UNSIGNED_LONGS_EQUAL(0, faults(fw::Fault::kSensorFrozen));
}

// --- radio -------------------------------------------------------------------------------------

TEST(FirmwareFaults, RadioLinkLossDampsInTheSameTick) {
  g_edit = [](uint64_t tick, hal::SensorFrame& f) {
    if (tick >= 100) f.radio.signal_good = false;
    return true;
  };
  run_ticks(200);
  LONGS_EQUAL(100, first_tick_in(fw::Mode::kDamping, 200));
  UNSIGNED_LONGS_EQUAL(1, faults(fw::Fault::kRadioLost));
  CHECK(torques_damping());
}

TEST(FirmwareFaults, SaNotFullyReleasedCutsTorqueOverItsWholeRange) {
  const double positions[] = {0.999, 0.7, 0.5, 0.0, -0.3, -1.0};
  for (double sa : positions) {
    static double g_sa;
    g_sa = sa;
    g_edit = [](uint64_t tick, hal::SensorFrame& f) {
      if (tick >= 100) f.radio.channel[8] = g_sa;
      return true;
    };
    run_ticks(200);
    LONGS_EQUAL(100, first_tick_in(fw::Mode::kFaultStop, 200));
    UNSIGNED_LONGS_EQUAL(1, faults(fw::Fault::kEStop));
    CHECK(torques_zero());
  }
}

TEST(FirmwareFaults, SaIsHonouredEvenWithTheRadioReportedLost) {
  g_edit = [](uint64_t tick, hal::SensorFrame& f) {
    if (tick >= 100) f.radio.signal_good = false;
    if (tick >= 150) f.radio.channel[8] = 0.2;
    return true;
  };
  run_ticks(200);
  LONGS_EQUAL(100, first_tick_in(fw::Mode::kDamping, 200));
  LONGS_EQUAL(150, first_tick_in(fw::Mode::kFaultStop, 200));
  CHECK(torques_zero());
}

TEST(FirmwareFaults, PoweringUpWithTheEStopEngagedWaitsInStartupUntilReleased) {
  g_edit = [](uint64_t tick, hal::SensorFrame& f) {
    if (tick < 500) f.radio.channel[8] = -1.0;
    return true;
  };
  run_ticks(1000);
  LONGS_EQUAL(-1, first_tick_in(fw::Mode::kFaultStop, 1000));
  LONGS_EQUAL(500 + kRunTick, first_tick_in(fw::Mode::kRun, 1000));
  UNSIGNED_LONGS_EQUAL(1, faults(fw::Fault::kEStop));
  UNSIGNED_LONGS_EQUAL(500, fw::firmware_input_stats().frames_not_ready);
}

TEST(FirmwareFaults, SbAtNullKeepsStartupAndTurnsRunIntoDamping) {
  g_edit = [](uint64_t tick, hal::SensorFrame& f) {
    if (tick < 300 || tick >= 600) f.radio.channel[9] = -1.0;  // null, stand 300..599, null again
    return true;
  };
  run_ticks(800);
  LONGS_EQUAL(300 + kRunTick, first_tick_in(fw::Mode::kRun, 800));
  LONGS_EQUAL(600, first_tick_in(fw::Mode::kDamping, 800));
  UNSIGNED_LONGS_EQUAL(1, fw::firmware_supervisor().operator_stops);
  CHECK(torques_damping());
}

TEST(FirmwareFaults, DampingIsLeftOnlyThroughSbNullThenStandAndValidSensing) {
  g_edit = [](uint64_t tick, hal::SensorFrame& f) {
    if (tick >= 100 && tick < 110) f.radio.signal_good = false;  // → DAMPING at 100
    if (tick >= 400 && tick < 410) f.radio.channel[9] = -1.0;     // SB null, then back to stand at 410
    return true;
  };
  run_ticks(1000);
  LONGS_EQUAL(100, first_tick_in(fw::Mode::kDamping, 1000));
  // Radio back at 110 with SB at stand: no reset by itself.
  CHECK(g_mode_at[399] == fw::Mode::kDamping);
  // SB at null (400..409): still damping; stand at 410: reset to STARTUP; RUN after 20 frames.
  CHECK(g_mode_at[409] == fw::Mode::kDamping);
  CHECK(g_mode_at[410] == fw::Mode::kStartup);
  CHECK(g_mode_at[410 + kRunTick - 1] == fw::Mode::kStartup);
  CHECK(g_mode_at[410 + kRunTick] == fw::Mode::kRun);
  UNSIGNED_LONGS_EQUAL(1, fw::firmware_supervisor().operator_resets);
  CHECK(mode() == fw::Mode::kRun);
}

TEST(FirmwareFaults, NoResetWhileTheFaultPersists) {
  g_edit = [](uint64_t tick, hal::SensorFrame& f) {
    if (tick >= 100) f.is_calibrated = false;                  // → DAMPING at 100, never clears
    if (tick >= 400 && tick < 410) f.radio.channel[9] = -1.0;  // the operator tries a reset
    return true;
  };
  run_ticks(1000);
  LONGS_EQUAL(100, first_tick_in(fw::Mode::kDamping, 1000));
  CHECK(g_mode_at[410] == fw::Mode::kStartup);  // reset accepted, but ...
  CHECK(mode() == fw::Mode::kStartup);          // ... RUN needs a calibrated robot
  CHECK(torques_zero());
}

TEST(FirmwareFaults, FaultStopIsNotResetBySb) {
  g_edit = [](uint64_t tick, hal::SensorFrame& f) {
    if (tick >= 100 && tick < 101) f.radio.channel[8] = -1.0;
    if (tick >= 400 && tick < 410) f.radio.channel[9] = -1.0;
    return true;
  };
  run_ticks(600);
  CHECK(mode() == fw::Mode::kFaultStop);
  CHECK(torques_zero());
}

// --- the robot's status ------------------------------------------------------------------------

TEST(FirmwareFaults, RobotStatusFaultsDampInTheSameTickAndBlockStartup) {
  bool (*const edits[])(uint64_t, hal::SensorFrame&) = {
      [](uint64_t t, hal::SensorFrame& f) { if (t >= 100) f.is_calibrated = false; return true; },
      [](uint64_t t, hal::SensorFrame& f) { if (t >= 100) f.drive[7].status_word = 0x0638; return true; },  // fault bit
      [](uint64_t t, hal::SensorFrame& f) { if (t >= 100) f.drive[2].status_word = 0x0633; return true; },  // not enabled
      [](uint64_t t, hal::SensorFrame& f) { if (t >= 100) f.messages[2] = 410; return true; },
  };
  const fw::Fault expected[] = {fw::Fault::kNotCalibrated, fw::Fault::kDriveFault, fw::Fault::kDriveFault,
                                fw::Fault::kRobotDiagnostic};
  for (int k = 0; k < 4; ++k) {
    g_edit = edits[k];
    run_ticks(300);
    LONGS_EQUAL(100, first_tick_in(fw::Mode::kDamping, 300));
    UNSIGNED_LONGS_EQUAL(1, faults(expected[k]));  // once per episode, not per frame
    CHECK(torques_damping());
  }
  // The same conditions from the first frame on: never RUN.
  for (int k = 0; k < 4; ++k) {
    static bool (*g_inner)(uint64_t, hal::SensorFrame&);
    g_inner = edits[k];
    g_edit = [](uint64_t t, hal::SensorFrame& f) { return g_inner(t + 100, f); };
    run_ticks(300);
    LONGS_EQUAL(-1, first_tick_in(fw::Mode::kRun, 300));
    CHECK(torques_zero());
  }
}

// --- encoders and non-finite fields ---------------------------------------------------------

TEST(FirmwareFaults, AnEncoderJumpInsideTheRangeIsRejected) {
  g_edit = [](uint64_t tick, hal::SensorFrame& f) {
    if (tick == 100) f.drive[hal::kLeftKnee].position_rad += 0.3;  // −0.90 rad: inside the knee's range
    if (tick == 200) f.joint[hal::kRightTarsus].position_rad -= 0.1;
    return true;
  };
  run_ticks(300);
  UNSIGNED_LONGS_EQUAL(2, fw::firmware_input_stats().rejected_encoder_jump);
  UNSIGNED_LONGS_EQUAL(2, faults(fw::Fault::kSensorInvalid));
  CHECK(mode() == fw::Mode::kRun);
  DOUBLES_EQUAL(-1.1997, fw::firmware_latest_valid_frame().drive[hal::kLeftKnee].position_rad, 0.0);
}

// The knee moves at 10 rad/s from tick 100 and 18 frames are lost (9 ms): the step of 0.095 rad
// over the gap is what the reported velocity predicts. Reported as still, the same step is a jump.
bool g_report_velocity = true;
bool moving_knee(uint64_t tick, hal::SensorFrame& f) {
  if (tick >= 110 && tick < 128) return false;
  if (tick >= 100) {
    f.drive[hal::kLeftKnee].position_rad += 10.0 * 5e-4 * static_cast<double>(tick - 100);
    f.drive[hal::kLeftKnee].velocity_rad_s = g_report_velocity ? 10.0 : 0.0;
  }
  return tick < 140;  // and stands still again after (lost frames, well short of stale)
}

TEST(FirmwareFaults, AStepExplainedByTheVelocityIsNoJump) {
  g_velocity = 0.0;
  g_report_velocity = true;
  g_edit = moving_knee;
  run_ticks(150);
  UNSIGNED_LONGS_EQUAL(0, fw::firmware_input_stats().rejected_encoder_jump);
  UNSIGNED_LONGS_EQUAL(100 + 10 + 12, fw::firmware_input_stats().frames_accepted);
  g_report_velocity = false;
  run_ticks(150);
  CHECK(fw::firmware_input_stats().rejected_encoder_jump >= 1);
}

// A link that repeats one frame for 50 ms (short of the frozen limit) while the knee moves at
// 2 rad/s: the first fresh frame is 0.1 rad on, over 50 ms of measurement time, not over one tick.
TEST(FirmwareFaults, MotionAcrossAShortFreezeIsNoJump) {
  g_velocity = 0.0;
  g_edit = [](uint64_t tick, hal::SensorFrame& f) {
    const uint64_t measured = tick >= 100 && tick < 200 ? 99 : tick;  // ticks 100..199 repeat tick 99
    f.drive[hal::kLeftKnee].position_rad += 2.0 * 5e-4 * static_cast<double>(measured);
    f.drive[hal::kLeftKnee].velocity_rad_s = 2.0;
    f.imu.a_I_m_s2[0] = 1e-4 * static_cast<double>(measured % 7);
    return true;
  };
  run_ticks(400);
  UNSIGNED_LONGS_EQUAL(0, fw::firmware_input_stats().rejected_encoder_jump);
  UNSIGNED_LONGS_EQUAL(0, faults(fw::Fault::kSensorFrozen));
  CHECK(mode() == fw::Mode::kRun);
}

TEST(FirmwareFaults, APersistentEncoderJumpEndsInAStaleStop) {
  g_edit = [](uint64_t tick, hal::SensorFrame& f) {
    if (tick >= 100) f.drive[hal::kLeftHipPitch].position_rad += 0.4;
    return true;
  };
  run_ticks(300);
  LONGS_EQUAL(100 + static_cast<long>(fw::firmware_config().stale_limit_ticks) - 1,
              first_tick_in(fw::Mode::kFaultStop, 300));
  UNSIGNED_LONGS_EQUAL(1, faults(fw::Fault::kSensorStale));
  CHECK(torques_zero());
}

TEST(FirmwareFaults, NonFiniteValuesInEveryFieldAreRejected) {
  static int g_field;
  for (g_field = 0; g_field < 7; ++g_field) {
    g_edit = [](uint64_t tick, hal::SensorFrame& f) {
      if (tick != 100) return true;
      switch (g_field) {
        case 0: f.imu.b_I_gauss[1] = kNaN; break;
        case 1: f.drive[4].temperature_C = kNaN; break;
        case 2: f.drive[9].torque_limit_Nm = std::numeric_limits<double>::infinity(); break;
        case 3: f.radio.channel[15] = kNaN; break;
        case 4: f.joint[5].velocity_rad_s = -std::numeric_limits<double>::infinity(); break;
        case 5: f.imu.q_WI_wxyz[0] = kNaN; break;
        default: f.drive[0].torque_Nm = kNaN; break;
      }
      return true;
    };
    run_ticks(200);
    UNSIGNED_LONGS_EQUAL(1, fw::firmware_input_stats().rejected_non_finite);
    CHECK(mode() == fw::Mode::kRun);
    CHECK(std::isfinite(fw::firmware_latest_valid_frame().imu.b_I_gauss[1]));
  }
}

// --- the link ---------------------------------------------------------------------------------

TEST(FirmwareFaults, AFirmwareStartedBeforeItsRobotWaitsForTheLink) {
  g_edit = [](uint64_t tick, hal::SensorFrame&) { return tick >= 4000; };  // the robot boots 2 s later
  run_ticks(5000);
  UNSIGNED_LONGS_EQUAL(0, faults(fw::Fault::kSensorStale));
  UNSIGNED_LONGS_EQUAL(4000, fw::firmware_input_stats().ticks_waiting_for_link);
  LONGS_EQUAL(4000 + kRunTick, first_tick_in(fw::Mode::kRun, 5000));
  CHECK(mode() == fw::Mode::kRun);
}

TEST(FirmwareFaults, ALinkThatWasUpAndStopsIsStale) {
  g_edit = [](uint64_t tick, hal::SensorFrame&) { return tick < 10; };  // up in STARTUP, then gone
  run_ticks(200);
  UNSIGNED_LONGS_EQUAL(1, faults(fw::Fault::kSensorStale));
  CHECK(mode() == fw::Mode::kStartup);  // no torque was ever commanded: no latch
  CHECK(torques_zero());
}

// --- estimator without contacts ------------------------------------------------------------

TEST(FirmwareFaults, AHeldRobotWithoutContactsIsNoEstimatorDivergence) {
  // standing_frame has zero measured torques: no leg loaded, the EKF runs on the IMU alone.
  g_velocity = 0.0;
  const uint32_t resets_before = fw::estimator_stats().no_contact_resets;
  run_ticks(40000);  // 20 s, more than twice the ≈ 8 s after which the covariance passes its limits
  UNSIGNED_LONGS_EQUAL(0, faults(fw::Fault::kEstimatorDivergence));
  CHECK(mode() == fw::Mode::kRun);
  CHECK(fw::estimator_stats().no_contact_resets > resets_before);  // the limits were reached
}
