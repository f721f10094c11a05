#pragma once
// Contact-aided extended Kalman filter of the floating base with the paper's QP-constrained
// measurement update (seed paper Sec. III-A, after Bloesch et al. 2013).
//
// State (nominal):  R_WI, p_WI_W, v_WI_W, b_a, b_ω, c_L_W, c_R_W
//   the IMU frame I (= pelvis axes) in the world W, the IMU's velocity in W, accelerometer and
//   gyro biases (in I), and the two contact points (ankle pivots) in W. Tracking the IMU point
//   rather than the pelvis origin keeps the accelerometer model free of lever-arm terms; the
//   pelvis pose follows from the fixed IMU offset (estimator_outputs.hpp).
// Error state (21): δθ (R = R̂ Exp(δθ), body side), δp, δv, δb_a, δb_ω, δc_L, δc_R — all additive
//   except the rotation, so the filter works on SO(3) without a singular parametrisation.
//
// Propagation (paper eq. est_model), ω = ω̃ − b_ω, a = R (ã − b_a) + g:
//   R⁺ = R Λ(ω Δt),  p⁺ = p + v Δt + ½ a Δt²,  v⁺ = v + a Δt,  biases and contacts random walks.
// Measurement of a leg in contact (forward kinematics f_FK and its velocity J θ̇, in I):
//   position  z_p = f_FK                h_p = Rᵀ (c − p)
//   velocity  z_v = −J θ̇                h_v = Rᵀ v + (ω̃ − b_ω) × f_FK
// (the second is the paper's ċ = v + R(ω×f + Jθ̇) = 0 solved for the joint term).
// Update: the paper's QP  min ‖δx‖²_{P⁻¹} + ‖y − H δx‖²_{R⁻¹}  s.t. eq. (contactcons) on the
// contact displacement of each leg in contact: |Δc_x|, |Δc_y| ≤ a/F̄, −b/F̄ ≤ Δc_z ≤ u/F̄,
// F̄ = ‖F_grf‖, where Δc = c⁺ − c_ref = δc + (c⁻ − c_ref) is a box on δc shifted by where the
// contact already is relative to its reference (c⁻ itself per update, the touchdown point
// otherwise; EkfConfig). Then P⁺ = P − P Hᵀ (H P Hᵀ + R)⁻¹ H P (Joseph form here).
//
// How the QP is solved (derivation). The objective equals ‖δx − δx_u‖²_{Σ⁻¹} + const, where
// δx_u = K y is the ordinary EKF correction and Σ = (P⁻¹ + Hᵀ R⁻¹ H)⁻¹ = P⁺. Only the 6 contact
// coordinates S are constrained, so for fixed δx_S the free coordinates F minimise at the
// conditional mean δx_F = δx_u,F + Σ_FS Σ_SS⁻¹ (δx_S − δx_u,S), and what remains is the 6-variable
// box QP  min (δx_S − δx_u,S)ᵀ Σ_SS⁻¹ (δx_S − δx_u,S)  — solved with qp::solve_qp (hot-started).
// When δx_u already satisfies the bounds the QP is skipped and the update IS the EKF update.
#include <Eigen/Core>
#include <cstdint>

#include "algorithms/qp/qp_dual_active_set.hpp"

namespace estimation {

constexpr int kNumLegs = 2;
constexpr int kErrorDim = 21;
constexpr int kMeasurementDim = 6 * kNumLegs;  // per leg: position (3) + velocity (3)
// Error-state blocks.
constexpr int kRot = 0, kPos = 3, kVel = 6, kAccelBias = 9, kGyroBias = 12;
constexpr int contact_index(int leg) { return 15 + 3 * leg; }

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using ErrorVector = Eigen::Matrix<double, kErrorDim, 1>;
using Covariance = Eigen::Matrix<double, kErrorDim, kErrorDim>;

// Parameters. Defaults: noise densities from the VN-100 class and Reher's hardware launch files
// (control-estimation-facts.md); drift-bound constants a, b tuned so that a leg carrying half the
// robot's weight (≈ 160 N) may move at most 0.3 mm horizontally and 0.3 mm down per update.
struct EkfConfig {
  double gyro_noise_density = 6e-5;        // rad/s/√Hz (hardware 6e-5)
  double accel_noise_density = 6e-3;       // m/s²/√Hz (hardware 6e-3)
  double gyro_bias_walk = 1e-4;            // rad/s/√s
  double accel_bias_walk = 1e-4;           // m/s²/√s
  double contact_walk = 1e-3;              // m/√s while in contact (allows slip)
  double swing_contact_std_m = 10.0;       // a contact not in contact: effectively unknown
  double kinematic_position_std_m = 2e-3;  // added to the propagated encoder noise of f_FK
  double kinematic_velocity_std_m_s = 0.05;
  // Prior standard deviations (hardware values of the facts file).
  double prior_rotation_rad = 0.01;
  double prior_position_m = 0.01;
  double prior_velocity_m_s = 0.1;
  double prior_contact_m = 0.025;
  double prior_gyro_bias_rad_s = 0.01;
  double prior_accel_bias_m_s2 = 0.1;
  // eq. (contactcons): −(a, a, b)/F̄ ≤ Δc ≤ (a, a, u)/F̄, a, b, u in N·m, Δc the displacement of a
  // stance contact from a reference (DriftReference). The paper writes it per update with u = 0.
  // Per update it ratchets (measured, tests/algorithms/estimation/test_contact_ekf.cpp): the upper
  // bound 0 clips every upward correction of a stance contact, however small, while downward ones
  // pass. Absolute height is anchored only by the contacts, so with zero-mean kinematic noise the
  // bound walks the whole estimate down: −0.28 m of height over 60 s of synthetic stepping, against
  // < 1 mm without it. Bounding the displacement from the touchdown point instead caps what the
  // contact may drift over the whole stance, and the clipped upward corrections are no longer
  // lost: the contact may come back up to its touchdown height.
  // Off by default, measured (height drift / velocity RMS error; tests EstimatorAccuracy, ContactEkf):
  //   standing 60 s, walking controller in the loop:   off +0.1 mm / 0.0008 m/s (max 0.003),
  //                                                     from touchdown +0.1 mm / 0.0018 m/s (max 0.026),
  //                                                     per update −4.3 mm / 0.0008 m/s;
  //   synthetic stepping 60 s:                          off 0.0 mm / 0.0190, from touchdown +0.4 mm / 0.0213,
  //                                                     per update −281 mm / 0.0220;
  //   stepping in place 1–4 s (the controller falls after 3–4 steps): off −19 mm / 0.040,
  //                                                     from touchdown −5 mm / 0.020 — the one case for it.
  // A long stance lets the contact wander past the touchdown box, whose clips then jolt the
  // velocity; the bound only pays where the kinematics drift (unmodelled compliance, the drift
  // test). Re-measure over 60 s of walking (EstimatorAccuracy, EST_SECONDS=60) once it walks.
  bool drift_constraint = false;
  enum class DriftReference : uint8_t {
    kPreviousUpdate,  // Δc = c⁺ − c⁻, the paper's literal form
    kTouchdown,       // Δc = c⁺ − c_touchdown
  };
  DriftReference drift_reference = DriftReference::kTouchdown;
  double drift_a_Nm = 0.05;   // per update: 0.3 mm at 160 N (half the robot's weight)
  double drift_b_Nm = 0.05;
  double drift_up_Nm = 0.0;   // u: 0 = the contact never rises above its reference
  // From touchdown: over a whole stance a contact carrying 160 N may move 1.9 mm each way. The
  // box is symmetric (u = b) because any one-sided bound ratchets: with u = 0 from touchdown the
  // synthetic test still loses 0.10 m of height in 60 s (the contact is clipped at its touchdown
  // height in every stance and the next touchdown starts from the lowered pose).
  double drift_touchdown_a_Nm = 0.3;
  double drift_touchdown_b_Nm = 0.3;
  double drift_touchdown_up_Nm = 0.3;
  // Innovation gate per leg: chi-square with 6 degrees of freedom at 1 − 1e-4.
  double gate_chi2 = 27.86;
  // Δt outside [min, max] is clamped (a late or early tick must not blow up the propagation).
  double min_dt_s = 1e-4;
  double max_dt_s = 0.01;
  // Divergence: any navigation-state standard deviation above these, or a non-finite state.
  double divergence_position_std_m = 10.0;
  double divergence_velocity_std_m_s = 10.0;
  double divergence_rotation_std_rad = 1.0;
  double gravity_m_s2 = 9.81;
  qp::QpConfig qp;
};

// What the kinematics front end reports for one leg (estimator_front_end.hpp builds it).
struct LegMeasurement {
  bool in_contact = false;
  double force_norm_N = 0.0;      // F̄ = ‖F_grf‖, for the drift bound
  Vec3 p_IC_I = Vec3::Zero();     // f_FK: contact point relative to the IMU, in I
  Vec3 v_joint_I = Vec3::Zero();  // J θ̇: its velocity from the joints alone, in I
  Mat3 position_cov = Mat3::Zero();  // encoder noise mapped through J (J Σθ Jᵀ); config adds more
  Mat3 velocity_cov = Mat3::Zero();
};

struct ImuMeasurement {
  Vec3 gyro_rad_s = Vec3::Zero();   // ω̃, in I
  Vec3 accel_m_s2 = Vec3::Zero();   // ã (specific force), in I
};

enum class EkfStatus : uint8_t {
  kOk,
  kNotInitialized,
  kRejectedInput,  // a non-finite input: nothing was changed
  kDiverged,       // non-finite state or covariance beyond the divergence limits
};

struct EkfCounters {
  uint32_t propagations = 0;
  uint32_t updates = 0;
  uint32_t rejected_inputs = 0;
  uint32_t gated_legs = 0;        // leg measurements rejected by the innovation gate
  uint32_t constrained_updates = 0;  // the drift bound was active (QP solved)
  uint32_t qp_failures = 0;       // QP did not return optimal: the EKF update was used
  uint32_t touchdowns = 0;        // contact points re-initialised
  uint32_t divergences = 0;
};

struct EkfState {
  Mat3 R_WI = Mat3::Identity();
  Vec3 p_WI_W = Vec3::Zero();
  Vec3 v_WI_W = Vec3::Zero();
  Vec3 accel_bias_I = Vec3::Zero();
  Vec3 gyro_bias_I = Vec3::Zero();
  Vec3 c_W[kNumLegs] = {Vec3::Zero(), Vec3::Zero()};
  Vec3 c_touchdown_W[kNumLegs] = {Vec3::Zero(), Vec3::Zero()};  // where each contact was set at touchdown
  Covariance P = Covariance::Identity();
  bool in_contact[kNumLegs] = {false, false};
  bool initialized = false;
  qp::QpActiveSet<6, 0> qp_warm_start;
  EkfCounters counters;
};

// Per-call scratch (≈ 20 KB): static, owned by the caller, never on the stack.
struct EkfWorkspace {
  Covariance F, FP, P_prior, I_KH, tmp;
  Eigen::Matrix<double, kMeasurementDim, kErrorDim> H;
  Eigen::Matrix<double, kMeasurementDim, 1> y;
  Eigen::Matrix<double, kMeasurementDim, kMeasurementDim> Rm, S;
  Eigen::Matrix<double, kErrorDim, kMeasurementDim> PHt, K;
  Eigen::Matrix<double, kMeasurementDim, kErrorDim> Kt;
  ErrorVector dx;
  qp::QpProblem<6, 0> qp_problem;
  qp::QpWorkspace<6, 0> qp_workspace;
  qp::QpSolution<6, 0> qp_solution;
};

// Optional detail of one update, for tests and telemetry.
struct EkfUpdateReport {
  bool leg_used[kNumLegs] = {false, false};
  double leg_chi2[kNumLegs] = {0.0, 0.0};
  bool constrained = false;
  ErrorVector unconstrained_dx = ErrorVector::Zero();  // the EKF correction K y
  ErrorVector applied_dx = ErrorVector::Zero();        // what was injected
};

// Initialises the state: orientation from the IMU's own attitude, the given IMU position and
// zero velocity, zero biases, contacts from the kinematics of the legs in contact (or at the
// kinematic foot position with the swing covariance otherwise), and the prior covariance.
void ekf_initialize(const EkfConfig& config, const Mat3& R_WI, const Vec3& p_WI_W,
                    const LegMeasurement (&legs)[kNumLegs], EkfState& state);

// Propagates by dt with one IMU sample (held constant over dt).
EkfStatus ekf_propagate(const EkfConfig& config, const ImuMeasurement& imu, double dt_s, EkfState& state,
                        EkfWorkspace& workspace);

// Measurement update with the legs' kinematics: contact bookkeeping (touchdown re-initialisation,
// swing covariance), gating, the constrained update and the covariance update.
EkfStatus ekf_update(const EkfConfig& config, const ImuMeasurement& imu, const LegMeasurement (&legs)[kNumLegs],
                     EkfState& state, EkfWorkspace& workspace, EkfUpdateReport* report = nullptr);

// The box of eq. (contactcons) on a stance contact's displacement Δc from its reference, for a
// leg pressing with ‖F_grf‖ = force_N > 0 (the constants of config.drift_reference).
void drift_bounds(const EkfConfig& config, double force_N, Vec3& lo, Vec3& hi);

// Non-finite state or covariance, or a navigation standard deviation beyond the limits.
bool ekf_diverged(const EkfConfig& config, const EkfState& state);

}  // namespace estimation
