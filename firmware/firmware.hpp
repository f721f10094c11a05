#pragma once
// The firmware as a whole: the composition root that owns every component's static state and
// the task table (firmware.cpp). A main loop — firmware/main.cpp on the target and on POSIX,
// the in-process simulation on hosts — does:
//
//   hal::init(); fw::firmware_init();
//   while (!hal::should_stop()) { hal::wait_next_tick(); fw::firmware_tick(); }
//   fw::firmware_report();
#include <cstdint>

#include "firmware/estimator_stage.hpp"
#include "firmware/scheduler.hpp"
#include "firmware/supervisor.hpp"
#include "hal/sensor_frame.hpp"

namespace fw {

// Counters of the sensor input stage (one per rejection cause, see sensor_validation.hpp).
struct InputStats {
  uint32_t frames_accepted = 0;
  uint32_t frames_rejected = 0;
  uint32_t rejected_non_finite = 0;
  uint32_t rejected_out_of_range = 0;
  uint32_t rejected_imu = 0;
  uint32_t ticks_without_frame = 0;      // total
  uint32_t consecutive_ticks_stale = 0;  // since the last valid frame
  uint32_t backend_errors = 0;
  // Added by issue 21.
  uint32_t rejected_encoder_jump = 0;       // position step not explained by the velocities
  uint32_t rejected_aux = 0;                // magnetometer / temperature / torque limit out of range
  uint32_t rejected_frozen = 0;             // frames past the frozen limit (not used)
  uint32_t consecutive_identical = 0;       // accepted frames identical to the previous one
  uint32_t consecutive_counter_stuck = 0;   // frames whose robot packet counter did not advance
  uint32_t ticks_waiting_for_link = 0;      // ticks before the first valid frame (not stale)
  uint32_t frames_not_ready = 0;            // valid frames with a blocking robot status / e-stop / SB null
  uint8_t robot_status = 0;                 // last RobotStatusFlag mask (sensor_validation.hpp)
};

struct OutputStats {
  uint32_t commands_sent = 0;
  uint32_t commands_clamped = 0;
  uint32_t commands_rejected = 0;  // non-finite controller output replaced by damping
};

void firmware_init();
void firmware_tick();
// Prints task statistics, mode and fault counters through hal::console_write.
void firmware_report();

// Read-only views for tests and host tools.
const Scheduler& firmware_scheduler();
const SupervisorState& firmware_supervisor();
const InputStats& firmware_input_stats();
const OutputStats& firmware_output_stats();
const hal::SensorFrame& firmware_latest_valid_frame();
const Estimate& firmware_estimate();

}  // namespace fw
