#pragma once
// Plan versus execution of a stepping run (host-only; docs/walking.md, "Fidelity"): the simulator's
// truth in a run's log against the plan of the gait the controller ran, at the controller's logged
// domain, stance leg and phase.
//
// Steps. A step starts on the first logged row of a double support (the controller's walk_domain
// going 1 → 0, or the first DS row of stepping, walk_mode 2) and ends where the next one starts; only
// complete steps during which walk_mode stays 2 (stepping) exist. The first `skip_steps` steps after
// the step command are not counted: the first one holds its DS for the launch (0.8 s, the COM moved
// onto the first stance leg), and the following ones carry the launch's transient (motion
// transition, the regulator still without a completed step's velocity). Every number below is over
// the counted steps.
//
// Per logged row of a counted step (the log's 500 Hz; the plan sampled at plan_time_s(domain, phase),
// plan_sampler.hpp, the stance leg mirrored onto the table's left leg):
//   COM height error: true p̄_com − stance foot origin (z, deflected leg: true_<side>_com_bar_above_foot_m)
//     minus the plan's, on the plan's real (deflected) leg;
//   spring errors: the stance leg's true shin and heel spring deflection minus the plan's (0 for a
//     simple-model plan: it plans rigid springs).
// Pelvis height: the true p_WB z, averaged over the rows in double support and in single support as
// measured by contact (both feet's true contact flags, |GRF| > 1 N, against exactly one); the plan's
// are its own time averages over its DS and SS. Double-support time: per step, the time both feet are
// in true contact (sum over the counted steps / their number; any both-feet contact counts, planned
// or not); the plan's is its DS duration.
//
// Where the COM-height error comes from (if the log has walk_y2 and walk_yd2, the controller's
// actual and desired p̄_com − p_st z on the undeflected leg): error = truth − plan splits exactly into
//   tracking          y2 − yd2                           (the controller's output error),
//   desired vs plan   yd2 − B(s)                         (the motion transition's and regulator's
//                                                         offsets on top of the plan's Bézier B),
//   deflection        (truth − y2) − (plan − B(s))       (the real leg's shortening by the springs
//                                                         and the tarsus, beyond the planned one).
#include <string>
#include <vector>

#include "gaits/gait_table.hpp"
#include "host_sim/fidelity/log_table.hpp"

namespace host_sim {

constexpr int kFidelitySkipSteps = 4;

struct FidelityStep {
  int index = 0;            // 0 = the first step after the step command
  double t_start_s = 0.0;   // simulated time of its first DS row
  double duration_s = 0.0;
  double double_support_s = 0.0;  // both feet in true contact
  bool counted = false;
};

// One row of the comparison (counted or not), for the figures: stance-leg quantities in the stance
// frame, the right leg's joints for the limit cycles.
struct FidelityTraceRow {
  double time_s = 0.0;
  int step = -1;            // −1 outside a complete step
  bool counted = false;
  int domain = 0, stance = 0;
  double phase = 0.0, plan_t_s = 0.0;
  bool double_support = false;  // both feet in true contact
  double pelvis_z_m = 0.0, plan_pelvis_z_m = 0.0;
  double com_bar_above_stance_m = 0.0, plan_com_bar_above_stance_m = 0.0;
  double stance_shin_rad = 0.0, plan_stance_shin_rad = 0.0;
  double stance_heel_rad = 0.0, plan_stance_heel_rad = 0.0;
  double right_knee_rad = 0.0, right_knee_rate_rad_s = 0.0, plan_right_knee_rad = 0.0, plan_right_knee_rate_rad_s = 0.0;
  double right_hip_pitch_rad = 0.0, right_hip_pitch_rate_rad_s = 0.0, plan_right_hip_pitch_rad = 0.0,
         plan_right_hip_pitch_rate_rad_s = 0.0;
};

struct FidelityResult {
  int gait_model = -1;       // the log's gait_library column: 0 full, 1 simple
  int skip_steps = 0;
  int steps = 0;             // complete stepping steps
  int steps_counted = 0;
  double counted_from_s = 0.0, counted_to_s = 0.0;
  bool stepping_ended = false;  // walk_mode left 2 before the log ended (a fall latches damping)
  // Over the counted steps (NaN if none):
  double com_height_rms_error_m = 0.0;
  double com_height_mean_error_m = 0.0;       // signed, sim − plan (< 0: lower than planned)
  double stance_shin_rms_error_rad = 0.0;
  double stance_heel_rms_error_rad = 0.0;
  double spring_deflection_rms_error_rad = 0.0;  // both stance springs together
  double pelvis_height_ds_m = 0.0, pelvis_height_ss_m = 0.0;
  double plan_pelvis_height_ds_m = 0.0, plan_pelvis_height_ss_m = 0.0;
  double double_support_s = 0.0;
  double plan_double_support_s = 0.0;
  // The COM-height error's parts (header comment; NaN without walk_y2/walk_yd2): mean and RMS.
  double com_tracking_mean_m = 0.0, com_tracking_rms_m = 0.0;
  double com_desired_vs_plan_mean_m = 0.0, com_desired_vs_plan_rms_m = 0.0;
  double com_deflection_mean_m = 0.0, com_deflection_rms_m = 0.0;
  std::vector<FidelityStep> step_list;
  std::vector<FidelityTraceRow> trace;
};

// The comparison of `log` (a run of the gait library whose stepping-in-place plan is `plan`).
// False with a message if a needed column is missing or the plan cannot be sampled.
bool compute_fidelity(const LogTable& log, const gaits::GaitTable& plan, int skip_steps, FidelityResult* out,
                      std::string* error);

// The plan's own averages: pelvis z over DS and over SS (time averages, 1 ms samples of the node
// interpolation).
bool plan_pelvis_heights(const gaits::GaitTable& plan, double* ds_m, double* ss_m);

}  // namespace host_sim
