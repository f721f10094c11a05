#pragma once
// cassie_out_t: what Cassie (or a protocol simulator) sends to the controller every 2 kHz cycle,
// held in memory exactly as Agility declares it (../shared/reference/cassie_udp_protocol.md §5):
// same nesting, same field order, C `double` kept as double, `int` as int32_t, `unsigned int` as
// uint32_t, `unsigned char` as uint8_t, `unsigned short` as uint16_t, `DiagnosticCodes` as int16_t.
// Field names are Agility's, spelled snake_case (vectorNav.angularVelocity ->
// vector_nav.angular_velocity), so every field is found by name in the facts' offset table.
//
// This is a wire mirror, so the names carry no unit suffix; the units are Agility's SI units:
// drive/joint position rad and velocity rad/s on the joint (output) side, torque Nm, temperatures
// °C, voltages V, current A, VectorNav angular velocity rad/s and linear acceleration m/s² (specific
// force) in the IMU frame, orientation a unit quaternion (w, x, y, z) world-from-IMU, pressure kPa.
// The firmware consumes it through to_sensor_frame() (frame_conversion.hpp), whose frame has units
// in its names.
//
// Everything is zero-initialised, so `CassieOut out{}` is a valid all-zero message.
#include <cstddef>
#include <cstdint>

namespace cassie_udp {

// Packed size on the wire (no header), facts §1.
constexpr size_t kCassieOutPackedBytes = 697;

struct TargetPcOut {
  int32_t ether_cat_status[6] = {};
  int32_t ether_cat_notifications[21] = {};
  double task_execution_time = 0.0;  // s
  uint32_t overload_counter = 0;
  double cpu_temperature = 0.0;  // °C
};

struct BatteryOut {
  bool data_good = false;
  double state_of_charge = 0.0;  // 0..1
  double voltage[12] = {};       // V per cell
  double current = 0.0;          // A
  double temperature[4] = {};    // °C
};

struct RadioOut {
  bool radio_receiver_signal_good = false;
  bool receiver_medulla_signal_good = false;
  double channel[16] = {};  // ≈ [-1, 1]; facts §8 for the channel map
};

struct VectorNavOut {
  bool data_good = false;
  uint16_t vpe_status = 0;
  double pressure = 0.0;
  double temperature = 0.0;
  double magnetic_field[3] = {};
  double angular_velocity[3] = {};
  double linear_acceleration[3] = {};
  double orientation[4] = {};  // w, x, y, z
};

struct PelvisOut {
  TargetPcOut target_pc;
  BatteryOut battery;
  RadioOut radio;
  VectorNavOut vector_nav;
  uint8_t medulla_counter = 0;
  uint16_t medulla_cpu_load = 0;
  bool bleeder_state = false;
  bool left_reed_switch_state = false;
  bool right_reed_switch_state = false;
  double vtm_temperature = 0.0;
};

// One Elmo drive (elmo_out_t).
struct ElmoOut {
  uint16_t status_word = 0;
  double position = 0.0;
  double velocity = 0.0;
  double torque = 0.0;  // measured
  double drive_temperature = 0.0;
  double dc_link_voltage = 0.0;
  double torque_limit = 0.0;
  double gear_ratio = 0.0;
};

// An encoder-only joint (cassie_joint_out_t).
struct JointOut {
  double position = 0.0;
  double velocity = 0.0;
};

struct LegOut {
  ElmoOut hip_roll_drive;
  ElmoOut hip_yaw_drive;
  ElmoOut hip_pitch_drive;
  ElmoOut knee_drive;
  ElmoOut foot_drive;
  JointOut shin_joint;
  JointOut tarsus_joint;
  JointOut foot_joint;
  uint8_t medulla_counter = 0;
  uint16_t medulla_cpu_load = 0;
  bool reed_switch_state = false;
};

struct CassieOut {
  PelvisOut pelvis;
  LegOut left_leg;
  LegOut right_leg;
  bool is_calibrated = false;
  int16_t messages[4] = {};  // DiagnosticCodes (diagnostic_codes.hpp)
};

}  // namespace cassie_udp
