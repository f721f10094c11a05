// The contact-aided EKF on synthetic data generated from a known trajectory: pelvis (IMU) motion
// with alternating foot contacts, consistent IMU and kinematic measurements with noise and
// biases. Checks the accuracy targets, the drift constraint, the QP reduction against
// the full QP of the paper, and the bad-input paths.
#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <random>

#include "algorithms/estimation/contact_ekf.hpp"
#include "algorithms/estimation/so3.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using estimation::Mat3;
using estimation::Vec3;

constexpr double kDt = 0.002;  // 500 Hz
constexpr double kTwoPi = 2.0 * M_PI;
const Vec3 kGravity(0.0, 0.0, -9.81);

Mat3 rotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

// The true IMU trajectory: swaying and bobbing like stepping in place.
struct Truth {
  static Vec3 p(double t) {
    return {0.03 * std::sin(kTwoPi * 0.5 * t), 0.04 * std::sin(kTwoPi * 1.25 * t),
            0.85 + 0.015 * std::sin(kTwoPi * 2.5 * t)};
  }
  static Vec3 v(double t) {
    return {0.03 * kTwoPi * 0.5 * std::cos(kTwoPi * 0.5 * t), 0.04 * kTwoPi * 1.25 * std::cos(kTwoPi * 1.25 * t),
            0.015 * kTwoPi * 2.5 * std::cos(kTwoPi * 2.5 * t)};
  }
  static Vec3 a(double t) {
    const double w1 = kTwoPi * 0.5, w2 = kTwoPi * 1.25, w3 = kTwoPi * 2.5;
    return {-0.03 * w1 * w1 * std::sin(w1 * t), -0.04 * w2 * w2 * std::sin(w2 * t),
            -0.015 * w3 * w3 * std::sin(w3 * t)};
  }
  static Mat3 R(double t) {
    return rotation(0.03 * std::sin(kTwoPi * 1.25 * t), 0.04 * std::sin(kTwoPi * 0.8 * t + 0.3),
                    0.1 * std::sin(kTwoPi * 0.2 * t));
  }
  // Body angular velocity by a central difference of R (error ~1e-10 rad/s).
  static Vec3 w(double t) {
    const double h = 1e-5;
    return estimation::so3_log(R(t - h).transpose() * R(t + h)) / (2.0 * h);
  }
};

// Stepping in place with a 0.8 s cycle: left stance [0, 0.45), right stance [0.4, 0.85).
bool in_stance(int leg, double t) {
  const double phase = std::fmod(t + (leg == 1 ? 0.4 : 0.0), 0.8);
  return phase < 0.45;
}
int step_index(int leg, double t) { return static_cast<int>(std::floor((t + (leg == 1 ? 0.4 : 0.0)) / 0.8)); }
Vec3 foot_position(int leg, double t) {
  const int k = step_index(leg, t);
  return {0.01 * std::sin(1.7 * k), (leg == 0 ? 0.1 : -0.1) + 0.005 * std::cos(2.3 * k), 0.0};
}

struct SyntheticRun {
  bool drift_constraint = false;
  estimation::EkfConfig::DriftReference drift_reference = estimation::EkfConfig{}.drift_reference;
  double drift_up_Nm = 0.0;  // u of the reference in use
  double seconds = 60.0;
  double stance_rise_rate_m_s = 0.0;  // kinematic error: the foot appears to rise during stance
  // Results.
  double velocity_rms = 0.0, roll_pitch_rms_deg = 0.0, height_error_end = 0.0;
  Vec3 gyro_bias_error = Vec3::Zero(), accel_bias_error = Vec3::Zero();
  double worst_stance_rise_m = -1.0;  // max over stances of c_z(lift-off) − c_z(touchdown)
  estimation::EkfCounters counters;
};

const Vec3 kGyroBias(0.002, -0.003, 0.001);
const Vec3 kAccelBias(0.05, -0.04, 0.08);

estimation::EkfState g_state;
estimation::EkfWorkspace g_workspace;

void run_synthetic(SyntheticRun& run) {
  g_state = estimation::EkfState{};  // counters too: each run reports its own
  estimation::EkfConfig config;
  config.drift_constraint = run.drift_constraint;
  config.drift_reference = run.drift_reference;
  config.drift_up_Nm = config.drift_touchdown_up_Nm = run.drift_up_Nm;
  std::mt19937_64 rng(42);
  std::normal_distribution<double> n01(0.0, 1.0);
  auto noise3 = [&](double sigma) { return Vec3(sigma * n01(rng), sigma * n01(rng), sigma * n01(rng)); };
  const double gyro_sigma = config.gyro_noise_density / std::sqrt(kDt);
  const double accel_sigma = config.accel_noise_density / std::sqrt(kDt);
  const double f_sigma = 1e-3, v_sigma = 0.01;

  auto measure_legs = [&](double t, estimation::LegMeasurement (&legs)[2]) {
    const Mat3 R = Truth::R(t);
    const Vec3 p = Truth::p(t), v = Truth::v(t), w = Truth::w(t);
    for (int leg = 0; leg < 2; ++leg) {
      estimation::LegMeasurement& m = legs[leg];
      m.in_contact = in_stance(leg, t);
      // In swing the foot is somewhere below the hip; only stance measurements are used.
      const Vec3 c = m.in_contact ? foot_position(leg, t) : Vec3(p.x(), p.y() + (leg == 0 ? 0.1 : -0.1), 0.1);
      const Vec3 f_true = R.transpose() * (c - p);
      double rise = 0.0;
      if (m.in_contact) {
        const double since_touchdown = std::fmod(t + (leg == 1 ? 0.4 : 0.0), 0.8);
        rise = run.stance_rise_rate_m_s * since_touchdown;
      }
      m.p_IC_I = f_true + noise3(f_sigma) + R.transpose() * Vec3(0.0, 0.0, rise);
      m.v_joint_I = -(R.transpose() * v + w.cross(f_true)) + noise3(v_sigma);
      m.position_cov = f_sigma * f_sigma * Mat3::Identity();
      m.velocity_cov = v_sigma * v_sigma * Mat3::Identity();
      m.force_norm_N = m.in_contact ? 160.0 : 0.0;
    }
  };

  estimation::LegMeasurement legs[2];
  measure_legs(0.0, legs);
  estimation::ekf_initialize(config, Truth::R(0.0), Truth::p(0.0), legs, g_state);
  g_state.v_WI_W = Truth::v(0.0);

  double sum_v2 = 0.0, sum_rp2 = 0.0;
  int samples = 0;
  // A leg in stance at the start touched down where the initialisation put its contact.
  double touchdown_z[2] = {g_state.c_W[0].z(), g_state.c_W[1].z()};
  double last_contact_z[2] = {touchdown_z[0], touchdown_z[1]};
  bool was_in_contact[2] = {legs[0].in_contact, legs[1].in_contact};
  const int steps = static_cast<int>(run.seconds / kDt);
  for (int k = 0; k < steps; ++k) {
    const double t = k * kDt;
    estimation::ImuMeasurement imu;
    const Mat3 R = Truth::R(t);
    imu.gyro_rad_s = Truth::w(t) + kGyroBias + noise3(gyro_sigma);
    imu.accel_m_s2 = R.transpose() * (Truth::a(t) - kGravity) + kAccelBias + noise3(accel_sigma);
    CHECK(estimation::ekf_propagate(config, imu, kDt, g_state, g_workspace) == estimation::EkfStatus::kOk);
    const double t1 = t + kDt;
    measure_legs(t1, legs);
    estimation::ImuMeasurement imu1 = imu;
    imu1.gyro_rad_s = Truth::w(t1) + kGyroBias + noise3(gyro_sigma);
    CHECK(estimation::ekf_update(config, imu1, legs, g_state, g_workspace) == estimation::EkfStatus::kOk);

    for (int leg = 0; leg < 2; ++leg) {
      if (legs[leg].in_contact && !was_in_contact[leg]) touchdown_z[leg] = g_state.c_W[leg].z();
      if (!legs[leg].in_contact && was_in_contact[leg]) {
        run.worst_stance_rise_m = std::fmax(run.worst_stance_rise_m, last_contact_z[leg] - touchdown_z[leg]);
      }
      if (legs[leg].in_contact) last_contact_z[leg] = g_state.c_W[leg].z();
      was_in_contact[leg] = legs[leg].in_contact;
    }
    if (t1 > 1.0) {
      sum_v2 += (g_state.v_WI_W - Truth::v(t1)).squaredNorm();
      // Roll/pitch error: the tilt between the true and estimated gravity directions (yaw is
      // unobservable for this filter and excluded).
      const Vec3 z_true = Truth::R(t1).transpose() * Vec3::UnitZ();
      const Vec3 z_est = g_state.R_WI.transpose() * Vec3::UnitZ();
      const double tilt = std::acos(std::fmin(1.0, z_true.dot(z_est)));
      sum_rp2 += tilt * tilt;
      ++samples;
    }
  }
  const double t_end = steps * kDt;
  run.velocity_rms = std::sqrt(sum_v2 / samples);
  run.roll_pitch_rms_deg = std::sqrt(sum_rp2 / samples) * 180.0 / M_PI;
  run.height_error_end = g_state.p_WI_W.z() - Truth::p(t_end).z();
  run.gyro_bias_error = g_state.gyro_bias_I - kGyroBias;
  run.accel_bias_error = g_state.accel_bias_I - kAccelBias;
  run.counters = g_state.counters;
}

}  // namespace

TEST_GROUP(ContactEkf){};

TEST(ContactEkf, MeetsAccuracyTargetsOnSixtySecondsOfSyntheticStepping) {
  SyntheticRun run;
  run.drift_constraint = std::getenv("EKF_DRIFT") != nullptr;  // default: EkfConfig's (off)
#if defined(__SANITIZE_ADDRESS__)
  run.seconds = 20.0;  // the sanitized build checks the same code on a third of the data
#endif
  run_synthetic(run);
  std::printf("\n  EKF %.0f s: velocity RMS %.4f m/s, roll/pitch RMS %.3f deg, height error %.4f m, "
              "gyro bias error (%.1e, %.1e, %.1e) rad/s, accel bias error z %.3f m/s^2, constrained updates %u, "
              "gated %u\n",
              run.seconds, run.velocity_rms, run.roll_pitch_rms_deg, run.height_error_end, run.gyro_bias_error.x(),
              run.gyro_bias_error.y(), run.gyro_bias_error.z(), run.accel_bias_error.z(),
              run.counters.constrained_updates, run.counters.gated_legs);
  CHECK(run.velocity_rms < 0.03);
  CHECK(run.roll_pitch_rms_deg < 0.5);
  CHECK(std::fabs(run.height_error_end) < 0.01);
  // Biases converge: gyro bias to well below its true size, accelerometer z bias likewise.
  // Roll and pitch gyro biases converge to a few % of their size; the yaw-rate bias is only weakly
  // observable (yaw itself is not) and is not required to.
  CHECK(std::fabs(run.gyro_bias_error.x()) < 0.1 * std::fabs(kGyroBias.x()));
  CHECK(std::fabs(run.gyro_bias_error.y()) < 0.1 * std::fabs(kGyroBias.y()));
  CHECK(std::fabs(run.accel_bias_error.z()) < 0.3 * std::fabs(kAccelBias.z()));
  UNSIGNED_LONGS_EQUAL(0, run.counters.qp_failures);
}

TEST(ContactEkf, DriftConstraintStopsTheStanceFootRisingWhereTheUnconstrainedFilterDoesNot) {
  // Unmodelled compliance: during stance the kinematics report the foot rising at 2 cm/s. Per
  // update (the paper's form) the contact may not rise at all; from touchdown (the default) not
  // more than u/F̄ over the stance.
  SyntheticRun per_update, touchdown, unconstrained;
  per_update.seconds = touchdown.seconds = unconstrained.seconds = 8.0;
  per_update.stance_rise_rate_m_s = touchdown.stance_rise_rate_m_s = unconstrained.stance_rise_rate_m_s = 0.02;
  per_update.drift_constraint = touchdown.drift_constraint = true;
  per_update.drift_reference = estimation::EkfConfig::DriftReference::kPreviousUpdate;
  touchdown.drift_reference = estimation::EkfConfig::DriftReference::kTouchdown;
  touchdown.drift_up_Nm = estimation::EkfConfig{}.drift_touchdown_up_Nm;
  run_synthetic(per_update);
  run_synthetic(touchdown);
  run_synthetic(unconstrained);
  std::printf("\n  worst rise of a stance contact estimate: per update %.2e m, from touchdown %.2e m, "
              "unconstrained %.2e m (constrained updates %u / %u, QP failures %u / %u)\n",
              per_update.worst_stance_rise_m, touchdown.worst_stance_rise_m, unconstrained.worst_stance_rise_m,
              per_update.counters.constrained_updates, touchdown.counters.constrained_updates,
              per_update.counters.qp_failures, touchdown.counters.qp_failures);
  CHECK(per_update.worst_stance_rise_m <= 1e-12);  // eq. (contactcons): Δc_z ≤ 0 per update
  CHECK(touchdown.worst_stance_rise_m <= touchdown.drift_up_Nm / 160.0 + 1e-12);
  CHECK(unconstrained.worst_stance_rise_m > 2.0 * touchdown.drift_up_Nm / 160.0);
  CHECK(per_update.counters.constrained_updates > 0);
  CHECK(touchdown.counters.constrained_updates > 0);
}

// The drift bound's forms over 60 s of synthetic stepping (EKF_SECONDS to change): height error
// at the end and velocity RMS error, without it, per update (the paper's literal form) and from
// touchdown (with the paper's upper bound 0 and symmetric). One-sided forms ratchet the height
// down; the default (from touchdown, symmetric) must not.
TEST(ContactEkf, DriftBoundFromTouchdownDoesNotRatchetTheHeight) {
  const double seconds = std::getenv("EKF_SECONDS") != nullptr ? std::atof(std::getenv("EKF_SECONDS")) : 60.0;
  SyntheticRun off, per_update, touchdown, symmetric;
  off.seconds = per_update.seconds = touchdown.seconds = symmetric.seconds = seconds;
  per_update.drift_constraint = touchdown.drift_constraint = symmetric.drift_constraint = true;
  per_update.drift_reference = estimation::EkfConfig::DriftReference::kPreviousUpdate;
  touchdown.drift_reference = symmetric.drift_reference = estimation::EkfConfig::DriftReference::kTouchdown;
  symmetric.drift_up_Nm = estimation::EkfConfig{}.drift_touchdown_up_Nm;  // the default form
  touchdown.drift_up_Nm = 0.0;                                               // the paper's sign bound
  run_synthetic(off);
  run_synthetic(per_update);
  run_synthetic(touchdown);
  run_synthetic(symmetric);
  std::printf("\n  synthetic stepping %.0f s, height error at the end / velocity RMS / constrained updates:\n"
              "    no bound                              %+.4f m  %.4f m/s  %u\n"
              "    per update (paper)                    %+.4f m  %.4f m/s  %u\n"
              "    from touchdown, u = 0 (paper's sign)  %+.4f m  %.4f m/s  %u\n"
              "    from touchdown, u = b (default)       %+.4f m  %.4f m/s  %u\n",
              seconds, off.height_error_end, off.velocity_rms, off.counters.constrained_updates,
              per_update.height_error_end, per_update.velocity_rms, per_update.counters.constrained_updates,
              touchdown.height_error_end, touchdown.velocity_rms, touchdown.counters.constrained_updates,
              symmetric.height_error_end, symmetric.velocity_rms, symmetric.counters.constrained_updates);
  CHECK(per_update.height_error_end < -0.05);  // the ratchet this form avoids is real
  CHECK(symmetric.counters.constrained_updates > 0);  // the bound does act
  CHECK(std::fabs(symmetric.height_error_end) < 0.01);
  CHECK(symmetric.velocity_rms < 0.03);
  UNSIGNED_LONGS_EQUAL(0, symmetric.counters.qp_failures);
}

namespace {
// A mid-stance state and measurements for single-update tests.
void prepare_single_update(estimation::EkfConfig& config, estimation::LegMeasurement (&legs)[2],
                           estimation::ImuMeasurement& imu) {
  SyntheticRun run;
  run.seconds = 3.1;
  run_synthetic(run);
  const double t = 3.1;
  const Mat3 R = Truth::R(t);
  for (int leg = 0; leg < 2; ++leg) {
    legs[leg].in_contact = g_state.in_contact[leg];
    legs[leg].force_norm_N = 160.0;
    legs[leg].p_IC_I = R.transpose() * (foot_position(leg, t) - Truth::p(t));
    legs[leg].v_joint_I = -(R.transpose() * Truth::v(t) + Truth::w(t).cross(legs[leg].p_IC_I));
    legs[leg].position_cov = 1e-6 * Mat3::Identity();
    legs[leg].velocity_cov = 1e-4 * Mat3::Identity();
  }
  imu.gyro_rad_s = Truth::w(t) + kGyroBias;
  imu.accel_m_s2 = R.transpose() * (Truth::a(t) - kGravity) + kAccelBias;
  config = estimation::EkfConfig{};
}

constexpr estimation::EkfConfig::DriftReference kReferences[] = {
    estimation::EkfConfig::DriftReference::kPreviousUpdate, estimation::EkfConfig::DriftReference::kTouchdown};

// prepare_single_update with the drift bound on, from `reference`.
void prepare_bounded_update(estimation::EkfConfig::DriftReference reference, estimation::EkfConfig& config,
                            estimation::LegMeasurement (&legs)[2], estimation::ImuMeasurement& imu) {
  prepare_single_update(config, legs, imu);
  config.drift_constraint = true;
  config.drift_reference = reference;
}

// The paper's QP over the whole 21-dimensional correction, built from the prior covariance and the
// H, y, R the filter used (left in the workspace), solved by the general QP solver:
//   min δxᵀ(P⁻¹ + HᵀR⁻¹H)δx − 2 yᵀR⁻¹H δx  s.t. eq. (contactcons) on the legs the update used.
estimation::ErrorVector full_qp_correction(const estimation::EkfConfig& config, const estimation::EkfState& prior,
                                           const estimation::LegMeasurement (&legs)[2],
                                           const estimation::EkfUpdateReport& report) {
  const estimation::Covariance& P_prior = prior.P;
  static qp::QpProblem<21, 0> full;
  static qp::QpWorkspace<21, 0> full_workspace;
  static qp::QpSolution<21, 0> full_solution;
  const Eigen::Matrix<double, 12, 21> H = g_workspace.H;
  const Eigen::Matrix<double, 12, 1> y = g_workspace.y;
  const Eigen::Matrix<double, 12, 12> Rm = g_workspace.Rm;
  const estimation::Covariance P_inv = P_prior.llt().solve(estimation::Covariance::Identity());
  const Eigen::Matrix<double, 12, 12> R_inv = Rm.llt().solve(Eigen::Matrix<double, 12, 12>::Identity());
  full.H = P_inv + H.transpose() * R_inv * H;
  full.g = -(H.transpose() * R_inv * y);
  full.lower.setConstant(-std::numeric_limits<double>::infinity());
  full.upper.setConstant(std::numeric_limits<double>::infinity());
  for (int leg = 0; leg < 2; ++leg) {
    if (!report.leg_used[leg]) continue;
    const int k = estimation::contact_index(leg);
    const double F = legs[leg].force_norm_N;
    const bool touchdown = config.drift_reference == estimation::EkfConfig::DriftReference::kTouchdown;
    const double a = touchdown ? config.drift_touchdown_a_Nm : config.drift_a_Nm;
    const double b = touchdown ? config.drift_touchdown_b_Nm : config.drift_b_Nm;
    const double u = touchdown ? config.drift_touchdown_up_Nm : config.drift_up_Nm;
    // Box on c⁺ − c_ref; as a box on δc = c⁺ − c⁻ it moves by c_ref − c⁻ (zero per update).
    const Vec3 shift = touchdown ? Vec3(prior.c_touchdown_W[leg] - prior.c_W[leg]) : Vec3::Zero();
    full.lower.segment<3>(k) = Vec3(-a / F, -a / F, -b / F) + shift;
    full.upper.segment<3>(k) = Vec3(a / F, a / F, u / F) + shift;
  }
  qp::QpConfig qp_config;
  CHECK(qp::solve_qp(full, qp_config, full_workspace, full_solution) == qp::QpStatus::kOptimal);
  return full_solution.x;
}
}  // namespace

TEST(ContactEkf, InactiveDriftBoundGivesExactlyTheEkfUpdate) {
  // With the bound on but not binding, the update must be the standard EKF update — and the
  // paper's full QP, solved independently, must agree with K y to rounding. Both references.
  for (const auto reference : kReferences) {
    estimation::EkfConfig config;
    estimation::LegMeasurement legs[2];
    estimation::ImuMeasurement imu;
    prepare_bounded_update(reference, config, legs, imu);
    // x, y and downward bounds far away
    config.drift_a_Nm = config.drift_b_Nm = config.drift_touchdown_a_Nm = config.drift_touchdown_b_Nm = 1e6;
    // From touchdown: a touchdown point 1 cm above the contact leaves the upper bound slack too.
    for (int leg = 0; leg < 2; ++leg) g_state.c_touchdown_W[leg] = g_state.c_W[leg] + Vec3(0.0, 0.0, 0.01);
    // Find a measurement whose unconstrained correction happens to satisfy the upper z bound (the
    // only one left): feet measured a little lower or higher, on copies of the same prior state.
    const estimation::EkfState prior = g_state;
    estimation::EkfUpdateReport report;
    bool found = false;
    for (int i = 0; i < 41 && !found; ++i) {
      estimation::LegMeasurement shifted[2] = {legs[0], legs[1]};
      for (estimation::LegMeasurement& m : shifted) m.p_IC_I.z() += 0.0005 * (i - 20);
      g_state = prior;
      CHECK(estimation::ekf_update(config, imu, shifted, g_state, g_workspace, &report) == estimation::EkfStatus::kOk);
      found = !report.constrained && (report.leg_used[0] || report.leg_used[1]);
    }
    CHECK_TEXT(found, "no offset gave a non-binding drift bound");
    CHECK(report.applied_dx == report.unconstrained_dx);
    const estimation::ErrorVector full = full_qp_correction(config, prior, legs, report);
    const double scale = report.unconstrained_dx.cwiseAbs().maxCoeff();
    CHECK((full - report.unconstrained_dx).cwiseAbs().maxCoeff() <= 1e-12 * (1.0 + scale));
  }
}

TEST(ContactEkf, ReducedQpMatchesThePapersFullQp) {
  // The update solves a 6-variable QP on the contact coordinates (see contact_ekf.hpp). Compare
  // with the paper's QP over the whole 21-dimensional correction, built directly from P⁻, H, R
  // and solved by the same QP solver: min δxᵀ(P⁻¹ + HᵀR⁻¹H)δx − 2 yᵀR⁻¹H δx, box on δc (per
  // update: the paper's; from touchdown: shifted by the displacement already made).
  for (const auto reference : kReferences) {
    estimation::EkfConfig config;
    estimation::LegMeasurement legs[2];
    estimation::ImuMeasurement imu;
    prepare_bounded_update(reference, config, legs, imu);
    legs[0].p_IC_I.z() += 0.004;  // a measured rise that the bound will clip
    legs[1].p_IC_I.z() += 0.004;
    // From touchdown the contact has already moved by noise: make that visible in the shift.
    for (int leg = 0; leg < 2; ++leg) g_state.c_touchdown_W[leg] += Vec3(0.001, -0.002, 0.0005);
    const estimation::EkfState prior = g_state;
    estimation::EkfUpdateReport report;
    CHECK(estimation::ekf_update(config, imu, legs, g_state, g_workspace, &report) == estimation::EkfStatus::kOk);
    CHECK(report.constrained);

    const estimation::ErrorVector full_x = full_qp_correction(config, prior, legs, report);
    const double difference = (full_x - report.applied_dx).cwiseAbs().maxCoeff();
    std::printf("\n  reduced vs full QP (%s): max |difference| %.2e (correction size %.2e)\n",
                reference == estimation::EkfConfig::DriftReference::kTouchdown ? "from touchdown" : "per update",
                difference, report.applied_dx.cwiseAbs().maxCoeff());
    CHECK(difference < 1e-9);
    // The stance contacts end inside the box around their reference.
    for (int leg = 0; leg < 2; ++leg) {
      if (!report.leg_used[leg]) continue;
      Vec3 lo, hi;
      estimation::drift_bounds(config, legs[leg].force_norm_N, lo, hi);
      const Vec3 ref = reference == estimation::EkfConfig::DriftReference::kTouchdown ? prior.c_touchdown_W[leg]
                                                                                       : prior.c_W[leg];
      const Vec3 moved = g_state.c_W[leg] - ref;
      for (int i = 0; i < 3; ++i) {
        CHECK(moved(i) >= lo(i) - 1e-12);
        CHECK(moved(i) <= hi(i) + 1e-12);
      }
    }
  }
}

TEST(ContactEkf, RejectsNonFiniteInputsWithoutTouchingTheState) {
  estimation::EkfConfig config;
  estimation::LegMeasurement legs[2];
  estimation::ImuMeasurement imu;
  prepare_single_update(config, legs, imu);
  const estimation::EkfState before = g_state;
  estimation::ImuMeasurement bad = imu;
  bad.gyro_rad_s.y() = std::nan("");
  CHECK(estimation::ekf_propagate(config, bad, kDt, g_state, g_workspace) == estimation::EkfStatus::kRejectedInput);
  CHECK(estimation::ekf_update(config, bad, legs, g_state, g_workspace) == estimation::EkfStatus::kRejectedInput);
  legs[1].p_IC_I.x() = std::numeric_limits<double>::infinity();
  CHECK(estimation::ekf_update(config, imu, legs, g_state, g_workspace) == estimation::EkfStatus::kRejectedInput);
  CHECK(estimation::ekf_propagate(config, imu, std::nan(""), g_state, g_workspace) ==
        estimation::EkfStatus::kRejectedInput);
  CHECK(g_state.P == before.P);
  CHECK(g_state.p_WI_W == before.p_WI_W);
  UNSIGNED_LONGS_EQUAL(before.counters.rejected_inputs + 4, g_state.counters.rejected_inputs);
}

TEST(ContactEkf, GatesAnOutlierLegMeasurement) {
  estimation::EkfConfig config;
  estimation::LegMeasurement legs[2];
  estimation::ImuMeasurement imu;
  prepare_single_update(config, legs, imu);
  const int stance = g_state.in_contact[0] ? 0 : 1;
  legs[stance].p_IC_I.x() += 0.5;  // a 0.5 m kinematic glitch
  const uint32_t gated = g_state.counters.gated_legs;
  estimation::EkfUpdateReport report;
  estimation::ekf_update(config, imu, legs, g_state, g_workspace, &report);
  CHECK_FALSE(report.leg_used[stance]);
  UNSIGNED_LONGS_EQUAL(gated + 1, g_state.counters.gated_legs);
}

TEST(ContactEkf, ReportsDivergence) {
  estimation::EkfConfig config;
  estimation::LegMeasurement legs[2];
  estimation::ImuMeasurement imu;
  prepare_single_update(config, legs, imu);
  g_state.P(estimation::kVel, estimation::kVel) = 1e6;
  CHECK(estimation::ekf_diverged(config, g_state));
  CHECK(estimation::ekf_propagate(config, imu, kDt, g_state, g_workspace) == estimation::EkfStatus::kDiverged);
  g_state.P(estimation::kVel, estimation::kVel) = 1e-3;
  g_state.v_WI_W.x() = std::nan("");
  CHECK(estimation::ekf_diverged(config, g_state));
}

TEST(ContactEkf, DoesNothingBeforeInitialisation) {
  estimation::EkfState fresh;
  estimation::EkfConfig config;
  estimation::LegMeasurement legs[2];
  estimation::ImuMeasurement imu;
  CHECK(estimation::ekf_propagate(config, imu, kDt, fresh, g_workspace) == estimation::EkfStatus::kNotInitialized);
  CHECK(estimation::ekf_update(config, imu, legs, fresh, g_workspace) == estimation::EkfStatus::kNotInitialized);
}
