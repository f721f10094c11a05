#pragma once
// One Cassie drive as the Agility simulator models it (protocol facts §6-7), from the user's
// joint-side torque command to the torque the joint feels:
//   1. Agility core: soft joint limits add a restoring torque outside their band; the sum is
//      clamped to ±torqueLimit; safe torque off (e-stop) forces zero;
//   2. motor: τ_lim = clamp(2 τ_max (1 − |ω_motor| / ω_no_load), 0, τ_max) on the motor side;
//   3. a 6-sample (3 ms) delay line; what leaves it is applied and reported as measured torque.
//      Its length is a parameter (simulator mismatch: other simulators and the robot differ).
#include "algorithms/cassie/cassie_parameters.hpp"
#include "algorithms/cassie/cassie_sensing.hpp"

namespace host_sim {

// Longest actuation delay a simulator option may ask for: 20 steps = 10 ms.
constexpr int kMaxActuationDelaySteps = 20;

struct DriveParams {
  double gear;
  double motor_torque_limit_Nm;   // motor side (ctrlrange)
  double motor_no_load_speed_rad_s;
  double core_torque_limit_Nm;    // joint side (Agility torqueLimit)
  cassie::SoftLimitBand soft_limit;
};

DriveParams drive_params(cassie::LegSide side, int motor_in_leg);

class DriveModel {
 public:
  DriveModel() = default;
  // delay_steps in [0, kMaxActuationDelaySteps] (clamped): 0 applies the command at once.
  explicit DriveModel(const DriveParams& params, int delay_steps = cassie::kMotorTorqueDelaySamples)
      : p_(params), delay_steps_(delay_steps < 0 ? 0 : delay_steps > kMaxActuationDelaySteps ? kMaxActuationDelaySteps
                                                                                             : delay_steps) {}
  // One 2 kHz step. Returns the motor-side torque to apply now (MuJoCo ctrl).
  double step(double command_joint_Nm, double joint_angle_rad, double joint_rate_rad_s, bool safe_torque_off);
  double measured_joint_torque_Nm() const { return applied_motor_Nm_ * p_.gear; }
  const DriveParams& params() const { return p_; }
  int delay_steps() const { return delay_steps_; }

 private:
  DriveParams p_{};
  int delay_steps_ = cassie::kMotorTorqueDelaySamples;
  double delay_[kMaxActuationDelaySteps] = {};
  int head_ = 0;
  double applied_motor_Nm_ = 0.0;
};

}  // namespace host_sim
