#include "algorithms/estimation/contact_ekf.hpp"

#include <cmath>
#include <limits>

#include "algorithms/dynamics/dense_cholesky.hpp"
#include "algorithms/estimation/so3.hpp"

namespace estimation {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Below this force the drift bound a/F̄ is meaninglessly large: the leg is not pressing.
constexpr double kMinDriftForce_N = 1.0;

// Solves A X = B for symmetric positive definite A (B overwritten by X). Our own fixed-size
// Cholesky: Eigen's LLT::solve with a matrix right-hand side goes through triangular_solve_matrix,
// whose scratch buffers fall back to malloc on targets without alloca (the heap check caught it).
template <int N, int M>
bool spd_solve(Eigen::Matrix<double, N, N> A, Eigen::Matrix<double, N, M>& B) {
  if (dynamics::cholesky_factor(A) != dynamics::CholeskyStatus::kOk) return false;
  dynamics::solve_lower(A, B);
  dynamics::solve_lower_transpose(A, B);
  return true;
}

template <typename Derived>
bool all_finite(const Eigen::MatrixBase<Derived>& m) {
  return m.allFinite();
}

bool leg_finite(const LegMeasurement& m) {
  return std::isfinite(m.force_norm_N) && all_finite(m.p_IC_I) && all_finite(m.v_joint_I) &&
         all_finite(m.position_cov) && all_finite(m.velocity_cov);
}

void symmetrize(Covariance& P) {
  for (int i = 0; i < kErrorDim; ++i) {
    for (int j = i + 1; j < kErrorDim; ++j) {
      const double s = 0.5 * (P(i, j) + P(j, i));
      P(i, j) = s;
      P(j, i) = s;
    }
  }
}

// A contact that is not in contact is unknown: a large variance, uncorrelated with the rest.
void set_swing_covariance(const EkfConfig& config, int leg, Covariance& P) {
  const int k = contact_index(leg);
  P.block<3, kErrorDim>(k, 0).setZero();
  P.block<kErrorDim, 3>(0, k).setZero();
  P.block<3, 3>(k, k) = config.swing_contact_std_m * config.swing_contact_std_m * Mat3::Identity();
}

// Touchdown: the contact starts where the kinematics put it, c = p + R f. Its covariance follows
// from the linearisation δc = δp − R [f]× δθ + n_f, so the new point is correlated with the pose
// exactly as it should be (and P stays positive definite).
void reinitialize_contact(const EkfConfig& config, const LegMeasurement& m, int leg, EkfState& s) {
  const int k = contact_index(leg);
  s.c_W[leg] = s.p_WI_W + s.R_WI * m.p_IC_I;
  s.c_touchdown_W[leg] = s.c_W[leg];
  s.P.block<3, kErrorDim>(k, 0).setZero();
  s.P.block<kErrorDim, 3>(0, k).setZero();
  Eigen::Matrix<double, 3, kErrorDim> T = Eigen::Matrix<double, 3, kErrorDim>::Zero();
  T.block<3, 3>(0, kRot) = -s.R_WI * skew(m.p_IC_I);
  T.block<3, 3>(0, kPos) = Mat3::Identity();
  const Eigen::Matrix<double, 3, kErrorDim> TP = T.lazyProduct(s.P);
  s.P.block<3, kErrorDim>(k, 0) = TP;
  s.P.block<kErrorDim, 3>(0, k) = TP.transpose();
  const double sp = config.kinematic_position_std_m;
  s.P.block<3, 3>(k, k) = TP.lazyProduct(T.transpose()) + m.position_cov + sp * sp * Mat3::Identity();
}

}  // namespace

void drift_bounds(const EkfConfig& config, double force_N, Vec3& lo, Vec3& hi) {
  const bool touchdown = config.drift_reference == EkfConfig::DriftReference::kTouchdown;
  const double a = touchdown ? config.drift_touchdown_a_Nm : config.drift_a_Nm;
  const double b = touchdown ? config.drift_touchdown_b_Nm : config.drift_b_Nm;
  const double u = touchdown ? config.drift_touchdown_up_Nm : config.drift_up_Nm;
  lo << -a / force_N, -a / force_N, -b / force_N;
  hi << a / force_N, a / force_N, u / force_N;
}

void ekf_initialize(const EkfConfig& config, const Mat3& R_WI, const Vec3& p_WI_W,
                    const LegMeasurement (&legs)[kNumLegs], EkfState& state) {
  state.R_WI = orthonormalize(R_WI);
  state.p_WI_W = p_WI_W;
  state.v_WI_W.setZero();
  state.accel_bias_I.setZero();
  state.gyro_bias_I.setZero();
  state.P.setZero();
  auto set_block = [&state](int k, double std_dev) {
    state.P.block<3, 3>(k, k) = std_dev * std_dev * Mat3::Identity();
  };
  set_block(kRot, config.prior_rotation_rad);
  set_block(kPos, config.prior_position_m);
  set_block(kVel, config.prior_velocity_m_s);
  set_block(kAccelBias, config.prior_accel_bias_m_s2);
  set_block(kGyroBias, config.prior_gyro_bias_rad_s);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    state.in_contact[leg] = legs[leg].in_contact;
    if (legs[leg].in_contact) {
      reinitialize_contact(config, legs[leg], leg, state);
    } else {
      state.c_W[leg] = p_WI_W + state.R_WI * legs[leg].p_IC_I;
      set_swing_covariance(config, leg, state.P);
    }
  }
  state.qp_warm_start = qp::QpActiveSet<6, 0>{};
  state.initialized = true;
}

bool ekf_diverged(const EkfConfig& config, const EkfState& s) {
  if (!all_finite(s.R_WI) || !all_finite(s.p_WI_W) || !all_finite(s.v_WI_W) || !all_finite(s.accel_bias_I) ||
      !all_finite(s.gyro_bias_I) || !all_finite(s.c_W[0]) || !all_finite(s.c_W[1]) || !all_finite(s.P)) {
    return true;
  }
  const double limits[3] = {config.divergence_rotation_std_rad, config.divergence_position_std_m,
                            config.divergence_velocity_std_m_s};
  const int blocks[3] = {kRot, kPos, kVel};
  for (int b = 0; b < 3; ++b) {
    for (int i = 0; i < 3; ++i) {
      const double variance = s.P(blocks[b] + i, blocks[b] + i);
      if (!(variance >= 0.0) || variance > limits[b] * limits[b]) return true;
    }
  }
  return false;
}

// Error-state transition of the discretised est_model (first order in Δt, exact rotation):
//   δθ⁺ = Λ(ωΔt)ᵀ δθ − Δt δb_ω
//   δv⁺ = δv − Δt R [a_I]× δθ − Δt R δb_a
//   δp⁺ = δp + Δt δv − ½Δt² R [a_I]× δθ − ½Δt² R δb_a
// with a_I = ã − b_a. Process noise: white gyro/accel noise integrated over Δt, bias and contact
// random walks.
EkfStatus ekf_propagate(const EkfConfig& config, const ImuMeasurement& imu, double dt_s, EkfState& s,
                        EkfWorkspace& w) {
  if (!s.initialized) return EkfStatus::kNotInitialized;
  if (!all_finite(imu.gyro_rad_s) || !all_finite(imu.accel_m_s2) || !std::isfinite(dt_s)) {
    ++s.counters.rejected_inputs;
    return EkfStatus::kRejectedInput;
  }
  const double dt = std::fmin(config.max_dt_s, std::fmax(config.min_dt_s, dt_s));
  const Vec3 w_I = imu.gyro_rad_s - s.gyro_bias_I;
  const Vec3 a_I = imu.accel_m_s2 - s.accel_bias_I;
  const Mat3 R = s.R_WI;
  const Vec3 a_W = R * a_I + Vec3(0.0, 0.0, -config.gravity_m_s2);
  const Mat3 dR = so3_exp(w_I * dt);

  s.p_WI_W += s.v_WI_W * dt + 0.5 * dt * dt * a_W;
  s.v_WI_W += a_W * dt;
  s.R_WI = orthonormalize(R * dR);

  const Mat3 I3 = Mat3::Identity();
  const Mat3 Ra = R * skew(a_I);
  w.F.setIdentity();
  w.F.block<3, 3>(kRot, kRot) = dR.transpose();
  w.F.block<3, 3>(kRot, kGyroBias) = -dt * I3;
  w.F.block<3, 3>(kVel, kRot) = -dt * Ra;
  w.F.block<3, 3>(kVel, kAccelBias) = -dt * R;
  w.F.block<3, 3>(kPos, kRot) = -0.5 * dt * dt * Ra;
  w.F.block<3, 3>(kPos, kVel) = dt * I3;
  w.F.block<3, 3>(kPos, kAccelBias) = -0.5 * dt * dt * R;

  w.FP.noalias() = w.F.lazyProduct(s.P);
  s.P.noalias() = w.FP.lazyProduct(w.F.transpose());

  const double g2 = config.gyro_noise_density * config.gyro_noise_density;
  const double a2 = config.accel_noise_density * config.accel_noise_density;
  s.P.block<3, 3>(kRot, kRot) += g2 * dt * I3;
  s.P.block<3, 3>(kVel, kVel) += a2 * dt * I3;
  s.P.block<3, 3>(kPos, kPos) += a2 * dt * dt * dt / 3.0 * I3;
  s.P.block<3, 3>(kPos, kVel) += a2 * dt * dt / 2.0 * I3;
  s.P.block<3, 3>(kVel, kPos) += a2 * dt * dt / 2.0 * I3;
  s.P.block<3, 3>(kAccelBias, kAccelBias) += config.accel_bias_walk * config.accel_bias_walk * dt * I3;
  s.P.block<3, 3>(kGyroBias, kGyroBias) += config.gyro_bias_walk * config.gyro_bias_walk * dt * I3;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (s.in_contact[leg]) {
      const int k = contact_index(leg);
      s.P.block<3, 3>(k, k) += config.contact_walk * config.contact_walk * dt * I3;
    } else {
      set_swing_covariance(config, leg, s.P);
    }
  }
  symmetrize(s.P);
  ++s.counters.propagations;
  if (ekf_diverged(config, s)) {
    ++s.counters.divergences;
    return EkfStatus::kDiverged;
  }
  return EkfStatus::kOk;
}

EkfStatus ekf_update(const EkfConfig& config, const ImuMeasurement& imu, const LegMeasurement (&legs)[kNumLegs],
                     EkfState& s, EkfWorkspace& w, EkfUpdateReport* report) {
  if (!s.initialized) return EkfStatus::kNotInitialized;
  if (!all_finite(imu.gyro_rad_s) || !leg_finite(legs[0]) || !leg_finite(legs[1])) {
    ++s.counters.rejected_inputs;
    return EkfStatus::kRejectedInput;
  }
  EkfUpdateReport local_report;
  EkfUpdateReport& r = report != nullptr ? *report : local_report;
  r = EkfUpdateReport{};

  // Contact bookkeeping: touchdown re-initialises the point, a lifted leg forgets it.
  bool touchdown[kNumLegs] = {false, false};
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (legs[leg].in_contact && !s.in_contact[leg]) {
      reinitialize_contact(config, legs[leg], leg, s);
      touchdown[leg] = true;
      ++s.counters.touchdowns;
    } else if (!legs[leg].in_contact) {
      s.c_W[leg] = s.p_WI_W + s.R_WI * legs[leg].p_IC_I;  // kept for display only
      set_swing_covariance(config, leg, s.P);
    }
    s.in_contact[leg] = legs[leg].in_contact;
  }

  // Measurement rows (unused rows stay zero with unit variance: they change nothing).
  w.H.setZero();
  w.y.setZero();
  w.Rm.setIdentity();
  const Mat3 Rt = s.R_WI.transpose();
  const Vec3 w_I = imu.gyro_rad_s - s.gyro_bias_I;
  const double sp2 = config.kinematic_position_std_m * config.kinematic_position_std_m;
  const double sv2 = config.kinematic_velocity_std_m_s * config.kinematic_velocity_std_m_s;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!legs[leg].in_contact) continue;
    const int row = 6 * leg;
    const LegMeasurement& m = legs[leg];
    const Vec3 d_I = Rt * (s.c_W[leg] - s.p_WI_W);
    w.y.segment<3>(row) = m.p_IC_I - d_I;
    w.H.block<3, 3>(row, kRot) = skew(d_I);
    w.H.block<3, 3>(row, kPos) = -Rt;
    w.H.block<3, 3>(row, contact_index(leg)) = Rt;
    const Vec3 v_I = Rt * s.v_WI_W;
    w.y.segment<3>(row + 3) = -m.v_joint_I - (v_I + w_I.cross(m.p_IC_I));
    w.H.block<3, 3>(row + 3, kRot) = skew(v_I);
    w.H.block<3, 3>(row + 3, kVel) = Rt;
    w.H.block<3, 3>(row + 3, kGyroBias) = skew(m.p_IC_I);
    w.Rm.block<3, 3>(row, row) = m.position_cov + sp2 * Mat3::Identity();
    w.Rm.block<3, 3>(row + 3, row + 3) = m.velocity_cov + sv2 * Mat3::Identity();
  }

  w.PHt.noalias() = s.P.lazyProduct(w.H.transpose());
  w.S.noalias() = w.H.lazyProduct(w.PHt);
  w.S += w.Rm;

  // Innovation gate per leg (chi-square on the leg's 6 innovations).
  int legs_used = 0;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (!legs[leg].in_contact) continue;
    const int row = 6 * leg;
    const Eigen::Matrix<double, 6, 6> S_leg = w.S.block<6, 6>(row, row);
    const Eigen::Matrix<double, 6, 1> y_leg = w.y.segment<6>(row);
    Eigen::Matrix<double, 6, 1> S_inv_y = y_leg;
    const double chi2 = spd_solve<6, 1>(S_leg, S_inv_y) ? y_leg.dot(S_inv_y) : kInf;
    r.leg_chi2[leg] = chi2;
    if (chi2 > config.gate_chi2 || touchdown[leg]) {
      // A touchdown's measurement is what the point was just set from: it carries no news.
      if (!touchdown[leg]) ++s.counters.gated_legs;
      w.H.block<6, kErrorDim>(row, 0).setZero();
      w.y.segment<6>(row).setZero();
      w.PHt.block<kErrorDim, 6>(0, row).setZero();
      w.S.block<6, kMeasurementDim>(row, 0).setZero();
      w.S.block<kMeasurementDim, 6>(0, row).setZero();
      w.S.block<6, 6>(row, row).setIdentity();
      w.Rm.block<6, kMeasurementDim>(row, 0).setZero();
      w.Rm.block<kMeasurementDim, 6>(0, row).setZero();
      w.Rm.block<6, 6>(row, row).setIdentity();
      continue;
    }
    r.leg_used[leg] = true;
    ++legs_used;
  }
  if (legs_used == 0) return EkfStatus::kOk;

  // K = P Hᵀ S⁻¹, from S Kᵀ = (P Hᵀ)ᵀ (S symmetric).
  w.Kt = w.PHt.transpose();
  if (!spd_solve<kMeasurementDim, kErrorDim>(w.S, w.Kt)) {
    ++s.counters.rejected_inputs;
    return EkfStatus::kRejectedInput;
  }
  w.K = w.Kt.transpose();
  w.dx.noalias() = w.K.lazyProduct(w.y);
  r.unconstrained_dx = w.dx;

  // Covariance (Joseph form keeps P symmetric positive definite under rounding).
  w.I_KH.setIdentity();
  w.I_KH.noalias() -= w.K.lazyProduct(w.H);
  w.tmp.noalias() = w.I_KH.lazyProduct(s.P);
  s.P.noalias() = w.tmp.lazyProduct(w.I_KH.transpose());
  const Eigen::Matrix<double, kErrorDim, kMeasurementDim> KR = w.K.lazyProduct(w.Rm);
  s.P.noalias() += KR.lazyProduct(w.K.transpose());
  symmetrize(s.P);

  // Drift bound of eq. (contactcons) on the legs that stayed in contact.
  qp::QpProblem<6, 0>& qp_p = w.qp_problem;
  bool violated = false;
  for (int leg = 0; leg < kNumLegs; ++leg) {
    Vec3 lo = Vec3::Constant(-kInf);
    Vec3 hi = Vec3::Constant(kInf);
    const double force = legs[leg].force_norm_N;
    if (config.drift_constraint && r.leg_used[leg] && force > kMinDriftForce_N) {
      drift_bounds(config, force, lo, hi);
      if (config.drift_reference == EkfConfig::DriftReference::kTouchdown) {
        // δc = Δc − (c⁻ − c_touchdown): the box shifted by the displacement already made.
        const Vec3 made = s.c_W[leg] - s.c_touchdown_W[leg];
        lo -= made;
        hi -= made;
      }
    }
    const Vec3 d = w.dx.segment<3>(contact_index(leg));
    for (int i = 0; i < 3; ++i) {
      if (d(i) < lo(i) || d(i) > hi(i)) violated = true;
    }
    qp_p.lower.segment<3>(3 * leg) = lo;
    qp_p.upper.segment<3>(3 * leg) = hi;
  }
  if (violated) {
    const Eigen::Matrix<double, 6, 6> Sigma_SS = s.P.block<6, 6>(contact_index(0), contact_index(0));
    const Eigen::Matrix<double, 6, 1> dx_S = w.dx.segment<6>(contact_index(0));
    bool solved = false;
    qp_p.H.setIdentity();
    if (spd_solve<6, 6>(Sigma_SS, qp_p.H)) {
      qp_p.g = -qp_p.H * dx_S;
      const qp::QpStatus status =
          qp::solve_qp(qp_p, config.qp, &s.qp_warm_start, w.qp_workspace, w.qp_solution);
      if (status == qp::QpStatus::kOptimal) {
        s.qp_warm_start = w.qp_solution.active_set;
        // Free coordinates at their conditional optimum given the constrained contact step.
        const Eigen::Matrix<double, 6, 1> shift = qp_p.H * (w.qp_solution.x - dx_S);  // Σ_SS⁻¹ (·)
        const Eigen::Matrix<double, kErrorDim, 6> Sigma_xS = s.P.block<kErrorDim, 6>(0, contact_index(0));
        w.dx.noalias() += Sigma_xS.lazyProduct(shift);
        w.dx.segment<6>(contact_index(0)) = w.qp_solution.x;  // exactly on the bounds
        solved = true;
      }
    }
    if (solved) {
      r.constrained = true;
      ++s.counters.constrained_updates;
    } else {
      ++s.counters.qp_failures;
    }
  }
  r.applied_dx = w.dx;

  // Inject the correction into the nominal state.
  s.R_WI = orthonormalize(s.R_WI * so3_exp(w.dx.segment<3>(kRot)));
  s.p_WI_W += w.dx.segment<3>(kPos);
  s.v_WI_W += w.dx.segment<3>(kVel);
  s.accel_bias_I += w.dx.segment<3>(kAccelBias);
  s.gyro_bias_I += w.dx.segment<3>(kGyroBias);
  for (int leg = 0; leg < kNumLegs; ++leg) {
    if (r.leg_used[leg]) s.c_W[leg] += w.dx.segment<3>(contact_index(leg));
  }
  ++s.counters.updates;
  if (ekf_diverged(config, s)) {
    ++s.counters.divergences;
    return EkfStatus::kDiverged;
  }
  return EkfStatus::kOk;
}

}  // namespace estimation
