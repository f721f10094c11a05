#pragma once
// Sensor frames for tests: a plausible frame of Cassie standing at the simulator's initial pose
// (cassie_model_facts.md, "Initial configuration"), radio on with the e-stop released and SB at
// stand, drives enabled, calibrated, no diagnostic.
#include "hal/sensor_frame.hpp"

namespace test_support {

inline hal::SensorFrame standing_frame() {
  hal::SensorFrame f;
  const double leg_drive[5] = {0.0045, 0.0, 0.4973, -1.1997, -1.5968};
  for (int i = 0; i < 5; ++i) {
    f.drive[i].position_rad = leg_drive[i];
    f.drive[5 + i].position_rad = i == 0 ? -leg_drive[i] : leg_drive[i];
  }
  const double leg_joint[3] = {0.0, 1.4267, -1.5968};  // shin, tarsus, foot
  for (int i = 0; i < 3; ++i) {
    f.joint[i].position_rad = leg_joint[i];
    f.joint[3 + i].position_rad = leg_joint[i];
  }
  for (hal::DriveSample& d : f.drive) {
    d.status_word = 0x0637;  // CiA 402 operation enabled, as the simulator and a healthy robot report
    d.temperature_C = 30.0;
    d.torque_limit_Nm = 140.63;
  }
  f.imu.a_I_m_s2[2] = 9.81;
  f.imu.data_good = true;
  f.radio.signal_good = true;
  f.radio.channel[8] = 1.0;  // SA released
  f.is_calibrated = true;
  return f;
}

}  // namespace test_support
