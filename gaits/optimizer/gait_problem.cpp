// GaitSettings (host-only); the GaitProblem template is in gait_problem_impl.hpp.
#include "gaits/optimizer/gait_problem.hpp"

#include <cstdio>
#include <cstring>

namespace gaits::opt {

GaitSettings default_gait_settings(CassieModelKind kind) {
  GaitSettings s;
  if (kind == CassieModelKind::kFull) {
    s.ds_intervals = 32;
    s.ss_intervals = 20;
    s.swing_spring_max_accel_radps2 = 5.0;
  } else {
    s.base_rate_weight = 0.1;  // GaitSettings::base_rate_weight: why the simple model's gaits need it
  }
  return s;
}

std::string GaitSettings::hash() const {
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "%.17g %d %d %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g "
                "%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g",
                vx_mps, ds_intervals, ss_intervals, ss_duration_s, ds_duration_lo_s, ds_duration_hi_s, friction_mu,
                torsion_arm_m, min_clearance_mid_m, min_clearance_quarter_m, max_swing_height_m, swing_height_node_margin_m, step_width_lo_m,
                step_width_hi_m, pelvis_z_lo_m, pelvis_z_hi_m, roll_max_rad, pitch_lo_rad, pitch_hi_rad, yaw_max_rad,
                hip_yaw_max_rad, swing_yaw_max_rad, kp, kd, torque_weight, max_base_speed_mps, max_base_rate_radps,
                max_passive_rate_radps, max_acceleration);
  if (lift_unload_N != 0.0 || lift_friction_mu != friction_mu) {  // appended so older hashes stay valid
    const size_t used = std::strlen(buf);
    std::snprintf(buf + used, sizeof buf - used, " %.17g %.17g", lift_unload_N, lift_friction_mu);
  }
  {
    const size_t used = std::strlen(buf);
    std::snprintf(buf + used, sizeof buf - used, " swing pitch %.17g tube %.17g %.17g", swing_pitch_max_rad, output_tube,
                  output_rate_tube);
  }
  if (swing_spring_max_accel_radps2 != 0.0) {  // appended so older hashes stay valid
    const size_t used = std::strlen(buf);
    std::snprintf(buf + used, sizeof buf - used, " swing spring accel %.17g", swing_spring_max_accel_radps2);
  }
  if (base_rate_weight != 0.0) {  // appended so older hashes stay valid
    const size_t used = std::strlen(buf);
    std::snprintf(buf + used, sizeof buf - used, " base rate weight %.17g", base_rate_weight);
  }
  {
    const size_t used = std::strlen(buf);
    std::snprintf(buf + used, sizeof buf - used, " touchdown %d %.17g %.17g %.17g %.17g %.17g %.17g envelope %d damping %d landing tube %.17g",
                  touchdown_bounds ? 1 : 0, touchdown_node_margin_mps, touchdown_vxy_max_mps, touchdown_vz_lo_mps, touchdown_vz_hi_mps,
                  touchdown_mean_rate_lo_mps, touchdown_mean_rate_hi_mps, torque_speed_envelope ? 1 : 0,
                  joint_damping ? 1 : 0, output_tube_landing_scale);
  }
  if (vy_mps != 0.0) {  // appended so the one-step (v_y = 0) hashes stay valid
    const size_t used = std::strlen(buf);
    std::snprintf(buf + used, sizeof buf - used, " vy %.17g lateral placement", vy_mps);
  }
  if (lift_zmp_scale != 1.0) {  // appended so older hashes stay valid
    const size_t used = std::strlen(buf);
    std::snprintf(buf + used, sizeof buf - used, " lift zmp %.17g", lift_zmp_scale);
  }
  if (impact_friction) {  // appended so older hashes stay valid
    const size_t used = std::strlen(buf);
    std::snprintf(buf + used, sizeof buf - used, " impact friction");
  }
  unsigned long long h = 1469598103934665603ull;
  for (const char* p = buf; *p != '\0'; ++p) {
    h ^= static_cast<unsigned char>(*p);
    h *= 1099511628211ull;
  }
  char out[32];
  std::snprintf(out, sizeof out, "%016llx", h);
  return out;
}

}  // namespace gaits::opt
