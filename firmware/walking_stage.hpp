#pragma once
// The control task's work (2 kHz): the walking controller (algorithms/control/walking_controller.hpp)
// on the newest valid sensor frame and the estimator's latest estimate, driven by the radio as on the
// robot (control-estimation facts, radio channels):
//   SB (channel 9): −1 (null) joint damping, 0 stand, +1 step (in place, or walking by command);
//   LV (channel 0): forward speed, full stick = WalkingConfig::vx_max_mps;
//   LH (channel 1): lateral speed, positive = towards the robot's left (+y), full stick = vy_max_mps.
// Without a radio signal the request is "stand" with zero speed. The SA e-stop stays with the
// supervisor (firmware.cpp). The controller runs only in the supervisor's RUN; whenever RUN is not
// the mode it is reset, so that every entry into RUN starts with the start-up torque ramp.
#include "algorithms/control/walking_controller.hpp"
#include "firmware/estimator_stage.hpp"
#include "hal/sensor_frame.hpp"

namespace fw {

constexpr int kRadioSB = 9;
constexpr int kRadioLV = 0;
constexpr int kRadioLH = 1;

void walking_stage_init();
// One control tick: fills request_Nm (finite, within the torque limits). `run` = supervisor in RUN.
void walking_stage_run(bool run, const hal::SensorFrame& frame, const Estimate& estimate,
                       double (&request_Nm)[hal::kNumDrives]);

const control::WalkingState& walking_state();
const control::WalkingOutput& walking_output();
const control::WalkingConfig& walking_config();

}  // namespace fw
