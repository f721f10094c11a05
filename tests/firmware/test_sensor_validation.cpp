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
