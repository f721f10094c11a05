#pragma once
// Conversion between the Agility messages and the firmware's HAL frames (hal/sensor_frame.hpp,
// hal/command_frame.hpp). Pure copies: no scaling, no filtering, no validation — a NaN in the
// message is a NaN in the frame, for the firmware's sensor validation to reject. The frames' SI
// units and frames are the Agility ones (facts §6), so no unit changes are needed.
#include "hal/cassie_udp/cassie_out.hpp"
#include "hal/cassie_udp/cassie_user_in.hpp"
#include "hal/command_frame.hpp"
#include "hal/sensor_frame.hpp"

namespace cassie_udp {

// Fills the sensor part of `frame` from a decoded cassie_out:
//   drive[hal::DriveIndex]  <- {left,right}Leg.{hipRoll,hipYaw,hipPitch,knee,foot}Drive
//                              (position, velocity, torque, torqueLimit, driveTemperature,
//                              statusWord)
//   joint[hal::LegJointIndex] <- {left,right}Leg.{shin,tarsus,foot}Joint
//   imu  <- pelvis.vectorNav: orientation (w x y z, world-from-IMU), angularVelocity,
//           linearAcceleration, magneticField, vpeStatus, dataGood
//   radio.channel <- pelvis.radio.channel; radio.signal_good <- radioReceiverSignalGood AND
//           receiverMedullaSignalGood (the radio is only trustworthy if both links are good)
//   messages, is_calibrated <- messages, isCalibrated
// frame.sequence, frame.receive_time_us and frame.source_tick belong to the backend and are left untouched.
void to_sensor_frame(const CassieOut& message, hal::SensorFrame& frame);

// The controller's command as cassie_user_in: torque_Nm[i] -> torque[i] (same drive order),
// telemetry copied.
void from_command_frame(const hal::CommandFrame& command, CassieUserIn& message);

// The reverse, for the simulator side: cassie_user_in -> command frame.
void to_command_frame(const CassieUserIn& message, hal::CommandFrame& command);

}  // namespace cassie_udp
