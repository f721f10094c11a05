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
