#include "firmware/walking_stage.hpp"

namespace fw {

namespace {

dynamics::CassieFullModel g_model;
dynamics::CassieConstraintGeometry g_geometry;
control::WalkingConfig g_config;
control::WalkingState g_state;
control::WalkingOutput g_output;
bool g_was_run = false;

control::WalkRequest request_from_radio(const hal::RadioSample& radio) {
  if (!radio.signal_good) return control::WalkRequest::kStand;
  const double sb = radio.channel[kRadioSB];
  if (sb < -0.5) return control::WalkRequest::kDamp;
  if (sb > 0.5) return control::WalkRequest::kStep;
  return control::WalkRequest::kStand;
}

}  // namespace

void walking_stage_init() {
  (void)dynamics::make_cassie_full_model(g_model);
  g_geometry = dynamics::make_cassie_constraint_geometry();
  g_config = control::make_walking_config();
  g_config.model = &g_model;
  g_config.geometry = &g_geometry;
  control::walking_reset(g_state);
  g_output = control::WalkingOutput{};
  g_was_run = false;
}

void walking_stage_run(bool run, const hal::SensorFrame& frame, const Estimate& estimate,
                       double (&request_Nm)[hal::kNumDrives]) {
  if (!run) {
    if (g_was_run) control::walking_reset(g_state);
    g_was_run = false;
    for (double& t : request_Nm) t = 0.0;
    return;
  }
  g_was_run = true;
  control::WalkingInput in;
  for (int i = 0; i < 4; ++i) in.q_WB_wxyz[i] = frame.imu.q_WI_wxyz[i];
  for (int i = 0; i < 3; ++i) in.w_WB_B_rad_s[i] = frame.imu.w_WI_I_rad_s[i];
  for (int i = 0; i < hal::kNumDrives; ++i) {
    in.motor_q_rad[i] = frame.drive[i].position_rad;
    in.motor_qd_rad_s[i] = frame.drive[i].velocity_rad_s;
  }
  for (int leg = 0; leg < 2; ++leg) {
    in.shin_rad[leg] = frame.joint[3 * leg + 0].position_rad;
    in.tarsus_rad[leg] = frame.joint[3 * leg + 1].position_rad;
    in.shin_rad_s[leg] = frame.joint[3 * leg + 0].velocity_rad_s;
    in.tarsus_rad_s[leg] = frame.joint[3 * leg + 1].velocity_rad_s;
  }
  in.contact[0] = estimate.contact[0];
  in.contact[1] = estimate.contact[1];
  in.estimate_valid = estimate.valid;
  in.v_H_m_s[0] = estimate.v_WB_H_m_s[0];
  in.v_H_m_s[1] = estimate.v_WB_H_m_s[1];
  in.request = request_from_radio(frame.radio);
  const bool radio = frame.radio.signal_good;
  in.vx_command_mps = radio ? frame.radio.channel[kRadioLV] * g_config.vx_max_mps : 0.0;
  in.vy_command_mps = radio ? frame.radio.channel[kRadioLH] * g_config.vy_max_mps : 0.0;
  control::walking_step(g_config, in, g_state, g_output);
  for (int i = 0; i < hal::kNumDrives; ++i) request_Nm[i] = g_output.torque_Nm[i];
}

const control::WalkingState& walking_state() { return g_state; }
const control::WalkingOutput& walking_output() { return g_output; }
const control::WalkingConfig& walking_config() { return g_config; }

}  // namespace fw
