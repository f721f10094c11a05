#pragma once
// The closed loop of a scenario: the firmware (fw::firmware_tick) and the simulator in one
// process on the in-process host backend (hal/host), lockstep, the scenario's events and faults
// played through the backend's step hook. Writes the CSV log (host_sim/log/sim_log.hpp), optional
// PNG frames (host_sim/render/), and reports what summary.json holds.
//
// The firmware's state is global: one run at a time per process.
// Needs libhal_host.a (sim_tests and host programs link it; unit_tests do not).
#include <cstdint>
#include <string>
#include <vector>

#include "firmware/firmware.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/walking_metrics.hpp"

namespace host_sim {

struct RunOptions {
  std::string log_path;          // "" = no log file
  std::string* log_text = nullptr;  // if set, the log (header and rows) is also appended here
  int log_decimation = 0;        // 0 = the scenario's
  std::string frames_dir;        // "" = no frames; else frame_00000.png ... at `fps`
  double fps = 30.0;
  int frame_width = 640;
  int frame_height = 480;
};

// Wall time of fw::firmware_tick (std::chrono), grouped by the set of tasks that ran in the tick
// (the scheduler's own statistics run on simulated time on this backend and measure nothing).
struct TickTiming {
  std::string tasks;  // e.g. "sensor_input+estimator+control"
  uint64_t ticks = 0;
  double mean_us = 0.0;
  double worst_us = 0.0;
};

struct RunResult {
  uint64_t sim_steps = 0;
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;       // the whole loop: simulator, firmware, logging, rendering
  double real_time_factor = 0.0;  // sim_time_s / wall_time_s
  double cpu_time_s = 0.0;        // process CPU time of the loop (insensitive to other load)
  double cpu_real_time_factor = 0.0;  // sim_time_s / cpu_time_s
  double sim_step_mean_us = 0.0;  // simulator step + scenario hook (hal::wait_next_tick)
  double sim_step_worst_us = 0.0;
  double min_pelvis_height_m = 0.0;
  double max_pelvis_height_m = 0.0;
  double final_pelvis_height_m = 0.0;
  bool fell = false;              // pelvis below kFallHeight_m at any time
  fw::SupervisorState supervisor;
  fw::InputStats input;
  fw::OutputStats output;
  uint64_t frames_dropped = 0;    // by lost-frame faults
  std::vector<TickTiming> tick_timing;
  uint64_t log_rows = 0;
  int frames_written = 0;
  std::string render_error;       // why no frames were written, if asked for
  WalkingSummary walking;         // host_sim/scenario/walking_metrics.hpp
};

constexpr double kFallHeight_m = 0.5;

bool run_scenario(const Scenario& scenario, const RunOptions& options, RunResult* result, std::string* error);

// summary.json of one run (scenario, timing, supervisor, frames, pelvis, fall, tick timing).
std::string summary_json(const Scenario& scenario, const RunResult& result);

}  // namespace host_sim
