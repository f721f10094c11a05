#include "host_sim/scenario/walking_metrics.hpp"

#include <cmath>

#include "firmware/walking_stage.hpp"

namespace host_sim {

void fill_walking_sample(LogSample* sample) {
  const control::WalkingOutput& w = fw::walking_output();
  sample->walk_mode = static_cast<int>(w.mode);
  sample->walk_domain = static_cast<int>(w.domain);
  sample->walk_stance = w.stance;
  sample->walk_phase = w.phase;
  sample->walk_outputs = w.num_outputs;
  sample->walk_com_height_m = w.com_height_m;
  sample->walk_com_height_plan_m = w.com_height_plan_m;
  for (int i = 0; i < 9; ++i) {
    sample->walk_y[i] = w.y[i];
    sample->walk_y_desired[i] = w.y_desired[i];
    sample->walk_dy[i] = w.dy[i];
    sample->walk_dy_desired[i] = w.dy_desired[i];
  }
}

void walking_metrics_update(WalkingSummary* s, const PelvisTruth& truth, const fw::Estimate& estimate, bool run,
                            double tick_s) {
  const control::WalkingOutput& w = fw::walking_output();
  const control::WalkingState& st = fw::walking_state();
  if (st.steps > s->steps) s->steps = st.steps;
  if (run && estimate.valid) {
    double e2 = 0.0;
    for (int i = 0; i < 3; ++i) e2 += std::pow(estimate.v_WB_W_m_s[i] - truth.v_WB_W_m_s[i], 2);
    s->sum_vel_est2 += e2;
    ++s->n_est;
  }
  if (!run || w.mode != control::WalkMode::kStep) return;
  if (!s->started) {
    s->started = true;
    s->start_xy[0] = truth.p_WB_m[0];
    s->start_xy[1] = truth.p_WB_m[1];
  }
  s->last_xy[0] = truth.p_WB_m[0];
  s->last_xy[1] = truth.p_WB_m[1];
  s->step_time_s += tick_s;
  const double* q = truth.q_WB_wxyz;
  const double yaw = std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
  const double c = std::cos(yaw), sn = std::sin(yaw);
  const double vx = c * truth.v_WB_W_m_s[0] + sn * truth.v_WB_W_m_s[1];
  const double vy = -sn * truth.v_WB_W_m_s[0] + c * truth.v_WB_W_m_s[1];
  s->sum_speed_err2 += std::pow(vx - st.vx_cmd, 2) + std::pow(vy - st.vy_cmd, 2);
  s->sum_vx += vx;
  s->sum_vy += vy;
  ++s->n_step;
  s->sum_com2 += std::pow(w.com_height_m - w.com_height_plan_m, 2);
  if (w.domain == control::Domain::kSingleSupport) {
    s->sum_spring2 += std::pow(w.stance_shin_rad, 2);
    ++s->n_ss;
  }
}

void walking_metrics_finish(WalkingSummary* s) {
  s->distance_m = std::hypot(s->last_xy[0] - s->start_xy[0], s->last_xy[1] - s->start_xy[1]);
  s->speed_error_rms_mps = s->n_step ? std::sqrt(s->sum_speed_err2 / s->n_step) : 0.0;
  s->mean_forward_speed_mps = s->n_step ? s->sum_vx / s->n_step : 0.0;
  s->mean_lateral_speed_mps = s->n_step ? s->sum_vy / s->n_step : 0.0;
  s->com_height_rms_error_m = s->n_step ? std::sqrt(s->sum_com2 / s->n_step) : 0.0;
  s->spring_deflection_rms_error_rad = s->n_ss ? std::sqrt(s->sum_spring2 / s->n_ss) : 0.0;
  s->velocity_estimate_rms_mps = s->n_est ? std::sqrt(s->sum_vel_est2 / s->n_est) : 0.0;
}

}  // namespace host_sim
