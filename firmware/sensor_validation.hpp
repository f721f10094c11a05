#pragma once
// Plausibility check of one sensor frame before anything downstream sees it.
//
// A frame is rejected as a whole if any value the firmware uses is non-finite or outside the
// range the sensor can physically report: joint positions outside their mechanical range plus a
// margin (an encoder jump or a corrupted packet), velocities beyond what the joints can reach,
// an orientation that is not a unit quaternion, IMU rates beyond the sensor's range. A rejected
// frame is never used: the firmware keeps the last valid one and counts the rejection.
//
// Every floating-point field of hal::SensorFrame is checked for finiteness, including those the
// controller does not use today (magnetometer, drive temperatures and torque limits): a NaN
// anywhere means a corrupted frame. Fields of cassie_out_t that the HAL does not carry (battery,
// pressure, VectorNav and CPU temperatures, EtherCAT status, medulla counters, dc-link voltages)
// are never read by the firmware (hal/cassie_udp/frame_conversion.cpp drops them).
#include <cstdint>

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
  double max_abs_magnetic_gauss = 16.0;   // VN-100 range ±2.5 G; beyond a few gauss is no Earth field
  Range temperature_C = {-60.0, 200.0};   // what a drive thermistor can report
  double max_torque_limit_Nm = 400.0;     // reported limits are 45..217 Nm (protocol facts §6)
  // Encoder continuity (a jump inside the mechanical range): between two accepted frames dt
  // apart, each position may differ from what the reported velocities predict, ½(v₀ + v₁)·dt, by
  // at most jump_tolerance_rad + velocity_uncertainty_rad_s·dt. The slack covers the drives'
  // filtered (lagging) velocities through an impact (the drives' 9-tap FIR lags ≈ 2 ms: 2 rad/s
  // at 1000 rad/s²) and the encoders' quantisation (foot joint: 7.7e-4 rad); a real jump (a
  // slipped or corrupted encoder) is tenths of a radian.
  double jump_tolerance_rad = 0.02;
  double velocity_uncertainty_rad_s = 5.0;
  // Frozen frames: this many consecutive accepted frames with bit-identical measurements (100 ms:
  // the VN-100's noise changes its output every sample; the reference simulator repeats one IMU
  // sample at most twice), or with the robot's packet counter not advancing (10 ms, the stale
  // limit: cassiesim -r re-sends its counter only on the ticks our command did not arrive).
  uint32_t frozen_identical_frames = 200;
  uint32_t frozen_counter_frames = 20;
};

enum class FrameCheck : uint8_t {
  kValid,
  kNonFinite,
  kPositionOutOfRange,
  kVelocityOutOfRange,
  kTorqueOutOfRange,
  kImuOutOfRange,
  kImuNotReady,  // IMU reports its data as not good
  kEncoderJump,  // a position step the reported velocities do not explain
  kAuxOutOfRange,  // magnetometer, temperature or torque limit outside what the sensor reports
};

FrameCheck validate_sensor_frame(const hal::SensorFrame& frame, const SensorValidationConfig& config);

// Continuity of the encoders between the last accepted frame and a new one that passed
// validate_sensor_frame (kValid or kEncoderJump), dt_s apart: the time since `previous`'s
// measurements were taken (for a run of identical frames, since the first of them; the firmware
// takes it from SensorFrame::source_tick).
FrameCheck check_encoder_continuity(const hal::SensorFrame& previous, const hal::SensorFrame& frame, double dt_s,
                                    const SensorValidationConfig& config);

// True if every measurement (drives, joints, IMU) is bit-for-bit the one of `previous`: a real
// robot's IMU noise changes some bit every sample, a frozen link does not.
bool same_measurements(const hal::SensorFrame& previous, const hal::SensorFrame& frame);

// What the robot reports about itself (not about the world): conditions under which the firmware
// must not command torque. A bit mask; 0 = all good.
enum RobotStatusFlag : uint8_t {
  kStatusRadioLost = 1u << 0,      // receiver or its medulla reports no signal
  kStatusNotCalibrated = 1u << 1,  // is_calibrated false
  kStatusDriveFault = 1u << 2,     // some drive's CiA 402 state is not "operation enabled"
  kStatusDiagnostic = 1u << 3,     // some messages[] entry non-zero (an Agility DiagnosticCode)
};
// CiA 402 (the Elmo drives' profile): state = status word & 0x006F; 0x0027 = operation enabled
// (ready to switch on, switched on, operation enabled, voltage enabled, quick stop inactive, no
// fault). The simulator and a healthy robot report 0x0637.
constexpr uint16_t kCia402StateMask = 0x006F;
constexpr uint16_t kCia402OperationEnabled = 0x0027;
uint8_t robot_status(const hal::SensorFrame& frame);

}  // namespace fw
