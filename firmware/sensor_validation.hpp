#pragma once
// Plausibility check of one sensor frame before anything downstream sees it.
//
// A frame is rejected as a whole if any value the firmware uses is non-finite or outside the
// range the sensor can physically report: joint positions outside their mechanical range plus a
// margin (an encoder jump or a corrupted packet), velocities beyond what the joints can reach,
// an orientation that is not a unit quaternion, IMU rates beyond the sensor's range. A rejected
// frame is never used: the firmware keeps the last valid one and counts the rejection.
#include "hal/sensor_frame.hpp"

namespace fw {

struct Range {
  double min;
  double max;
};

struct SensorValidationConfig {
  Range drive_position_rad[hal::kNumDrives];
  Range joint_position_rad[hal::kNumLegJoints];
  double max_abs_velocity_rad_s = 50.0;  // well above any joint's no-load speed
  double max_abs_torque_Nm = 400.0;      // above every drive's torque limit
  double max_abs_gyro_rad_s = 34.9;      // VN-100 range (MuJoCo sensor cutoff in the facts)
  double max_abs_accel_m_s2 = 157.0;     // VN-100 range (MuJoCo sensor cutoff in the facts)
  double quaternion_norm_tolerance = 1e-2;
};

enum class FrameCheck : uint8_t {
  kValid,
  kNonFinite,
  kPositionOutOfRange,
  kVelocityOutOfRange,
  kTorqueOutOfRange,
  kImuOutOfRange,
  kImuNotReady,  // IMU reports its data as not good
};

FrameCheck validate_sensor_frame(const hal::SensorFrame& frame, const SensorValidationConfig& config);

}  // namespace fw
