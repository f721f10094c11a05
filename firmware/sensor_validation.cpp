#include "firmware/sensor_validation.hpp"

#include <cmath>

namespace fw {

namespace {
bool inside(double value, const Range& range) { return value >= range.min && value <= range.max; }
bool all_finite(const double* values, int count) {
  for (int i = 0; i < count; ++i) {
    if (!std::isfinite(values[i])) return false;
  }
  return true;
}
}  // namespace

FrameCheck validate_sensor_frame(const hal::SensorFrame& frame, const SensorValidationConfig& config) {
  for (const hal::DriveSample& d : frame.drive) {
    if (!std::isfinite(d.position_rad) || !std::isfinite(d.velocity_rad_s) ||
        !std::isfinite(d.torque_Nm)) {
      return FrameCheck::kNonFinite;
    }
  }
  for (const hal::JointSample& j : frame.joint) {
    if (!std::isfinite(j.position_rad) || !std::isfinite(j.velocity_rad_s)) return FrameCheck::kNonFinite;
  }
  const hal::ImuSample& imu = frame.imu;
  if (!all_finite(imu.q_WI_wxyz, 4) || !all_finite(imu.w_WI_I_rad_s, 3) || !all_finite(imu.a_I_m_s2, 3) ||
      !all_finite(frame.radio.channel, hal::kNumRadioChannels)) {
    return FrameCheck::kNonFinite;
  }

  for (int i = 0; i < hal::kNumDrives; ++i) {
    if (!inside(frame.drive[i].position_rad, config.drive_position_rad[i])) {
      return FrameCheck::kPositionOutOfRange;
    }
  }
  for (int i = 0; i < hal::kNumLegJoints; ++i) {
    if (!inside(frame.joint[i].position_rad, config.joint_position_rad[i])) {
      return FrameCheck::kPositionOutOfRange;
    }
  }
  for (const hal::DriveSample& d : frame.drive) {
    if (std::fabs(d.velocity_rad_s) > config.max_abs_velocity_rad_s) return FrameCheck::kVelocityOutOfRange;
    if (std::fabs(d.torque_Nm) > config.max_abs_torque_Nm) return FrameCheck::kTorqueOutOfRange;
  }
  for (const hal::JointSample& j : frame.joint) {
    if (std::fabs(j.velocity_rad_s) > config.max_abs_velocity_rad_s) return FrameCheck::kVelocityOutOfRange;
  }

  if (!imu.data_good) return FrameCheck::kImuNotReady;
  const double norm = std::sqrt(imu.q_WI_wxyz[0] * imu.q_WI_wxyz[0] + imu.q_WI_wxyz[1] * imu.q_WI_wxyz[1] +
                                imu.q_WI_wxyz[2] * imu.q_WI_wxyz[2] + imu.q_WI_wxyz[3] * imu.q_WI_wxyz[3]);
  if (std::fabs(norm - 1.0) > config.quaternion_norm_tolerance) return FrameCheck::kImuOutOfRange;
  for (int i = 0; i < 3; ++i) {
    if (std::fabs(imu.w_WI_I_rad_s[i]) > config.max_abs_gyro_rad_s) return FrameCheck::kImuOutOfRange;
    if (std::fabs(imu.a_I_m_s2[i]) > config.max_abs_accel_m_s2) return FrameCheck::kImuOutOfRange;
  }
  return FrameCheck::kValid;
}

}  // namespace fw
