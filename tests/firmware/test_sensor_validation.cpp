#include <cmath>
#include <limits>

#include "firmware/firmware_config.hpp"
#include "firmware/sensor_validation.hpp"
#include "tests/support/sensor_frames.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(SensorValidation) {
  const fw::SensorValidationConfig& config = fw::firmware_config().validation;
  hal::SensorFrame frame = test_support::standing_frame();
  fw::FrameCheck check() const { return fw::validate_sensor_frame(frame, config); }
};

TEST(SensorValidation, AcceptsStandingFrame) { CHECK(check() == fw::FrameCheck::kValid); }

TEST(SensorValidation, RejectsNonFiniteAnywhere) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  double* fields[] = {&frame.drive[0].position_rad, &frame.drive[9].velocity_rad_s, &frame.drive[4].torque_Nm,
                      &frame.joint[5].position_rad, &frame.joint[1].velocity_rad_s, &frame.imu.q_WI_wxyz[2],
                      &frame.imu.w_WI_I_rad_s[1],   &frame.imu.a_I_m_s2[0],         &frame.radio.channel[8]};
  for (double* field : fields) {
    const double saved = *field;
    *field = nan;
    CHECK(check() == fw::FrameCheck::kNonFinite);
    *field = -inf;
    CHECK(check() == fw::FrameCheck::kNonFinite);
    *field = saved;
  }
  CHECK(check() == fw::FrameCheck::kValid);
}

TEST(SensorValidation, RejectsEncoderJumpOutsideMechanicalRange) {
  frame.drive[3].position_rad = 0.5;  // knee range is [-164°, -37°]
  CHECK(check() == fw::FrameCheck::kPositionOutOfRange);
  frame = test_support::standing_frame();
  frame.joint[1].position_rad = -1.0;  // tarsus range is [50°, 170°]
  CHECK(check() == fw::FrameCheck::kPositionOutOfRange);
}

TEST(SensorValidation, RejectsImplausibleRatesAndTorques) {
  frame.drive[2].velocity_rad_s = 80.0;
  CHECK(check() == fw::FrameCheck::kVelocityOutOfRange);
  frame = test_support::standing_frame();
  frame.drive[2].torque_Nm = -1000.0;
  CHECK(check() == fw::FrameCheck::kTorqueOutOfRange);
  frame = test_support::standing_frame();
  frame.imu.w_WI_I_rad_s[0] = 40.0;
  CHECK(check() == fw::FrameCheck::kImuOutOfRange);
}

TEST(SensorValidation, RejectsNonUnitQuaternionAndImuNotReady) {
  frame.imu.q_WI_wxyz[0] = 0.5;
  CHECK(check() == fw::FrameCheck::kImuOutOfRange);
  frame = test_support::standing_frame();
  frame.imu.data_good = false;
  CHECK(check() == fw::FrameCheck::kImuNotReady);
}

TEST(SensorValidation, UsesMirroredRangesForTheRightLeg) {
  // Hip roll: left [-15°, 22.5°], right [-22.5°, 15°] (model table), each widened by 30°.
  const double deg = 3.14159265358979323846 / 180.0;
  frame.drive[hal::kLeftHipRoll].position_rad = 50.0 * deg;
  CHECK(check() == fw::FrameCheck::kValid);
  frame.drive[hal::kRightHipRoll].position_rad = 50.0 * deg;
  CHECK(check() == fw::FrameCheck::kPositionOutOfRange);
  frame.drive[hal::kRightHipRoll].position_rad = -50.0 * deg;
  CHECK(check() == fw::FrameCheck::kValid);
}

// issue 21: the auxiliary fields, encoder continuity, frozen content and the robot's status.
TEST(SensorValidation, RejectsNonFiniteAndImplausibleAuxiliaryFields) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  frame.imu.b_I_gauss[2] = nan;
  CHECK(check() == fw::FrameCheck::kNonFinite);
  frame = test_support::standing_frame();
  frame.drive[3].temperature_C = nan;
  CHECK(check() == fw::FrameCheck::kNonFinite);
  frame = test_support::standing_frame();
  frame.drive[8].torque_limit_Nm = std::numeric_limits<double>::infinity();
  CHECK(check() == fw::FrameCheck::kNonFinite);
  frame = test_support::standing_frame();
  frame.imu.b_I_gauss[0] = 17.0;
  CHECK(check() == fw::FrameCheck::kAuxOutOfRange);
  frame = test_support::standing_frame();
  frame.drive[1].temperature_C = 250.0;
  CHECK(check() == fw::FrameCheck::kAuxOutOfRange);
  frame = test_support::standing_frame();
  frame.drive[1].torque_limit_Nm = -1.0;
  CHECK(check() == fw::FrameCheck::kAuxOutOfRange);
}

TEST(SensorValidation, EncoderContinuityComparesTheStepWithTheVelocities) {
  hal::SensorFrame next = frame;
  next.receive_time_us = frame.receive_time_us + 500;
  CHECK(fw::check_encoder_continuity(frame, next, 5e-4, config) == fw::FrameCheck::kValid);
  // Tolerance for one 0.5 ms tick: 0.02 + 5 · 0.0005 = 0.0225 rad.
  next.drive[2].position_rad += 0.0224;
  CHECK(fw::check_encoder_continuity(frame, next, 5e-4, config) == fw::FrameCheck::kValid);
  next.drive[2].position_rad += 0.0002;
  CHECK(fw::check_encoder_continuity(frame, next, 5e-4, config) == fw::FrameCheck::kEncoderJump);
  // The same step at 40 rad/s reported by both frames is motion, not a jump.
  next.drive[2].position_rad = frame.drive[2].position_rad + 0.02 + 40.0 * 0.0005;
  frame.drive[2].velocity_rad_s = next.drive[2].velocity_rad_s = 40.0;
  CHECK(fw::check_encoder_continuity(frame, next, 5e-4, config) == fw::FrameCheck::kValid);
  next.joint[hal::kLeftTarsus].position_rad -= 0.05;
  CHECK(fw::check_encoder_continuity(frame, next, 5e-4, config) == fw::FrameCheck::kEncoderJump);
  // After 50 ms (lost or frozen frames) the slack has grown: 0.02 + 5 · 0.05 = 0.27 rad.
  frame.drive[2].velocity_rad_s = next.drive[2].velocity_rad_s = 0.0;
  CHECK(fw::check_encoder_continuity(frame, next, 0.05, config) == fw::FrameCheck::kValid);
}

TEST(SensorValidation, SameMeasurementsSeesAnyChangedBit) {
  hal::SensorFrame next = frame;
  next.sequence = frame.sequence + 1;  // bookkeeping, not a measurement
  next.receive_time_us = frame.receive_time_us + 500;
  CHECK(fw::same_measurements(frame, next));
  next.imu.a_I_m_s2[2] = std::nextafter(frame.imu.a_I_m_s2[2], 100.0);
  CHECK_FALSE(fw::same_measurements(frame, next));
}

TEST(SensorValidation, RobotStatusFlagsEachCondition) {
  UNSIGNED_LONGS_EQUAL(0, fw::robot_status(frame));
  frame.radio.signal_good = false;
  frame.is_calibrated = false;
  frame.drive[5].status_word = 0x0608;  // CiA 402 fault
  frame.messages[3] = 700;
  UNSIGNED_LONGS_EQUAL(fw::kStatusRadioLost | fw::kStatusNotCalibrated | fw::kStatusDriveFault | fw::kStatusDiagnostic,
                       fw::robot_status(frame));
  frame = test_support::standing_frame();
  frame.drive[0].status_word = 0x0233;  // switched on, not enabled
  UNSIGNED_LONGS_EQUAL(fw::kStatusDriveFault, fw::robot_status(frame));
  frame.drive[0].status_word = 0x0617;  // quick stop active (bit 5 clear)
  UNSIGNED_LONGS_EQUAL(fw::kStatusDriveFault, fw::robot_status(frame));
}
