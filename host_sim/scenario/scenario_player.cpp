#include "host_sim/scenario/scenario_player.hpp"

#include <algorithm>
#include <limits>

namespace host_sim {

namespace {

constexpr double kTimeTolerance_s = 1e-9;

cassie_udp::ElmoOut& drive(cassie_udp::CassieOut& out, int index) {
  cassie_udp::LegOut& leg = index < 5 ? out.left_leg : out.right_leg;
  cassie_udp::ElmoOut* drives[5] = {&leg.hip_roll_drive, &leg.hip_yaw_drive, &leg.hip_pitch_drive, &leg.knee_drive,
                                    &leg.foot_drive};
  return *drives[index % 5];
}

cassie_udp::JointOut& joint(cassie_udp::CassieOut& out, int index) {
  cassie_udp::LegOut& leg = index < 3 ? out.left_leg : out.right_leg;
  cassie_udp::JointOut* joints[3] = {&leg.shin_joint, &leg.tarsus_joint, &leg.foot_joint};
  return *joints[index % 3];
}

double& field_value(cassie_udp::CassieOut& out, SensorField field, int index) {
  cassie_udp::VectorNavOut& vn = out.pelvis.vector_nav;
  switch (field) {
    case SensorField::kGyro: return vn.angular_velocity[index];
    case SensorField::kAccel: return vn.linear_acceleration[index];
    case SensorField::kOrientation: return vn.orientation[index];
    case SensorField::kDrivePosition: return drive(out, index).position;
    case SensorField::kDriveVelocity: return drive(out, index).velocity;
    case SensorField::kDriveTorque: return drive(out, index).torque;
    case SensorField::kJointPosition: return joint(out, index).position;
    case SensorField::kJointVelocity: return joint(out, index).velocity;
  }
  return vn.angular_velocity[0];
}

}  // namespace

void apply_sensor_fault(const SensorFault& f, cassie_udp::CassieOut& out) {
  switch (f.kind) {
    case FaultKind::kNan:
      field_value(out, f.field, f.index) = std::numeric_limits<double>::quiet_NaN();
      break;
    case FaultKind::kImuInvalid:
      out.pelvis.vector_nav.data_good = false;
      break;
    case FaultKind::kEncoderJump:
      field_value(out, f.field, f.index) += f.offset_rad;
      break;
    case FaultKind::kFrozen:
    case FaultKind::kLost:
      break;  // handled by the player (they need the frame history / the backend)
  }
}

ScenarioPlayer::ScenarioPlayer(const Scenario& scenario)
    : scenario_(scenario), pushes_(scenario.pushes), radio_events_(scenario.radio_events) {
  std::stable_sort(pushes_.begin(), pushes_.end(), [](const Push& a, const Push& b) { return a.time_s < b.time_s; });
  std::stable_sort(radio_events_.begin(), radio_events_.end(),
                   [](const RadioEvent& a, const RadioEvent& b) { return a.time_s < b.time_s; });
  radio_[8] = 1.0;  // SA released: what CassieSim reports after reset
}

StepEffects ScenarioPlayer::on_step(CassieSim& sim, cassie_udp::CassieOut& out) {
  const double t = sim.time_s();
  StepEffects effects;
  while (next_push_ < pushes_.size() && pushes_[next_push_].time_s <= t + kTimeTolerance_s) {
    sim.push(pushes_[next_push_].force_W_N, pushes_[next_push_].duration_s);
    ++next_push_;
  }
  bool radio_changed = false;
  while (next_radio_ < radio_events_.size() && radio_events_[next_radio_].time_s <= t + kTimeTolerance_s) {
    radio_[radio_events_[next_radio_].channel] = radio_events_[next_radio_].value;
    radio_changed = true;
    ++next_radio_;
  }
  if (radio_changed) {
    sim.set_radio(radio_);
    for (int i = 0; i < 16; ++i) out.pelvis.radio.channel[i] = radio_[i];
  }

  const cassie_udp::CassieOut clean = out;
  bool frozen_now = false;
  for (size_t k = 0; k < scenario_.faults.size(); ++k) {
    const SensorFault& f = scenario_.faults[k];
    const bool active = t + kTimeTolerance_s >= f.start_s && t + kTimeTolerance_s < f.start_s + f.duration_s;
    if (!active) continue;
    if (k < 32) effects.active_faults |= 1u << k;
    if (f.kind == FaultKind::kLost) effects.drop_frame = true;
    if (f.kind == FaultKind::kFrozen) frozen_now = true;
  }
  if (frozen_now) {
    if (!frozen_) frozen_out_ = have_previous_ ? previous_out_ : clean;
    out = frozen_out_;
  }
  frozen_ = frozen_now;
  for (size_t k = 0; k < scenario_.faults.size() && k < 32; ++k) {
    if (effects.active_faults & (1u << k)) apply_sensor_fault(scenario_.faults[k], out);
  }
  previous_out_ = clean;
  have_previous_ = true;
  return effects;
}

}  // namespace host_sim
