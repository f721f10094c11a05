#include "hal/cassie_udp/frame_conversion.hpp"

namespace cassie_udp {
namespace {

void copy_drive(const ElmoOut& drive, hal::DriveSample& sample) {
  sample.position_rad = drive.position;
  sample.velocity_rad_s = drive.velocity;
  sample.torque_Nm = drive.torque;
  sample.torque_limit_Nm = drive.torque_limit;
  sample.temperature_C = drive.drive_temperature;
  sample.status_word = drive.status_word;
}

void copy_joint(const JointOut& joint, hal::JointSample& sample) {
  sample.position_rad = joint.position;
  sample.velocity_rad_s = joint.velocity;
}

// One leg's drives and joints, at the offsets of that leg in the hal index enums.
void copy_leg(const LegOut& leg, int first_drive, int first_joint, hal::SensorFrame& frame) {
  copy_drive(leg.hip_roll_drive, frame.drive[first_drive + 0]);
  copy_drive(leg.hip_yaw_drive, frame.drive[first_drive + 1]);
  copy_drive(leg.hip_pitch_drive, frame.drive[first_drive + 2]);
  copy_drive(leg.knee_drive, frame.drive[first_drive + 3]);
  copy_drive(leg.foot_drive, frame.drive[first_drive + 4]);
  copy_joint(leg.shin_joint, frame.joint[first_joint + 0]);
  copy_joint(leg.tarsus_joint, frame.joint[first_joint + 1]);
  copy_joint(leg.foot_joint, frame.joint[first_joint + 2]);
}

static_assert(hal::kLeftHipYaw == hal::kLeftHipRoll + 1 && hal::kLeftHipPitch == hal::kLeftHipRoll + 2 &&
                  hal::kLeftKnee == hal::kLeftHipRoll + 3 && hal::kLeftFoot == hal::kLeftHipRoll + 4 &&
                  hal::kRightHipYaw == hal::kRightHipRoll + 1 &&
                  hal::kRightHipPitch == hal::kRightHipRoll + 2 &&
                  hal::kRightKnee == hal::kRightHipRoll + 3 && hal::kRightFoot == hal::kRightHipRoll + 4,
              "copy_leg assumes each leg's drives are consecutive, roll, yaw, pitch, knee, foot");
static_assert(hal::kLeftTarsus == hal::kLeftShin + 1 && hal::kLeftFootJoint == hal::kLeftShin + 2 &&
                  hal::kRightTarsus == hal::kRightShin + 1 &&
                  hal::kRightFootJoint == hal::kRightShin + 2,
              "copy_leg assumes each leg's joints are consecutive, shin, tarsus, foot");
static_assert(hal::kNumRadioChannels == 16 && hal::kNumMessages == 4 && hal::kNumDrives == 10 &&
                  hal::kNumTelemetry == 9,
              "HAL frame sizes must match the Agility messages");

}  // namespace

void to_sensor_frame(const CassieOut& message, hal::SensorFrame& frame) {
  copy_leg(message.left_leg, hal::kLeftHipRoll, hal::kLeftShin, frame);
  copy_leg(message.right_leg, hal::kRightHipRoll, hal::kRightShin, frame);

  const VectorNavOut& vn = message.pelvis.vector_nav;
  for (int i = 0; i < 4; ++i) frame.imu.q_WI_wxyz[i] = vn.orientation[i];
  for (int i = 0; i < 3; ++i) {
    frame.imu.w_WI_I_rad_s[i] = vn.angular_velocity[i];
    frame.imu.a_I_m_s2[i] = vn.linear_acceleration[i];
    frame.imu.b_I_gauss[i] = vn.magnetic_field[i];
  }
  frame.imu.vpe_status = vn.vpe_status;
  frame.imu.data_good = vn.data_good;

  const RadioOut& radio = message.pelvis.radio;
  for (int i = 0; i < hal::kNumRadioChannels; ++i) frame.radio.channel[i] = radio.channel[i];
  frame.radio.signal_good = radio.radio_receiver_signal_good && radio.receiver_medulla_signal_good;

  for (int i = 0; i < hal::kNumMessages; ++i) frame.messages[i] = message.messages[i];
  frame.is_calibrated = message.is_calibrated;
}

void from_command_frame(const hal::CommandFrame& command, CassieUserIn& message) {
  for (int i = 0; i < hal::kNumDrives; ++i) message.torque[i] = command.torque_Nm[i];
  for (int i = 0; i < hal::kNumTelemetry; ++i) message.telemetry[i] = command.telemetry[i];
}

void to_command_frame(const CassieUserIn& message, hal::CommandFrame& command) {
  for (int i = 0; i < hal::kNumDrives; ++i) command.torque_Nm[i] = message.torque[i];
  for (int i = 0; i < hal::kNumTelemetry; ++i) command.telemetry[i] = message.telemetry[i];
}

}  // namespace cassie_udp
