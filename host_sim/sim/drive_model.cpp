#include "host_sim/sim/drive_model.hpp"

#include <algorithm>
#include <cmath>

namespace host_sim {

DriveParams drive_params(cassie::LegSide side, int motor_in_leg) {
  const cassie::ActuatorParams& a = cassie::kLegActuators[motor_in_leg];
  cassie::SoftLimitBand band = cassie::kLeftSoftLimits[motor_in_leg];
  if (side == cassie::LegSide::kRight) {
    const double lo = cassie::mirror_joint_angle(side, a.joint, band.lo_rad);
    const double hi = cassie::mirror_joint_angle(side, a.joint, band.hi_rad);
    band.lo_rad = std::min(lo, hi);
    band.hi_rad = std::max(lo, hi);
  }
  return {a.gear, a.ctrl_limit_Nm, cassie::motor_no_load_speed_rad_s(a), a.agility_torque_limit_Nm, band};
}

double DriveModel::step(double command_joint_Nm, double joint_angle_rad, double joint_rate_rad_s,
                        bool safe_torque_off) {
  double core_Nm = std::isfinite(command_joint_Nm) ? command_joint_Nm : 0.0;
  if (joint_angle_rad < p_.soft_limit.lo_rad) {
    core_Nm += p_.soft_limit.stiffness_Nm_per_rad * (p_.soft_limit.lo_rad - joint_angle_rad);
  } else if (joint_angle_rad > p_.soft_limit.hi_rad) {
    core_Nm -= p_.soft_limit.stiffness_Nm_per_rad * (joint_angle_rad - p_.soft_limit.hi_rad);
  }
  core_Nm = std::clamp(core_Nm, -p_.core_torque_limit_Nm, p_.core_torque_limit_Nm);
  if (safe_torque_off) core_Nm = 0.0;

  const double motor_speed = std::fabs(p_.gear * joint_rate_rad_s);
  const double limit = std::clamp(
      2.0 * p_.motor_torque_limit_Nm * (1.0 - motor_speed / p_.motor_no_load_speed_rad_s), 0.0,
      p_.motor_torque_limit_Nm);
  const double motor_Nm = std::clamp(core_Nm / p_.gear, -limit, limit);

  if (delay_steps_ == 0) {
    applied_motor_Nm_ = motor_Nm;
  } else {
    applied_motor_Nm_ = delay_[head_];  // pushed delay_steps_ steps ago
    delay_[head_] = motor_Nm;
    head_ = (head_ + 1) % delay_steps_;
  }
  return applied_motor_Nm_;
}

}  // namespace host_sim
