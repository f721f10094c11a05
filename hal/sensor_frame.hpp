#pragma once
// What Cassie reports each 2 kHz cycle, in SI units, as the firmware consumes it.
// It carries everything of cassie_out_t that control, estimation and safety use (see
// ../shared/reference/cassie_udp_protocol.md §5-6); every backend (MuJoCo in-process, Agility UDP,
// replay, bare-metal link) fills the same struct.
//
// Frames: I is the IMU frame (= pelvis axes: x forward, y left, z up); W is the world frame of the
// VectorNav (z up). Joint angles are joint-side (output) angles in the Agility/MuJoCo convention.
#include <cstdint>

namespace hal {

constexpr int kNumDrives = 10;        // actuated joints, Agility order (below)
constexpr int kNumLegJoints = 6;      // encoder-only joints: per leg shin, tarsus, foot
constexpr int kNumRadioChannels = 16;
constexpr int kNumTelemetry = 9;
constexpr int kNumMessages = 4;
// Cassie's sensor period: every source samples at 2 kHz (protocol facts §3).
constexpr uint32_t kSourceTickPeriod_us = 500;

// Drive order = cassie_user_in_t.torque order = MuJoCo actuator order.
enum DriveIndex : int {
  kLeftHipRoll = 0, kLeftHipYaw, kLeftHipPitch, kLeftKnee, kLeftFoot,
  kRightHipRoll, kRightHipYaw, kRightHipPitch, kRightKnee, kRightFoot,
};
// Encoder-only joints.
enum LegJointIndex : int {
  kLeftShin = 0, kLeftTarsus, kLeftFootJoint, kRightShin, kRightTarsus, kRightFootJoint,
};

struct DriveSample {
  double position_rad = 0.0;        // joint side
  double velocity_rad_s = 0.0;      // joint side, filtered by the drive
  double torque_Nm = 0.0;           // measured, joint side
  double torque_limit_Nm = 0.0;     // what the Agility core clamps to
  double temperature_C = 0.0;
  uint16_t status_word = 0;
};

struct JointSample {
  double position_rad = 0.0;
  double velocity_rad_s = 0.0;
};

struct ImuSample {
  double q_WI_wxyz[4] = {1.0, 0.0, 0.0, 0.0};  // orientation: world-from-IMU, unit quaternion
  double w_WI_I_rad_s[3] = {0.0, 0.0, 0.0};    // gyro, in I
  double a_I_m_s2[3] = {0.0, 0.0, 0.0};        // accelerometer specific force, in I (+g up at rest)
  double b_I_gauss[3] = {0.0, 0.0, 0.0};       // magnetometer, in I
  uint16_t vpe_status = 0;
  bool data_good = false;
};

struct RadioSample {
  double channel[kNumRadioChannels] = {};      // ≈ [-1, 1]; 8 = SA (e-stop: < 1 stops), 9 = SB
  bool signal_good = false;
};

struct SensorFrame {
  uint32_t sequence = 0;           // incremented by the backend for every new frame
  uint32_t receive_time_us = 0;    // HAL monotonic clock when the frame arrived
  // The source's 2 kHz tick at which the frame was sampled: the difference between two frames is
  // the number of kSourceTickPeriod_us periods between them (1 = consecutive, > 1 = frames lost in
  // between, 0 = the same sample again). The estimator's time step comes from it, never from
  // receive_time_us: a lockstep simulator's frames arrive faster or slower than real time.
  uint32_t source_tick = 0;
  DriveSample drive[kNumDrives];
  JointSample joint[kNumLegJoints];
  ImuSample imu;
  RadioSample radio;
  int16_t messages[kNumMessages] = {};  // Agility diagnostic codes
  bool is_calibrated = false;
  // The robot's own packet counter (the UDP header's sequence number, 8-bit wrap) where the link
  // has one; a counter that stops advancing means the robot re-sends an old frame.
  uint8_t link_counter = 0;
  bool has_link_counter = false;
};

}  // namespace hal
