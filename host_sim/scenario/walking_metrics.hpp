#pragma once
// Walking metrics of a closed-loop run (host-only): the walking controller's state copied into the
// log sample, and what summary.json reports for a walking scenario (distance, speed error, steps,
// estimator velocity error, COM height and stance spring deflection against the plan).
#include <cstdint>

#include "firmware/estimator_stage.hpp"
#include "host_sim/log/sim_log.hpp"

namespace host_sim {

// Accumulated over a run, every 2 kHz tick (truth from the simulator, estimate and controller state
// from the firmware). Definitions:
//   distance_m: horizontal pelvis displacement from the first tick of stepping to the end;
//   speed_error_rms_mps: |v_xy − v_cmd| over the stepping ticks, heading frame (truth yaw), v_cmd the
//     controller's rate-limited command;
//   velocity_estimate_rms_mps: |v̂_WB − v_WB| (3-D) over the ticks with a valid estimate in RUN;
//   com_height_rms_error_m: p̄_com − p_st (z) on the measured (deflected) stance leg minus the plan's,
//     over the stepping ticks;
//   spring_deflection_rms_error_rad: stance shin-spring deflection minus the plan's (zero for the
//     simple-model library gaits), over the single-support ticks.
struct WalkingSummary {
  uint32_t steps = 0;
  double step_time_s = 0.0;
  double distance_m = 0.0;
  double speed_error_rms_mps = 0.0;
  double velocity_estimate_rms_mps = 0.0;
  double com_height_rms_error_m = 0.0;
  double spring_deflection_rms_error_rad = 0.0;
  double mean_forward_speed_mps = 0.0;   // heading-frame truth, over the stepping ticks
  double mean_lateral_speed_mps = 0.0;
  // accumulators
  bool started = false;
  double start_xy[2] = {0.0, 0.0}, last_xy[2] = {0.0, 0.0};
  double sum_speed_err2 = 0.0, sum_vel_est2 = 0.0, sum_com2 = 0.0, sum_spring2 = 0.0;
  double sum_vx = 0.0, sum_vy = 0.0;
  uint64_t n_step = 0, n_est = 0, n_ss = 0;
};

void walking_metrics_update(WalkingSummary* s, const PelvisTruth& truth, const fw::Estimate& estimate, bool run,
                            double tick_s);
void walking_metrics_finish(WalkingSummary* s);

// Copies fw::walking_output() into the log sample's walk_* fields.
void fill_walking_sample(LogSample* sample);

}  // namespace host_sim
