#include "algorithms/control/walking_controller.hpp"

#include <cmath>

namespace control {

namespace {

using Vec3 = Eigen::Vector3d;
using Vec5 = Eigen::Matrix<double, kMotorsPerLeg, 1>;
using FullQ = Eigen::Matrix<double, cassie::kFullNq, 1>;
using FullV = Eigen::Matrix<double, cassie::kFullNv, 1>;
constexpr CassieModelKind kFull = CassieModelKind::kFull;
constexpr int kBodies = CassieModelTraits<kFull>::kBodies;

double clamp(double x, double lo, double hi) { return x < lo ? lo : (x > hi ? hi : x); }
bool finite(double x) { return std::isfinite(x); }

// Cubic Hermite weights of the motion transition (paper III-B, after Powell & Ames): an offset δ0
// with rate δ̇0 at τ = 0 fades to zero value and rate at τ = 1 (τ = t / T_tr), so desired outputs
// and their rates are continuous at every switch and the plan is reached exactly after T_tr.
void hermite_fade(double t, double T, double* h0, double* h1, double* dh0, double* dh1) {
  if (t >= T || T <= 0.0) {
    *h0 = *h1 = *dh0 = *dh1 = 0.0;
    return;
  }
  const double tau = t < 0.0 ? 0.0 : t / T;
  const double tau2 = tau * tau, tau3 = tau2 * tau;
  *h0 = 1.0 - 3.0 * tau2 + 2.0 * tau3;
  *h1 = T * (tau - 2.0 * tau2 + tau3);
  *dh0 = (-6.0 * tau + 6.0 * tau2) / T;
  *dh1 = 1.0 - 4.0 * tau + 3.0 * tau2;
}

// Smooth step 0 → 1 over [0, 1] (3τ² − 2τ³) and its derivative in τ.
void smoothstep(double tau, double* s, double* ds) {
  if (tau >= 1.0) {
    *s = 1.0;
    *ds = 0.0;
    return;
  }
  if (tau <= 0.0) tau = 0.0;
  *s = tau * tau * (3.0 - 2.0 * tau);
  *ds = 6.0 * tau * (1.0 - tau);
}

// Quaternion (w x y z) of R = Ry(pitch) Rx(roll): the heading frame's view of the pelvis.
void quaternion_roll_pitch(double roll, double pitch, double* quat) {
  const double cr = std::cos(0.5 * roll), sr = std::sin(0.5 * roll);
  const double cp = std::cos(0.5 * pitch), sp = std::sin(0.5 * pitch);
  quat[0] = cr * cp;
  quat[1] = sr * cp;
  quat[2] = cr * sp;
  quat[3] = -sr * sp;
}

constexpr bool mirror_negates(int motor_in_leg) { return motor_in_leg == 0 || motor_in_leg == 1; }

void make_view(const WalkingInput& in, int stance, StanceView& view) {
  const double w = in.q_WB_wxyz[0], x = in.q_WB_wxyz[1], y = in.q_WB_wxyz[2], z = in.q_WB_wxyz[3];
  Eigen::Quaterniond qn(w, x, y, z);
  const double n = qn.norm();
  if (!(n > 1e-6) || !finite(n)) qn = Eigen::Quaterniond::Identity();
  else qn.coeffs() /= n;
  double yaw = 0.0;
  euler_zyx(qn.toRotationMatrix(), &view.roll, &view.pitch, &yaw);
  for (int i = 0; i < 3; ++i) view.w_B[i] = in.w_WB_B_rad_s[i];
  for (int i = 0; i < kNumMotors; ++i) {
    view.q_m[i] = in.motor_q_rad[i];
    view.qd_m[i] = in.motor_qd_rad_s[i];
  }
  for (int leg = 0; leg < 2; ++leg) {
    const int src = stance == 1 ? 1 - leg : leg;  // shin and tarsus keep their sign in the mirror
    view.shin[leg] = finite(in.shin_rad[src]) ? in.shin_rad[src] : 0.0;
    view.tarsus[leg] = finite(in.tarsus_rad[src]) ? in.tarsus_rad[src] : 0.0;
    view.shin_d[leg] = finite(in.shin_rad_s[src]) ? in.shin_rad_s[src] : 0.0;
    view.tarsus_d[leg] = finite(in.tarsus_rad_s[src]) ? in.tarsus_rad_s[src] : 0.0;
  }
  if (stance == 1) {
    view.roll = -view.roll;
    view.w_B[0] = -view.w_B[0];
    view.w_B[2] = -view.w_B[2];
    for (int m = 0; m < kMotorsPerLeg; ++m) {
      const double s = mirror_negates(m) ? -1.0 : 1.0;
      const double ql = in.motor_q_rad[m], qr = in.motor_q_rad[kMotorsPerLeg + m];
      const double dl = in.motor_qd_rad_s[m], dr = in.motor_qd_rad_s[kMotorsPerLeg + m];
      view.q_m[m] = s * qr;
      view.q_m[kMotorsPerLeg + m] = s * ql;
      view.qd_m[m] = s * dr;
      view.qd_m[kMotorsPerLeg + m] = s * dl;
    }
  }
}

// Torques from the stance frame back to the drives (the mirror is an involution).
void unmirror_torques(const double* u_view, int stance, double* u) {
  for (int i = 0; i < kNumMotors; ++i) u[i] = u_view[i];
  if (stance != 1) return;
  for (int m = 0; m < kMotorsPerLeg; ++m) {
    const double s = mirror_negates(m) ? -1.0 : 1.0;
    u[m] = s * u_view[kMotorsPerLeg + m];
    u[kMotorsPerLeg + m] = s * u_view[m];
  }
}

void measure(const WalkingConfig& config, const StanceView& view, StanceMeasurement& m) {
  const dynamics::CassieFullModel& model = *config.model;
  const dynamics::CassieConstraintGeometry& geometry = *config.geometry;
  FullQ q = FullQ::Zero();
  FullV v = FullV::Zero();
  double quat[4];
  quaternion_roll_pitch(view.roll, view.pitch, quat);
  for (int i = 0; i < 4; ++i) q(3 + i) = quat[i];
  for (int i = 0; i < 3; ++i) v(3 + i) = view.w_B[i];
  for (int side = 0; side < 2; ++side) {
    for (int k = 0; k < kMotorsPerLeg; ++k) {
      const int iv = leg_v_index<kFull>(side, kMotorJoint[k]);
      q(iv + 1) = view.q_m[side * kMotorsPerLeg + k];
      v(iv) = view.qd_m[side * kMotorsPerLeg + k];
    }
  }
  undeflect_legs<double, kFull>(geometry, q, v, static_cast<FullV*>(nullptr));
  dynamics::TreeKinematics<double, kBodies> kin;
  m.ok = dynamics::compute_poses(model, q, kin) == dynamics::KinematicsStatus::kOk;
  if (!m.ok) return;
  // Velocities of the bodies read below, the pelvis and the feet (no accelerations: the outputs'
  // rates and the sole pitch rate); the other bodies' kin.v are not set.
  for (const int b : {0, foot_body<kFull>(0), foot_body<kFull>(1)}) kin.v[b] = dynamics::body_velocity(model, kin, b, v);
  double rates[3];
  euler_zyx_rates(view.roll, view.pitch, view.w_B, rates);
  const double rp[2] = {view.roll, view.pitch};
  const double rp_d[2] = {rates[0], rates[1]};
  m.rp_rate[0] = rates[0];
  m.rp_rate[1] = rates[1];
  // No accelerations (a = null): rp_dd and ydd are not read or written.
  const double rp_dd[2] = {0.0, 0.0};
  double unused[kMaxOutputs];
  gait_outputs_from_kinematics<double, kFull, false>(model, geometry, kin, q, v, nullptr, rp, rp_d, rp_dd, m.y_ds,
                                                     m.yd_ds, unused);
  gait_outputs_from_kinematics<double, kFull, true>(model, geometry, kin, q, v, nullptr, rp, rp_d, rp_dd, m.y_ss,
                                                    m.yd_ss, unused);
  leg_motor_jacobians<kFull>(model, geometry, kin, m.J);
  const Vec3 com = kin.p_WB[0] + kin.R_WB[0] * Vec3(0.0, 0.0, kAverageComOffsetZ_m);
  double mass = 0.0;
  Vec3 moment = Vec3::Zero();
  for (int b = 0; b < model.num_bodies && b < kBodies; ++b) {
    const dynamics::SpatialInertia<double>& I = model.bodies[b].inertia;
    mass += I.mass_kg;
    moment += I.mass_kg * kin.p_WB[b] + kin.R_WB[b] * I.h;
  }
  m.com_offset = mass > 0.0 ? Vec3(moment / mass - com) : Vec3::Zero();
  for (int side = 0; side < 2; ++side) {
    const int fb = foot_body<kFull>(side);
    m.r_foot[side] = kin.p_WB[fb] - com;
    m.sole_axis[side] = kin.R_WB[fb] * geometry.sole_axis_foot[side];
    // The real sole pitch: the undeflected leg's plus what the shin spring and the tarsus's own
    // deflection (measured tarsus − rigid c − θ_k) turn the foot by (their axes are parallel).
    const int ik = leg_v_index<kFull>(side, cassie::kKnee);
    const double deflection = view.shin[side] + view.tarsus[side] - (geometry.knee_plus_tarsus_rad[side] - q(ik + 1));
    const double deflection_rate = view.shin_d[side] + view.tarsus_d[side] + v(ik);
    m.deflection_foot[side] = m.J.foot_per_tarsus[side] * (deflection - view.shin[side]) + m.J.foot_per_shin[side] * view.shin[side];
    m.deflection_foot_rate[side] = m.J.foot_per_tarsus[side] * (deflection_rate - view.shin_d[side]) +
                                   m.J.foot_per_shin[side] * view.shin_d[side];
    m.sole_pitch[side] = m.sole_axis[side](2) + m.J.pitch_per_tarsus[side] * deflection;
    m.sole_pitch_rate[side] = dynamics::angular_velocity_W(kin, fb).cross(m.sole_axis[side])(2);  // collocated
    m.toe_axis_y[side] = (kin.R_WB[fb] * model.bodies[fb].axis)(1);
  }
}

// The four hip and knee torques of one leg: A u = t with A = [∂p_foot/∂θ (3 rows); ∂θ_hy/∂θ] over
// hip roll, hip yaw, hip pitch, knee. False (u zero) if A is (near) singular (straight knee) or the
// result is not finite.
}  // namespace

bool measure_stance(const WalkingConfig& config, const WalkingInput& in, int stance, StanceMeasurement& m) {
  StanceView view;
  make_view(in, stance, view);
  measure(config, view, m);
  return m.ok;
}

namespace {

bool solve_leg(const LegMotorJacobians& J, int side, const Eigen::Vector4d& t, Eigen::Vector4d& u) {
  return solve_hip_knee(J.J_foot[side], t, u);  // gait_outputs.hpp
}

// Divides by the foot motor's own sole-pitch gain ∂d_z/∂θ_foot, floored away from zero.
double per_toe_gain(double v, double J_toe) {
  const double floor = 0.2;
  if (std::fabs(J_toe) < floor) J_toe = J_toe < 0.0 ? -floor : floor;
  return v / J_toe;
}

constexpr int kLateralComOutput = 1;       // p̄_com − p_st (y), both domains
constexpr int kSwingHeightOutput = 6;      // p̄_com − p_sw (z) of the SS outputs
constexpr double kSwingOvershoot_m = 0.05;  // how far past its planned landing the sole descends

// The Bézier desired outputs of the current domain and their time derivatives.
void plan_outputs(const gaits::GaitLibraryEntry& g, Domain domain, double t_in_domain, double* yd, double* dyd,
                  double* phase) {
  const bool ss = domain == Domain::kSingleSupport;
  const double T = ss ? g.ss_duration_s : g.ds_duration_s;
  const double s = T > 0.0 ? t_in_domain / T : 1.0;
  *phase = s;
  const int n = ss ? gaits::kSsOutputs : gaits::kDsOutputs;
  for (int i = 0; i < n; ++i) {
    const double* a = ss ? g.alpha_ss[i] : g.alpha_ds[i];
    if (s < 0.0 && T > 0.0) {
      // Before the domain's start (the launch): the lateral sway extrapolated at its initial rate,
      // the other outputs held at their start (a full-model DS rises at ~0.6 m/s: extrapolated
      // over the launch, its height target dipped 8 cm and the first step was a hop).
      const double rate = i == kLateralComOutput ? gaits::bezier_d1(a, 0.0) / T : 0.0;
      yd[i] = gaits::bezier_value(a, 0.0) + rate * t_in_domain;
      dyd[i] = rate;
    } else if (ss && i == kSwingHeightOutput && s > 1.0 && T > 0.0) {
      // Past the plan's end without a touchdown (the ground is lower, or the COM higher, than
      // planned): the swing sole keeps descending at the plan's touchdown rate, up to
      // kSwingOvershoot_m, so that the step ends on the ground and not on the timeout.
      const double rate = gaits::bezier_d1(a, 1.0) / T;
      const double descent = rate > 0.0 ? rate : 0.0;
      const double extra = descent * (t_in_domain - T);
      yd[i] = gaits::bezier_value(a, 1.0) + (extra < kSwingOvershoot_m ? extra : kSwingOvershoot_m);
      dyd[i] = extra < kSwingOvershoot_m ? descent : 0.0;
    } else {
      yd[i] = gaits::bezier_value(a, s);
      dyd[i] = (s >= 0.0 && s <= 1.0 && T > 0.0) ? gaits::bezier_d1(a, s) / T : 0.0;
    }
  }
}

// Gait of the step that starts now on `stance` (stance frame: a right stance looks up −v_y).
void select_gait(const WalkingConfig& config, WalkingState& state) {
  const double vy = state.stance == 1 ? -state.vy_cmd : state.vy_cmd;
  const gaits::GaitInterpolationStatus st = gaits::interpolate_gait(*config.library, state.vx_cmd, vy, state.gait);
  if (st == gaits::GaitInterpolationStatus::kInvalidLibrary) {
    // Keep the previous gait (a valid library is a build-time fact; this is the defined response).
  }
}

// Starts a motion transition at time t: offsets so that B(s) + offset matches (y0, dy0) now.
void start_transition(WalkingState& state, const WalkingConfig& config, int n, const double* y0, const double* dy0) {
  double yd[kMaxOutputs], dyd[kMaxOutputs], phase;
  plan_outputs(state.gait, state.domain, -state.launch_s, yd, dyd, &phase);
  for (int i = 0; i < n; ++i) {
    state.offset[i] = y0[i] - yd[i];
    state.offset_rate[i] = dy0[i] - dyd[i];
  }
  for (int i = n; i < kMaxOutputs; ++i) state.offset[i] = state.offset_rate[i] = 0.0;
  state.t_transition_s = state.t_s;
  (void)config;
}

// Standing's height and pelvis pitch: the library's (0, 0) gait's mid-DS values (or the configured
// height, and level), looked up once here rather than every tick.
void stand_targets(const WalkingConfig& config, WalkingState& state) {
  gaits::GaitLibraryEntry g;
  const bool valid =
      gaits::interpolate_gait(*config.library, 0.0, 0.0, g) != gaits::GaitInterpolationStatus::kInvalidLibrary;
  state.stand_height_m = config.stand_com_height_m > 0.0 ? config.stand_com_height_m
                         : valid                         ? gaits::bezier_value(g.alpha_ds[2], 0.5)
                                                         : 0.8;
  state.stand_pitch_rad = valid && config.stand_use_gait_pitch ? gaits::bezier_value(g.alpha_ds[5], 0.5) : 0.0;
}

void enter_stand(const WalkingConfig& config, WalkingState& state, const StanceMeasurement& m, bool keep_rates) {
  stand_targets(config, state);
  state.mode = WalkMode::kStand;
  state.domain = Domain::kDoubleSupport;
  state.stance = 0;
  state.t_mode_s = state.t_s;
  for (int i = 0; i < gaits::kDsOutputs; ++i) {
    state.stand_start[i] = m.y_ds[i];
    state.stand_start_rate[i] = keep_rates ? m.yd_ds[i] : 0.0;
  }
  // Frozen at entry: the offset moves with the legs, and a target that followed it would follow
  // the error (a slow positive feedback measured in the lateral sway).
  state.stand_com_offset[0] = m.com_offset(0);
  state.stand_com_offset[1] = m.com_offset(1);
}

// Stop conditions. Standing is double support on two line feet: with the feet one behind the other
// (a walking stride) or crossed there is no lateral base, and the pelvis rolls over (measured: a stop
// at 0.2 m/s with the feet 3 cm apart laterally fell sideways within a second). So the stop waits for
// a slow step, makes the next one land wide, and stands only if the feet are then side by side.
bool slow_enough_to_stop(const WalkingConfig& config, const WalkingState& state) {
  return std::fabs(state.vx_cmd) < 0.02 && std::fabs(state.vy_cmd) < 0.02 && state.num_step_velocities > 0 &&
         std::hypot(state.v_prev[0], state.v_prev[1]) < config.stop_max_speed_mps;
}

bool feet_can_stand(const WalkingConfig& config, const StanceMeasurement& m) {
  const Vec3 other_from_stance = m.r_foot[1] - m.r_foot[0];  // stance frame: the other foot at −y
  const double width = -other_from_stance(1);
  return std::fabs(other_from_stance(0)) < config.stop_max_stagger_m && width > config.stop_min_width_m &&
         width < config.stop_max_width_m;
}


}  // namespace

// Foot-placement gains per gait model. Both are measured (8–16 seeds × in place, 0.3 m/s forward,
// 0.1 m/s lateral, 12 s; docs/walking.md), and the compliant model's agree with the linear inverted
// pendulum: for the capture offset k (e + T_c ė) evaluated at touchdown with T = 0.4 s, T_c = 0.28 s
// the step-to-step map's spectral radius is 0.77 at k = 0.5, 0.94 at 0.6 and above one from k ≈ 0.63
// (and a one-step-delayed regulator K̃_p only adds to it), so k = 0.6 and a small K̃_p. The compliant
// model's library is its stepping gait alone today: a command beyond it is given to the capture
// reference at half weight (the regulator supplies the rest). The rigid model's plan is followed by
// a stance leg that makes up its springs' compression; its lateral capture needs twice the gain
// (1.2; at 0.6 it fell in 7 of 8 runs in place), and the command stays the library's alone.
void set_gait_model_gains(WalkingConfig& c) {
  const bool compliant = c.library != nullptr && c.library->model == gaits::GaitModel::kFull;
  c.capture_gain[0] = 0.6;
  c.capture_gain[1] = compliant ? 0.6 : 1.2;
  c.reg_kp[0] = compliant ? 0.1 : 0.2;
  c.reg_kp[1] = 0.3;
  c.capture_command_beyond_library = compliant ? 0.5 : 0.0;
}

WalkingConfig make_walking_config(const gaits::GaitLibrary* library) {
  WalkingConfig c;
  c.library = library;
  set_gait_model_gains(c);
  for (int i = 0; i < kNumMotors; ++i) {
    c.torque_limit_Nm[i] = cassie::joint_torque_limit_Nm(cassie::kLegActuators[i % kMotorsPerLeg]);
  }
  for (int k = 0; k < kMotorsPerLeg; ++k) {
    c.damping_Nms_rad[k] = cassie::kLeftLeg[cassie::kJointBody[kMotorJoint[k]]].damping_Nms_per_rad;
  }
  return c;
}

void walking_reset(WalkingState& state) { state = WalkingState{}; }

void walking_step(const WalkingConfig& config, const WalkingInput& in, WalkingState& state, WalkingOutput& out) {
  out = WalkingOutput{};
  state.t_s += config.tick_s;
  // Command: clamped stick, rate limited (the joystick rate limit of the facts).
  {
    const bool stopping = state.mode == WalkMode::kStep && in.request == WalkRequest::kStand;
    const double vx_target = stopping ? 0.0 : finite(in.vx_command_mps) ? clamp(in.vx_command_mps, -config.vx_max_mps, config.vx_max_mps) : 0.0;
    const double vy_target = stopping ? 0.0 : finite(in.vy_command_mps) ? clamp(in.vy_command_mps, -config.vy_max_mps, config.vy_max_mps) : 0.0;
    const double dv = config.command_rate_mps2 * config.tick_s;
    state.vx_cmd += clamp(vx_target - state.vx_cmd, -dv, dv);
    state.vy_cmd += clamp(vy_target - state.vy_cmd, -dv, dv);
  }

  // A fall (pelvis tilted beyond fall_tilt_rad) latches damping until the operator's null request
  // (SB −1) clears it: a fallen robot must not keep stepping on the ground.
  {
    const double w = in.q_WB_wxyz[0], x = in.q_WB_wxyz[1], yq = in.q_WB_wxyz[2], z = in.q_WB_wxyz[3];
    const double up_z = 1.0 - 2.0 * (x * x + yq * yq);  // z component of the pelvis z axis
    const double n2 = w * w + x * x + yq * yq + z * z;
    if (state.mode != WalkMode::kInactive && finite(up_z) && n2 > 0.5 && up_z < std::cos(config.fall_tilt_rad) * n2) {
      if (!state.fallen) ++state.falls;
      state.fallen = true;
    }
    if (in.request == WalkRequest::kDamp) state.fallen = false;
  }
  // Damping on request: nothing else is computed.
  if (in.request == WalkRequest::kDamp || state.fallen) {
    state.mode = WalkMode::kDamp;
    for (int i = 0; i < kNumMotors; ++i) {
      const double qd = finite(in.motor_qd_rad_s[i]) ? in.motor_qd_rad_s[i] : 0.0;
      const double lim = config.torque_limit_Nm[i];
      out.torque_Nm[i] = clamp(-config.damp_mode_Nms_rad[i % kMotorsPerLeg] * qd, -lim, lim);
    }
    out.mode = state.mode;
    return;
  }

  StanceView view;
  make_view(in, state.stance, view);
  StanceMeasurement m;
  measure(config, view, m);
  if (!m.ok) {
    ++state.nonfinite;
    out.mode = state.mode;
    out.nonfinite_replaced = true;
    return;  // zero torque
  }

  // ---- mode and domain switching ----
  if (state.mode == WalkMode::kInactive || state.mode == WalkMode::kDamp) {
    const bool from_damp = state.mode == WalkMode::kDamp;
    enter_stand(config, state, m, false);
    if (!from_damp) state.t_mode_s = 0.0;  // the start-up torque ramp runs from reset
  }
  if (state.mode == WalkMode::kStand && in.request == WalkRequest::kStep &&
      state.t_s - state.t_mode_s >= config.stand_settle_s) {
    state.mode = WalkMode::kStep;
    state.stance = 0;
    state.domain = Domain::kDoubleSupport;
    state.t_domain_s = state.t_s;
    state.stop_requested = false;
    state.stop_steps = 0;
    state.stop_armed = false;
    state.v_sum[0] = state.v_sum[1] = 0.0;
    state.v_count = 0;
    state.num_step_velocities = 0;
    select_gait(config, state);
    // Launch: the first step's DS is held at its start for launch_s while the motion transition
    // shifts the weight from the standing pose onto the first stance leg and builds up the plan's
    // lateral velocity (a step from rest otherwise starts without the sway the orbit needs).
    state.launch_s = config.launch_s;
    start_transition(state, config, gaits::kDsOutputs, state.last_y_desired, state.last_dy_desired);
  }
  if (state.mode == WalkMode::kStep) {
    // A stand request is followed while it lasts (the operator may take it back before the stop).
    state.stop_requested = in.request == WalkRequest::kStand;
    if (!state.stop_requested) {
      state.stop_steps = 0;
      state.stop_armed = false;
    }
    const double t_dom = state.t_s - state.t_domain_s;
    if (state.domain == Domain::kDoubleSupport && t_dom >= state.gait.ds_duration_s + state.launch_s) {
      state.launch_s = 0.0;
      // Lift-off is time based: the plan unloads the trailing foot by the end of DS.
      state.domain = Domain::kSingleSupport;
      state.t_domain_s = state.t_s;
      double y0[kMaxOutputs], dy0[kMaxOutputs];
      for (int i = 0; i < 4; ++i) {  // p̄_com − p_st and the stance hip yaw continue
        y0[i] = state.last_y_desired[i];
        dy0[i] = state.last_dy_desired[i];
      }
      for (int i = 4; i < gaits::kSsOutputs; ++i) {  // the swing outputs start where the leg is
        y0[i] = m.y_ss[i];
        dy0[i] = m.yd_ss[i];
      }
      start_transition(state, config, gaits::kSsOutputs, y0, dy0);
      state.capture_view[0] = state.capture_view[1] = 0.0;
      state.ss_roll_pitch[0] = gaits::bezier_value(state.gait.alpha_ds[4], 1.0);
      state.ss_roll_pitch[1] = gaits::bezier_value(state.gait.alpha_ds[5], 1.0);
    } else if (state.domain == Domain::kSingleSupport) {
      const double T = state.gait.ss_duration_s;
      const double s = T > 0.0 ? t_dom / T : 1.0;
      const int swing_leg = 1 - state.stance;  // robot side of the swing leg
      // The classifier's contact (75 N / 5 ms on the estimated GRF) is believed only once the swing
      // foot is kinematically near the stance foot's level (measured: a fast swing leg's spring
      // deflection read as contact with the foot 24 cm behind and in the air).
      const double swing_above_m = (m.y_ss[2] - m.deflection_foot[0](2)) - m.y_ss[6];
      const bool near_ground = swing_above_m < config.touchdown_max_height_m;
      // Past the plan's end, a sole at the stance sole's level has landed even if the classifier
      // has not yet seen 75 N: the swing leg's task-space stiffness (~10³ N/m) presses a landed foot
      // only lightly (measured: 12–70 N for 60 ms after the simulator's first contact).
      const bool landed = s >= 1.0 && swing_above_m < config.touchdown_level_m;
      const bool touchdown = ((in.contact[swing_leg] && near_ground) || landed) && s >= config.contact_min_phase;
      const bool timeout = s >= config.ss_timeout_phase;
      if (touchdown || timeout) {
        if (timeout && !touchdown) ++state.ss_timeouts;
        ++state.steps;
        // Regulator bookkeeping: this step's average velocity becomes v̄_{k−1}.
        if (state.v_count > 0) {
          state.num_step_velocities = state.num_step_velocities < 2 ? state.num_step_velocities + 1 : 2;
          for (int k = 0; k < 2; ++k) {
            state.v_prev2[k] = state.v_prev[k];
            state.v_prev[k] = state.v_sum[k] / state.v_count;
          }
        }
        state.v_sum[0] = state.v_sum[1] = 0.0;
        state.v_count = 0;
        // New stance = the leg that just landed.
        state.stance = swing_leg;
        make_view(in, state.stance, view);
        measure(config, view, m);
        if (!m.ok) {
          ++state.nonfinite;
          out.nonfinite_replaced = true;
          return;
        }
        // Stop (a stand request): steps in place with the command brought to zero until a step is slow
        // enough; the step after it is the stopping step (it lands wide: below), and standing begins
        // at its touchdown if the feet are side by side.
        bool stand_now = false;
        if (state.stop_requested) {
          stand_now = (state.stop_armed && feet_can_stand(config, m)) || state.stop_steps >= config.stop_max_extra_steps;
          ++state.stop_steps;
          state.stop_armed = slow_enough_to_stop(config, state);
        }
        if (stand_now) {
          // Back to standing, in the robot's own (left) frame, from the pose at touchdown.
          state.stance = 0;
          make_view(in, 0, view);
          measure(config, view, m);
          if (!m.ok) return;
          enter_stand(config, state, m, true);
        } else {
          state.domain = Domain::kDoubleSupport;
          state.t_domain_s = state.t_s;
          select_gait(config, state);
          start_transition(state, config, gaits::kDsOutputs, m.y_ds, m.yd_ds);
        }
      }
    }
  }

  // ---- desired outputs ----
  const bool ss = state.mode == WalkMode::kStep && state.domain == Domain::kSingleSupport;
  const int n = ss ? gaits::kSsOutputs : gaits::kDsOutputs;
  const double* y = ss ? m.y_ss : m.y_ds;
  const double* dy = ss ? m.yd_ss : m.yd_ds;
  double y_des[kMaxOutputs] = {}, dy_des[kMaxOutputs] = {};
  double phase = 0.0;
  if (state.mode == WalkMode::kStand) {
    // Standing: p̄_com over the midpoint of the feet (both feet's origins), the library's standing
    // height, zero stance hip yaw, level roll, the gait's DS pitch; reached from the pose at entry.
    const Vec3 mid = -0.5 * (m.r_foot[0] + m.r_foot[1]);  // p̄_com − midpoint
    const Vec3 to_left = -m.r_foot[0];                    // p̄_com − p_L
    // The whole-body centre of mass (not p̄_com) goes over the feet's midpoint.
    const double target[gaits::kDsOutputs] = {to_left(0) - mid(0) - state.stand_com_offset[0],
                                              to_left(1) - mid(1) - state.stand_com_offset[1], state.stand_height_m,
                                              0.0, 0.0, state.stand_pitch_rad};
    double sigma, dsigma;
    const double T = config.stand_settle_s > 0.0 ? config.stand_settle_s : 1.0;
    smoothstep((state.t_s - state.t_mode_s) / T, &sigma, &dsigma);
    for (int i = 0; i < gaits::kDsOutputs; ++i) {
      y_des[i] = state.stand_start[i] + (target[i] - state.stand_start[i]) * sigma;
      dy_des[i] = (target[i] - state.stand_start[i]) * dsigma / T;
    }
    // From stepping, the outputs' rates at the stop fade out over the motion transition (as at every
    // switch while stepping): a target at rest from the first tick jolted the body into a hop.
    double h0, h1, dh0, dh1;
    hermite_fade(state.t_s - state.t_mode_s, config.transition_s, &h0, &h1, &dh0, &dh1);
    for (int i = 0; i < gaits::kDsOutputs; ++i) {
      y_des[i] += h1 * state.stand_start_rate[i];
      dy_des[i] += dh1 * state.stand_start_rate[i];
    }
    phase = sigma;
  } else {
    // Regulator (paper III-B): the swing foot's target moves by Δp_nsf, heading frame (mirrored in
    // right stance), applied below over the swing.
    gaits::GaitLibraryEntry& g = state.gait;
    const bool v_ok = in.estimate_valid && finite(in.v_H_m_s[0]) && finite(in.v_H_m_s[1]);
    if (v_ok) {
      state.v_sum[0] += in.v_H_m_s[0];
      state.v_sum[1] += in.v_H_m_s[1];
      ++state.v_count;
    }
    // The plan at this tick: the desired outputs before the regulator and the transition, and the
    // reference of the capture offset.
    const double t_plan = state.t_s - state.t_domain_s - state.launch_s;
    plan_outputs(g, state.domain, t_plan, y_des, dy_des, &phase);
    if (phase < 0.0) phase = 0.0;
    double dp[2] = {0.0, 0.0};
    // v̄_k is the last completed step's average velocity (DS + SS, touchdown to touchdown), v̄_{k−1}
    // the one before: the paper's step-to-step regulator. Over a whole step of a periodic orbit the
    // pelvis returns to the same place relative to its stance foot, so v̄ is the step's true speed;
    // a running mean over the current step is biased by where in the sway it is.
    if (ss && state.num_step_velocities > 0) {
      const double vref[2] = {state.vx_cmd, state.vy_cmd};
      for (int k = 0; k < 2; ++k) {
        const double vk = state.v_prev[k];
        const double vprev = state.num_step_velocities > 1 ? state.v_prev2[k] : vk;
        dp[k] = config.reg_kp[k] * (vk - vref[k]) + config.reg_kd[k] * (vk - vprev);
      }
    }
    double dp_view[2] = {dp[0], state.stance == 1 ? -dp[1] : dp[1]};
    // The linear inverted pendulum's time constant T_c = sqrt(h/g), and p̄_com's rate relative to the
    // stance foot (stance frame): the estimator's pelvis velocity when it is valid — with the stance
    // foot fixed it is d(p̄_com − p_st)/dt up to the pelvis rotation — rather than the kinematic
    // output rate, which carries every joint-velocity spike of the touchdown. Read in SS by the
    // capture offset and the stopping step.
    const double Tc = ss ? std::sqrt(y_des[2] > 0.1 ? y_des[2] / config.gravity_mps2 : 0.08) : 0.0;
    double rate[2] = {dy[0], dy[1]};
    if (ss && config.capture_use_estimate && v_ok) {
      rate[0] = in.v_H_m_s[0];
      rate[1] = state.stance == 1 ? -in.v_H_m_s[1] : in.v_H_m_s[1];
    }
    if (ss) {
      // Within the step: the capture offset of p̄_com's deviation from the plan, so that a step that
      // started off its orbit ends under its COM: Δp += k_c (e + T_c ė) of p̄_com − p_st (x, y),
      // stance frame, measured each tick.
      const double a = config.capture_filter_s > config.tick_s ? config.tick_s / config.capture_filter_s : 1.0;
      // The reference rate is the plan's, plus the part of the command the gait library cannot
      // represent (a command beyond its grid, where the gait is the edge entry's): without it the
      // capture term would brake every step at the edge entry's speed.
      const double beyond[2] = {config.capture_command_beyond_library * (state.vx_cmd - g.vx_mps),
                                config.capture_command_beyond_library *
                                    ((state.stance == 1 ? -state.vy_cmd : state.vy_cmd) - g.vy_mps)};
      for (int k = 0; k < 2; ++k) {
        const double raw = config.capture_gain[k] * ((y[k] - y_des[k]) + Tc * (rate[k] - dy_des[k] - beyond[k]));
        state.capture_view[k] += a * (clamp(raw, -config.reg_clamp_m[k], config.reg_clamp_m[k]) - state.capture_view[k]);
        dp_view[k] += state.capture_view[k];
      }
    }
    for (int k = 0; k < 2; ++k) dp_view[k] = clamp(dp_view[k], -config.reg_clamp_m[k], config.reg_clamp_m[k]);
    if (ss) {
      // Δp moves the swing foot's target progressively over the swing (smooth step over
      // [0, placement_blend_phase]) rather than on the last two Bézier coefficients alone, whose
      // Bernstein weights reach one half only at s ≈ 0.85: a correction of 10–30 cm then has to be
      // made in the last 60 ms, faster than the swing leg tracks (measured: 7–9 cm short at touchdown).
      const double T = g.ss_duration_s > 0.0 ? g.ss_duration_s : 1.0;
      const double sb = config.placement_blend_phase > 0.0 ? config.placement_blend_phase : 1.0;
      double b, db;
      smoothstep(phase / sb, &b, &db);
      for (int k = 0; k < 2; ++k) {
        y_des[4 + k] -= b * dp_view[k];
        dy_des[4 + k] -= db / (sb * T) * dp_view[k];
      }
      if (state.stop_armed) {
        // A stopping step lands at least stop_step_width_m beside the stance foot, so that standing
        // has a lateral base (the gaits' own steps are 3–10 cm wide): p_sw − p_st = y1 − y5 (y); and
        // at least half that beyond p̄_com's capture point y + T_c ẏ (LIP), so that the body comes to
        // rest between the feet rather than over the new one: y5 ≥ W/2 − T_c ẏ.
        const double W = config.stop_step_width_m;
        const double a = y[kLateralComOutput] + W, c = 0.5 * W - Tc * rate[kLateralComOutput];
        const double min_y5 = a > c ? a : c;
        if (y_des[5] < min_y5) y_des[5] += b * (min_y5 - y_des[5]);
      }
    }
    double h0, h1, dh0, dh1;
    hermite_fade(state.t_s - state.t_transition_s, state.launch_s > 0.0 ? state.launch_s : config.transition_s, &h0,
                 &h1, &dh0, &dh1);
    for (int i = 0; i < n; ++i) {
      y_des[i] += h0 * state.offset[i] + h1 * state.offset_rate[i];
      dy_des[i] += dh0 * state.offset[i] + dh1 * state.offset_rate[i];
    }
  }
  for (int i = 0; i < n; ++i) {
    state.last_y_desired[i] = y_des[i];
    state.last_dy_desired[i] = dy_des[i];
  }
  state.last_num_outputs = n;

  // ---- task-space PD → torques (stance frame) ----
  const double* kp = ss ? config.kp_ss : config.kp_ds;
  const double* kd = ss ? config.kd_ss : config.kd_ds;
  double v_task[kMaxOutputs];
  for (int i = 0; i < n; ++i) v_task[i] = kp[i] * (y[i] - y_des[i]) + kd[i] * (dy[i] - dy_des[i]);

  double u_view[kNumMotors] = {};
  double weight[2] = {0.5, 0.5};  // stance frame: leg 0 = stance
  Eigen::Vector4d t, u;
  auto put = [&](int leg, const Eigen::Vector4d& u4, double u_toe) {
    for (int k = 0; k < 4; ++k) u_view[leg * kMotorsPerLeg + k] = u4(k);
    u_view[leg * kMotorsPerLeg + 4] = u_toe;
  };
  // A foot on the ground: its motor is the ankle. It holds the sole flat (weak PD on the sole's
  // world pitch) and supplies the ankle moment that moves p̄_com fore and aft over the feet (with
  // line feet side by side the sagittal plane is otherwise an inverted pendulum on the ankles),
  // in proportion to the leg's share of the weight.
  const double ex = y[0] - y_des[0], dex = dy[0] - dy_des[0];
  auto ground_toe = [&](int leg, double share) {
    const double ankle = m.toe_axis_y[leg] * share * (config.kp_ankle * ex + config.kd_ankle * dex);
    const double flat = -per_toe_gain(config.kp_sole * m.sole_pitch[leg] + config.kd_sole * m.sole_pitch_rate[leg],
                                      m.J.J_pitch[leg](0, 4));
    const double lim = config.ankle_lever_m * share * config.mass_kg * config.gravity_mps2;
    return clamp(ankle, -lim, lim) + flat;
  };
  if (ss) {
    // Stance leg: the pelvis orientation is not among the 9 outputs, but a PD on it through the stance
    // leg is what keeps the hips' reactions from rolling and pitching the pelvis freely (the zero
    // dynamics of the plan assume the exact model); held at the gait's DS-end roll and pitch. The
    // fore-aft and lateral p̄_com − p_st are left to the stance ankle and to foot placement (the
    // stance leg alone cannot move them without turning the pelvis), as on the robot.
    const double rates_rp[2] = {m.rp_rate[0], m.rp_rate[1]};
    const double v_roll = config.kp_ss_roll_pitch[0] * (m.y_ds[4] - state.ss_roll_pitch[0]) +
                          config.kd_ss_roll_pitch[0] * rates_rp[0];
    const double v_pitch = config.kp_ss_roll_pitch[1] * (m.y_ds[5] - state.ss_roll_pitch[1]) +
                           config.kd_ss_roll_pitch[1] * rates_rp[1];
    const Vec3 dtheta(-v_roll, -v_pitch, v_task[3]);
    // Stance leg length on the deflected leg: the motors make up the springs' compression, which
    // the simple model's plan does not have (the paper's Fig. 4 pelvis drop).
    // A full-model plan already has the springs' deflection in its undeflected-leg outputs: its leg
    // length is tracked as planned (the paper's point); only a rigid plan needs the compensation.
    const bool rigid_plan = config.library != nullptr && config.library->model == gaits::GaitModel::kSimple;
    const double z_defl = y[2] - (rigid_plan ? m.deflection_foot[0](2) * config.ss_stance_spring_compensation : 0.0);
    // Only the deflection's value, never its rate, is fed back: damping through the springs from
    // motor torques 3 ms late is non-collocated and oscillated at ~25 Hz (measured).
    const double dz_defl = dy[2];
    const double v_z = kp[2] * (z_defl - y_des[2]) + kd[2] * (dz_defl - dy_des[2]);
    const Vec3 dpos = Vec3(config.ss_stance_xy_fraction[0] * v_task[0], config.ss_stance_xy_fraction[1] * v_task[1],
                           v_z) - dtheta.cross(m.r_foot[0]);
    t << dpos(0), dpos(1), dpos(2), -v_task[3];
    if (!solve_leg(m.J, 0, t, u)) ++state.singular_legs;
    put(0, u, ground_toe(0, config.ss_ankle_share));
    t << v_task[4], v_task[5], v_task[6], -v_task[7];
    if (!solve_leg(m.J, 1, t, u)) ++state.singular_legs;
    // The swing foot's pitch output by its own motor alone (the foot's reflected inertia is a tenth
    // of the hip's: the full 5 × 5 inverse would put the hip's gains on it through the coupling).
    put(1, u, -per_toe_gain(v_task[8], m.J.J_pitch[1](0, 4)));
    weight[0] = 1.0;
    weight[1] = -config.swing_gravity_fraction;  // upward on the swing foot: the leg's own weight
  } else {
    // Stance blending s_st + s_other = 1 from where the centre of mass is between the feet (its
    // projection on the foot-to-foot line): the weight follows the body, so gravity compensation
    // never pushes with a leg the plan is unloading, nor lets go of the one it is loading.
    {
      const Vec3 c_rel = m.com_offset - m.r_foot[1];        // COM − p_other
      const Vec3 feet = m.r_foot[0] - m.r_foot[1];          // p_st − p_other
      const double len2 = feet.head<2>().squaredNorm();
      double s = len2 > 1e-6 ? clamp(c_rel.head<2>().dot(feet.head<2>()) / len2, 0.0, 1.0) : 0.5;
      if (state.mode == WalkMode::kStand) {
        // Standing: each leg keeps at least stand_min_weight_share of the weight. Following the
        // measured COM alone is a positive feedback on a narrow base: a drift towards one foot unloads
        // the other, the only leg that can push the body back (measured: a stand entered at 0.12 m/s
        // sideways lifted the outer foot and fell over the inner one).
        s = clamp(s, config.stand_min_weight_share, 1.0 - config.stand_min_weight_share);
      }
      weight[0] = s;
      weight[1] = 1.0 - s;
    }
    // Fore-aft, the legs pinned at the ankles cannot move p̄_com without turning about them: the
    // hips' reaction would pitch the pelvis the wrong way. That row is the ankles' (ground_toe).
    const Vec3 v_com(config.ds_leg_x_fraction * v_task[0], v_task[1], v_task[2]);
    const Vec3 dtheta(-v_task[4], -v_task[5], v_task[3]);
    for (int leg = 0; leg < 2; ++leg) {
      const Vec3 dpos = v_com - dtheta.cross(m.r_foot[leg]);
      t << dpos(0), dpos(1), dpos(2), -v_task[3];
      if (!solve_leg(m.J, leg, t, u)) ++state.singular_legs;
      put(leg, u, ground_toe(leg, weight[leg]));
    }
  }
  // Gravity compensation Σ s_i J̄_{i,m}ᵀ M g (g = [0, 0, −9.81], heading axes = world z).
  const Vec3 Mg(0.0, 0.0, -config.mass_kg * config.gravity_mps2);
  for (int leg = 0; leg < 2; ++leg) {
    const Vec5 ug = m.J.J_foot[leg].transpose() * (weight[leg] * Mg);  // foot column 0
    for (int k = 0; k < kMotorsPerLeg; ++k) u_view[leg * kMotorsPerLeg + k] += ug(k);
  }
  double u_robot[kNumMotors];
  unmirror_torques(u_view, state.stance, u_robot);
  out.stance_weight[state.stance] = weight[0];
  out.stance_weight[1 - state.stance] = weight[1] > 0.0 ? weight[1] : 0.0;  // s_i (not the swing leg's own weight)

  // Start-up torque ramp, damping compensation, limits, finiteness.
  const double ramp = config.torque_ramp_s > 0.0 ? clamp((state.t_s - 0.0) / config.torque_ramp_s, 0.0, 1.0) : 1.0;
  for (int i = 0; i < kNumMotors; ++i) {
    double tau = u_robot[i];
    if (config.compensate_damping && finite(in.motor_qd_rad_s[i])) {
      tau += config.damping_Nms_rad[i % kMotorsPerLeg] * in.motor_qd_rad_s[i];
    }
    if (!finite(tau)) {
      tau = 0.0;
      out.nonfinite_replaced = true;
      ++state.nonfinite;
    }
    const double lim = config.torque_limit_Nm[i];
    if (tau > lim || tau < -lim) out.saturated = true;
    out.torque_Nm[i] = ramp * clamp(tau, -lim, lim);  // the ramp scales what the drives can do
  }
  out.com_height_m = y[2] - m.deflection_foot[0](2);
  out.com_height_plan_m = y_des[2];
  out.stance_shin_rad = view.shin[0];
  out.mode = state.mode;
  out.domain = state.domain;
  out.stance = state.stance;
  out.phase = phase;
  out.num_outputs = n;
  for (int i = 0; i < n; ++i) {
    out.y[i] = y[i];
    out.dy[i] = dy[i];
    out.y_desired[i] = y_des[i];
    out.dy_desired[i] = dy_des[i];
  }
}

}  // namespace control
