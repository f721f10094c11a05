#pragma once
// The walking controller of paper Sec. III-B (firmware-grade: fixed-size, no heap, no I/O): the
// virtual-constraint tracking controller
//     u = −Y(q)⁻¹ (K_p y + K_d ẏ) + Σ_{i∈{L,R}} s_i J̄_{i,m}ᵀ M g,     s_L + s_R = 1,
// on the baked gaits' outputs (algorithms/control/gait_outputs.hpp), with the step-to-step
// foot-placement regulator Δp_nsf = K̃_p (v̄_k − v_ref) + K̃_d (v̄_k − v̄_{k−1}) (plus an in-step capture
// offset) moving the swing foot's target over the swing, gait selection from the library by the
// commanded velocity, and a motion transition that keeps the desired outputs and their rates
// continuous across every switch.
//
// Sub-modes (inside the supervisor's RUN; the caller resets the controller whenever RUN is left):
//   kStand   double support on both feet, p̄_com over the feet's midpoint. Entered at start-up from
//            whatever pose the robot is in: the targets move from the measured outputs to the
//            standing ones over `stand_settle_s`, and the whole torque ramps from zero over
//            `torque_ramp_s` (no step in the motor torques when RUN begins).
//   kStep    stepping: each step is DS (duration T_ds, time based) then SS on the same stance leg
//            until the swing foot's contact (classifier), the stance leg alternating. A velocity
//            command of zero is stepping in place; any other is walking. A stand request while
//            stepping is a stop: the command goes to zero, and kStand begins at the touchdown of a
//            stopping step that leaves the feet side by side (WalkingConfig::stop_*).
//   kDamp    joint damping only (the operator's "null" switch position): τ = −d q̇.
//
// How the outputs become torques (Y⁻¹). Y is ∂y^a/∂θ_m with the pelvis orientation held (it is
// measured, not commanded: paper III-B). Per leg the controller solves A u = t for hip roll, hip yaw,
// hip pitch and knee, A = [∂p_foot/∂θ (3 rows, heading axes); ∂θ_hy/∂θ (1)] (invertible away from
// the straight knee); the foot motor has its own row:
//   SS swing leg: t = [v_sw; −v_hy,sw] with v = K_p y + K_d ẏ of its outputs — u = −Y⁻¹ v for the rows
//                 p̄_com − p_sw and θ_hy,sw, since ∂(p̄_com − p_sw)/∂θ = −∂p_sw/∂θ — and the foot motor
//                 −v_pitch / (∂d_z/∂θ_foot) for the sole pitch (its reflected inertia is a tenth of
//                 the hip's: the coupled 5 × 5 inverse put the hip's gains on it and oscillated).
//   SS stance leg: stance hip yaw and leg length (on the measured, deflected leg for a rigid plan),
//                 and the pelvis roll and pitch, which are not among the 9 outputs, held through the
//                 stance hip at the gait's DS-end values (a rigid pelvis correction, as in DS);
//                 p̄_com − p_st (x, y) is left to foot placement alone (a line foot cannot push p̄_com
//                 sideways, and an ankle pulling it back to the plan cancels the placement: docs/walking.md).
//   DS (6 outputs, 10 motors): with both feet on the ground the pelvis pose is what the 6 outputs
//                 fix. The task vector is read as a small pelvis correction — translation δp = −v_com,
//                 rotation δθ = (−v_roll, −v_pitch, +v_hy) about p̄_com — and each leg is given the
//                 joint motion that realises it with its foot fixed in the world:
//                 t_i = [v_com − δθ × r_i; −v_hy] (r_i foot from p̄_com). So the motors beyond the 6
//                 outputs are held by the closed chain itself: the second leg's hip yaw and position
//                 rows get the same rigid pelvis motion, consistent with the fixed foot-to-foot vector
//                 (no internal force is commanded between the feet), and the two foot motors are the
//                 ankles. Why not a damped least-squares inverse with a posture term: the posture
//                 target would fight the ground whenever the feet are not where the posture assumed.
//                 Fore-aft the legs take only ds_leg_x_fraction (0) of v_com: pinned at line feet,
//                 their hips' reaction pitched the pelvis the wrong way (measured: a forward fall).
//   Feet on the ground (both in DS, the stance foot in SS): the foot motor holds the sole flat (PD on
//                 the real sole pitch: the undeflected leg's plus the measured spring and tarsus
//                 deflection) and adds the ankle moment of the fore-aft p̄_com error, above M g per
//                 metre (inverted pendulum on the ankles), clamped to what a line foot carries.
// Gravity compensation: J̄_{i,m}ᵀ (s_i M g) with J̄ the ankle pivot's motor Jacobian of the
// undeflected leg (the same kinematics as the outputs: J̄ of paper eq. activeJacobian at zero
// spring deflection with the tarsus tied to the knee; its foot column is zero); s_i from where the
// COM is between the feet in DS, 1 / 0 in SS. Joint damping of the drives (parameter table) is
// compensated if enabled. Status and measurements: docs/walking.md.
#include <cstdint>

#include "algorithms/control/gait_outputs.hpp"
#include "gaits/gait_library.hpp"

namespace control {

constexpr int kNumMotors = 2 * kMotorsPerLeg;
constexpr int kMaxOutputs = gaits::kSsOutputs;

enum class WalkRequest : uint8_t { kStand, kStep, kDamp };
enum class WalkMode : uint8_t { kInactive, kStand, kStep, kDamp };
enum class Domain : uint8_t { kDoubleSupport, kSingleSupport };

struct WalkingConfig {
  const dynamics::CassieFullModel* model = nullptr;            // caller-owned, built once
  const dynamics::CassieConstraintGeometry* geometry = nullptr;
  const gaits::GaitLibrary* library = &gaits::kGaitLibrary;
  double mass_kg = 33.32;             // paper III-B (M of the gravity term)
  double gravity_mps2 = 9.81;
  double tick_s = 0.0005;             // 2 kHz
  // Task-space PD gains, DS (p̄_com − p_st xyz, θ_hy,st, roll, pitch) and SS (9 outputs).
  // The damping gains are bounded by the drives' 3 ms torque delay (parameter table) acting on the
  // motors' small reflected inertias; the facts' hardware gains are of the same order.
  double kp_ds[gaits::kDsOutputs] = {300, 1500, 300, 200, 900, 2000};
  double kd_ds[gaits::kDsOutputs] = {10, 40, 25, 4, 20, 10};
  double kp_ss[gaits::kSsOutputs] = {400, 400, 600, 200, 500, 500, 500, 200, 25};
  double kd_ss[gaits::kSsOutputs] = {8, 8, 10, 4, 8, 8, 8, 4, 2};
  double kp_ss_roll_pitch[2] = {1500, 2000};   // SS pelvis roll and pitch through the stance leg
  double kd_ss_roll_pitch[2] = {30, 30};
  double ss_stance_spring_compensation = 1.0;  // 1: stance leg length on the measured (deflected) leg (rigid plans)
  // Share of p̄_com − p_st (x, y) the stance leg takes. Zero: with a line foot the stance leg cannot move
  // p̄_com sideways without rolling the pelvis, and a lateral PD on it fought the pendulum's own
  // return towards the next stance foot (measured: 5–7 steps, drifting sideways, at 1.0).
  double ss_stance_xy_fraction[2] = {0.0, 0.0};
  double kp_sole = 200.0, kd_sole = 2.0;  // foot-on-ground flat PD (sole pitch) [N·m per unit]
  // Ankle moment per metre (and m/s) of p̄_com x error, whole robot [N·m/m], shared by the legs in
  // proportion to their weight: above M g h (≈ 260 N·m/rad at h ≈ 0.8 m, i.e. M g per metre) for
  // the inverted pendulum on the ankles to be stable, and damped near critically.
  double kp_ankle = 600.0, kd_ankle = 60.0;
  // Share of the ankle moment (kp_ankle) the stance foot applies in SS. Zero: foot placement is what
  // regulates p̄_com fore and aft in SS; an ankle pulling p̄_com back to the plan's x cancelled most of
  // the deceleration a deliberately placed foot gives (measured: a steady 0.2–0.3 m/s backward drift
  // in place at 1.0). The sole-flat PD stays.
  double ss_ankle_share = 0.0;
  // The swing leg's own weight, held as an upward force of this fraction of M g at its foot
  // through J̄ᵀ (≈ 3.3 kg: the leg's ~10 kg sits mostly near the hip). Without it the swing foot
  // sagged behind its plan; measured, 8 seeds × 12 s in place: full-model gait 6 of 8 step
  // throughout at 0.1 (0 of 8 at 0), simple-model gait 6 of 8 (5 of 8).
  double swing_gravity_fraction = 0.1;
  double ds_leg_x_fraction = 0.0;        // share of the fore-aft task the DS legs take (rest: ankles)
  // The ankle moment a line foot can take before it rolls onto its heel or toe: this lever arm
  // times the leg's share of the weight (the sole's half length is 0.08 m; parameter table).
  double ankle_lever_m = 0.05;
  double torque_ramp_s = 0.2;
  double stand_min_weight_share = 0.3;   // standing: each leg's least share of the gravity compensation
  double stand_settle_s = 1.0;
  bool stand_use_gait_pitch = false;      // standing pelvis pitch: the gait's DS pitch, or level
  double stand_com_height_m = 0.0;        // ≤ 0: the library's (0, 0) gait's DS height
  double launch_s = 0.8;                  // first step from standing: weight shift (see .cpp)
  double transition_s = 0.25;             // motion transition: offsets vanish over this time
  double contact_min_phase = 0.85;        // SS ends on swing contact only after this phase
  double touchdown_max_height_m = 0.06;   // swing foot above the stance foot's level: no touchdown
  double touchdown_level_m = 0.01;       // ... or past phase 1 with the swing sole this near its level
  double ss_timeout_phase = 1.3;          // ... or at this phase without contact (fallback)
  // Step-to-step regulator (paper III-B), heading frame.
  // [s]; the facts' hardware values (0.03/0.045, 0.17/0.225) serve a robot whose HZD gait does most
  // of the work: here they left a 0.2–0.4 m/s drift in place (docs/walking.md).
  double reg_kp[2] = {0.2, 0.3};           // per gait model: set_gait_model_gains
  double reg_kd[2] = {0.0, 0.0};
  double reg_clamp_m[2] = {0.25, 0.30};
  double placement_blend_phase = 0.7;       // Δp reaches the swing target in full by this phase
  double capture_filter_s = 0.01;           // low-pass of the capture offset (rates are noisy)
  bool capture_use_estimate = true;         // capture rate: the estimator's velocity (else the output rate)
  double capture_gain[2] = {0.6, 1.2};      // in-step capture offset (per gait model: set_gait_model_gains)
  double capture_command_beyond_library = 0.0;  // share of a command beyond the library in the capture reference
  // Stop (a stand request): the command goes to zero; after a step slower than stop_max_speed_mps the
  // next step lands at least stop_step_width_m wide, and standing begins at its touchdown if the feet
  // are side by side (or after stop_max_extra_steps steps whatever the pose).
  double stop_max_speed_mps = 0.10;   // last step's average speed
  double stop_max_stagger_m = 0.10;   // |fore-aft offset| of the feet
  double stop_min_width_m = 0.12, stop_max_width_m = 0.45;  // lateral distance of the feet
  int stop_max_extra_steps = 12;
  double stop_step_width_m = 0.2;     // a stopping step lands at least this far beside the stance foot
  double vx_max_mps = 0.6, vy_max_mps = 0.1;  // full stick
  double command_rate_mps2 = 0.3;
  double damping_Nms_rad[kMotorsPerLeg] = {1.0, 1.0, 1.0, 1.0, 1.0};  // compensation (parameter table)
  bool compensate_damping = true;
  double fall_tilt_rad = 0.8;             // pelvis tilt that counts as a fall (latches damping)
  double damp_mode_Nms_rad[kMotorsPerLeg] = {4, 4, 8, 8, 1};
  double torque_limit_Nm[kNumMotors] = {};   // filled by make_walking_config
};

// Defaults with the torque limits and damping from the parameter table, and the foot-placement
// gains of the library's gait model (rigid or compliant: set_gait_model_gains).
WalkingConfig make_walking_config(const gaits::GaitLibrary* library = &gaits::kGaitLibrary);
void set_gait_model_gains(WalkingConfig& c);

struct WalkingInput {
  double q_WB_wxyz[4];               // pelvis orientation (IMU)
  double w_WB_B_rad_s[3];            // pelvis angular velocity, pelvis axes (gyro)
  double motor_q_rad[kNumMotors];    // drive order (left hip roll .. foot, right ...)
  double motor_qd_rad_s[kNumMotors];
  double shin_rad[2], tarsus_rad[2];  // encoders (left, right): the real sole pitch of a loaded leg
  double shin_rad_s[2], tarsus_rad_s[2];
  bool contact[2];                   // estimator's classifier (left, right)
  bool estimate_valid;
  double v_H_m_s[2];                 // estimated pelvis velocity, heading frame (forward, left)
  WalkRequest request;
  double vx_command_mps, vy_command_mps;
};

// What one tick computed (also the plan-versus-execution log of host_sim).
struct WalkingOutput {
  double torque_Nm[kNumMotors];
  WalkMode mode;
  Domain domain;
  int stance;                        // 0 left, 1 right
  double phase;                      // s of the current domain
  int num_outputs;
  double y[kMaxOutputs], y_desired[kMaxOutputs];  // in the stance frame (right stance: mirrored)
  double dy[kMaxOutputs], dy_desired[kMaxOutputs];
  double stance_weight[2];           // s_L, s_R
  bool saturated;
  bool nonfinite_replaced;
  double com_height_m;       // p̄_com − p_st (z) on the measured (deflected) stance leg
  double com_height_plan_m;  // the plan's (Bézier) value
  double stance_shin_rad;    // measured stance shin-spring deflection
};

struct WalkingState {
  WalkMode mode = WalkMode::kInactive;
  Domain domain = Domain::kDoubleSupport;
  int stance = 0;
  double t_s = 0.0;                  // controller clock since reset
  double t_mode_s = 0.0;             // start of the mode
  double t_domain_s = 0.0;           // start of the domain
  double t_transition_s = 0.0;       // start of the motion transition
  gaits::GaitLibraryEntry gait{};    // the current step's gait (stance frame), regulator applied
  double offset[kMaxOutputs] = {};   // motion transition: y_d = B(s) + h(t) offset + ...
  double offset_rate[kMaxOutputs] = {};
  double stand_start[gaits::kDsOutputs] = {};
  double stand_start_rate[gaits::kDsOutputs] = {};  // output rates when a stop entered standing
  double stand_height_m = 0.8, stand_pitch_rad = 0.0;  // standing targets (set on entering kStand)
  double stand_com_offset[2] = {0.0, 0.0};
  double ss_roll_pitch[2] = {0.0, 0.0};  // SS pelvis roll and pitch targets (stance frame)
  double launch_s = 0.0;                 // > 0 while the first step's DS is held (launch)
  double last_y_desired[kMaxOutputs] = {}, last_dy_desired[kMaxOutputs] = {};
  int last_num_outputs = 0;
  bool stop_requested = false;
  int stop_steps = 0;                // steps since the stand request (stop)
  bool stop_armed = false;           // this step is the stopping step
  double vx_cmd = 0.0, vy_cmd = 0.0; // rate-limited command
  double v_sum[2] = {0.0, 0.0};      // regulator: velocity summed over the step
  int v_count = 0;
  double v_prev[2] = {0.0, 0.0};     // average velocity of the last completed step (v̄_k)
  double v_prev2[2] = {0.0, 0.0};    // ... of the step before (v̄_{k−1})
  int num_step_velocities = 0;       // how many of those two are set
  double capture_view[2] = {0.0, 0.0};   // filtered capture offset, stance frame
  uint32_t steps = 0;
  bool fallen = false;
  uint32_t falls = 0;
  uint32_t ss_timeouts = 0;
  uint32_t singular_legs = 0;
  uint32_t nonfinite = 0;
};

// The robot as the stance-frame controller sees it: heading frame (yaw removed), and for a right
// stance the left/right mirror image (legs swapped; roll, ω_x, ω_z, hip roll and hip yaw negated:
// the optimizer's relabelling), so every step is a left-stance step of the table.
struct StanceView {
  double roll, pitch;
  double w_B[3];
  double q_m[kNumMotors], qd_m[kNumMotors];  // drive order, after mirroring
  double shin[2], tarsus[2], shin_d[2], tarsus_d[2];
};

// What one tick measures in the stance frame: both domains' outputs and rates, the legs' motor
// Jacobians, feet relative to p̄_com, the sole pitch of the real (deflected) leg.
struct StanceMeasurement {
  double y_ds[gaits::kDsOutputs], yd_ds[gaits::kDsOutputs];
  double y_ss[gaits::kSsOutputs], yd_ss[gaits::kSsOutputs];
  LegMotorJacobians J;
  Eigen::Vector3d r_foot[2];     // foot origin − p̄_com, heading axes
  Eigen::Vector3d sole_axis[2];  // unit sole axis, heading axes
  double sole_pitch[2], sole_pitch_rate[2];
  double rp_rate[2];             // pelvis roll and pitch rates (stance frame)
  Eigen::Vector3d deflection_foot[2];  // how far the springs and the tarsus deflection move the foot
  Eigen::Vector3d deflection_foot_rate[2];
  double toe_axis_y[2];          // y component (heading axes) of the foot joint's axis
  Eigen::Vector3d com_offset;    // whole-body centre of mass − p̄_com (undeflected model)
  bool ok;
};

// The stance-frame measurement of `in` for stance leg `stance` (0 left, 1 right). False for a
// degenerate orientation (m.ok).
bool measure_stance(const WalkingConfig& config, const WalkingInput& in, int stance, StanceMeasurement& m);

void walking_reset(WalkingState& state);

// One 2 kHz tick. Every torque is finite and within config.torque_limit_Nm.
void walking_step(const WalkingConfig& config, const WalkingInput& in, WalkingState& state, WalkingOutput& out);

}  // namespace control
