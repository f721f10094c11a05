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
  for (const hal::DriveSample& d : frame.drive) {
    if (!std::isfinite(d.torque_limit_Nm) || !std::isfinite(d.temperature_C)) return FrameCheck::kNonFinite;
  }
  const hal::ImuSample& imu = frame.imu;
  if (!all_finite(imu.q_WI_wxyz, 4) || !all_finite(imu.w_WI_I_rad_s, 3) || !all_finite(imu.a_I_m_s2, 3) ||
      !all_finite(imu.b_I_gauss, 3) || !all_finite(frame.radio.channel, hal::kNumRadioChannels)) {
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
  for (const hal::DriveSample& d : frame.drive) {
    if (!inside(d.temperature_C, config.temperature_C) || d.torque_limit_Nm < 0.0 ||
        d.torque_limit_Nm > config.max_torque_limit_Nm) {
      return FrameCheck::kAuxOutOfRange;
    }
  }
  for (double b : imu.b_I_gauss) {
    if (std::fabs(b) > config.max_abs_magnetic_gauss) return FrameCheck::kAuxOutOfRange;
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

namespace {
bool step_explained(double q0, double v0, double q1, double v1, double dt, const SensorValidationConfig& c) {
  const double predicted = 0.5 * (v0 + v1) * dt;
  return std::fabs((q1 - q0) - predicted) <= c.jump_tolerance_rad + c.velocity_uncertainty_rad_s * dt;
}
}  // namespace

FrameCheck check_encoder_continuity(const hal::SensorFrame& previous, const hal::SensorFrame& frame, double dt,
                                    const SensorValidationConfig& config) {
  for (int i = 0; i < hal::kNumDrives; ++i) {
    const hal::DriveSample& a = previous.drive[i];
    const hal::DriveSample& b = frame.drive[i];
    if (!step_explained(a.position_rad, a.velocity_rad_s, b.position_rad, b.velocity_rad_s, dt, config)) {
      return FrameCheck::kEncoderJump;
    }
  }
  for (int i = 0; i < hal::kNumLegJoints; ++i) {
    const hal::JointSample& a = previous.joint[i];
    const hal::JointSample& b = frame.joint[i];
    if (!step_explained(a.position_rad, a.velocity_rad_s, b.position_rad, b.velocity_rad_s, dt, config)) {
      return FrameCheck::kEncoderJump;
    }
  }
  return FrameCheck::kValid;
}

bool same_measurements(const hal::SensorFrame& p, const hal::SensorFrame& f) {
  for (int i = 0; i < hal::kNumDrives; ++i) {
    if (p.drive[i].position_rad != f.drive[i].position_rad || p.drive[i].velocity_rad_s != f.drive[i].velocity_rad_s ||
        p.drive[i].torque_Nm != f.drive[i].torque_Nm) {
      return false;
    }
  }
  for (int i = 0; i < hal::kNumLegJoints; ++i) {
    if (p.joint[i].position_rad != f.joint[i].position_rad || p.joint[i].velocity_rad_s != f.joint[i].velocity_rad_s) {
      return false;
    }
  }
  for (int i = 0; i < 4; ++i) {
    if (p.imu.q_WI_wxyz[i] != f.imu.q_WI_wxyz[i]) return false;
  }
  for (int i = 0; i < 3; ++i) {
    if (p.imu.w_WI_I_rad_s[i] != f.imu.w_WI_I_rad_s[i] || p.imu.a_I_m_s2[i] != f.imu.a_I_m_s2[i] ||
        p.imu.b_I_gauss[i] != f.imu.b_I_gauss[i]) {
      return false;
    }
  }
  return true;
}

uint8_t robot_status(const hal::SensorFrame& frame) {
  uint8_t flags = 0;
  if (!frame.radio.signal_good) flags |= kStatusRadioLost;
  if (!frame.is_calibrated) flags |= kStatusNotCalibrated;
  for (const hal::DriveSample& d : frame.drive) {
    if ((d.status_word & kCia402StateMask) != kCia402OperationEnabled) flags |= kStatusDriveFault;
  }
  for (int16_t code : frame.messages) {
    if (code != 0) flags |= kStatusDiagnostic;
  }
  return flags;
}

}  // namespace fw
