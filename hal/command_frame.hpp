#pragma once
// What the firmware sends each 2 kHz cycle: joint-side torques in the drive order of
// sensor_frame.hpp (= cassie_user_in_t.torque) and the 9 telemetry words shown on the radio.
#include <cstdint>

#include "hal/sensor_frame.hpp"

namespace hal {

struct CommandFrame {
  double torque_Nm[kNumDrives] = {};
  int16_t telemetry[kNumTelemetry] = {};
};

}  // namespace hal
