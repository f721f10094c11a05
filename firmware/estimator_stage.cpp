#include "firmware/estimator_stage.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "algorithms/cassie/leg_geometry.hpp"
#include "algorithms/cassie/leg_kinematics.hpp"
#include "algorithms/estimation/contact_ekf.hpp"
#include "algorithms/estimation/leg_measurement.hpp"
#include "algorithms/estimation/so3.hpp"

namespace fw {

namespace {

const cassie::LegGeometry g_geometry[2] = {cassie::make_leg_geometry(cassie::LegSide::kLeft),
                                           cassie::make_leg_geometry(cassie::LegSide::kRight)};
const Eigen::Vector3d kImu_B_m = cassie::to_eigen(cassie::kImuSite_pelvis_m);
estimation::EkfConfig g_ekf_config{};  // EkfConfig's defaults unless a host tool configures
const estimation::LegMeasurementConfig kLegConfig{};

estimation::EkfState g_ekf;
estimation::EkfWorkspace g_workspace;
cassie::ContactClassifierState g_contact[2];
uint32_t g_last_source_tick = 0;
uint32_t g_runs_without_contact = 0;
EstimatorStats g_stats;
constexpr double kSourceTickPeriod_s = 1e-6 * hal::kSourceTickPeriod_us;

// The frame's drive/joint samples of one leg in the estimator's order.
estimation::LegSensors leg_sensors(const hal::SensorFrame& f, int leg) {
  estimation::LegSensors s{};
  for (int m = 0; m < cassie::kNumMotorsPerLeg; ++m) {
    const hal::DriveSample& d = f.drive[leg * cassie::kNumMotorsPerLeg + m];
    s.motor_position_rad[m] = d.position_rad;
    s.motor_velocity_rad_s[m] = d.velocity_rad_s;
    s.motor_torque_Nm[m] = d.torque_Nm;
  }
  const hal::JointSample& shin = f.joint[leg == 0 ? hal::kLeftShin : hal::kRightShin];
  const hal::JointSample& tarsus = f.joint[leg == 0 ? hal::kLeftTarsus : hal::kRightTarsus];
  s.shin_rad = shin.position_rad;
  s.shin_rate_rad_s = shin.velocity_rad_s;
  s.tarsus_rad = tarsus.position_rad;
  s.tarsus_rate_rad_s = tarsus.velocity_rad_s;
  return s;
}

void publish(const estimation::LegMeasurementResult (&legs)[2], const Eigen::Vector3d& w_I,
             const hal::SensorFrame& frame, Estimate& out) {
  const Eigen::Matrix3d& R = g_ekf.R_WI;  // IMU axes = pelvis axes: R_WB = R_WI
  const Eigen::Vector3d w_B = w_I;
  const Eigen::Vector3d p_WB = g_ekf.p_WI_W - R * kImu_B_m;
  const Eigen::Vector3d v_WB = g_ekf.v_WI_W - R * w_B.cross(kImu_B_m);
  const double yaw = std::atan2(R(1, 0), R(0, 0));
  const double c = std::cos(yaw), s = std::sin(yaw);
  const Eigen::Vector3d v_H(c * v_WB.x() + s * v_WB.y(), -s * v_WB.x() + c * v_WB.y(), v_WB.z());
  const Eigen::Quaterniond q_WB(R);
  out.q_WB_wxyz[0] = q_WB.w();
  out.q_WB_wxyz[1] = q_WB.x();
  out.q_WB_wxyz[2] = q_WB.y();
  out.q_WB_wxyz[3] = q_WB.z();
  for (int i = 0; i < 3; ++i) {
    out.p_WB_m[i] = p_WB(i);
    out.v_WB_W_m_s[i] = v_WB(i);
    out.v_WB_H_m_s[i] = v_H(i);
    out.w_WB_B_rad_s[i] = w_B(i);
  }
  for (int leg = 0; leg < 2; ++leg) {
    out.contact[leg] = legs[leg].ekf.in_contact;
    out.axial_force_N[leg] = legs[leg].axial_force_N;
    for (int i = 0; i < 3; ++i) out.grf_B_N[leg][i] = legs[leg].grf_P_N(i);
  }
  out.source_sequence = frame.sequence;
  out.source_tick = frame.source_tick;
  out.valid = true;
}

}  // namespace

void imu_accumulate(ImuAccumulator& acc, const hal::ImuSample& imu) {
  for (int i = 0; i < 3; ++i) {
    acc.gyro_sum_rad_s[i] += imu.w_WI_I_rad_s[i];
    acc.accel_sum_m_s2[i] += imu.a_I_m_s2[i];
  }
  ++acc.count;
}

void estimator_reset() {
  g_ekf = estimation::EkfState{};
  for (cassie::ContactClassifierState& c : g_contact) cassie::contact_classifier_reset(&c);
  g_last_source_tick = 0;
  g_runs_without_contact = 0;
}

const EstimatorStats& estimator_stats() { return g_stats; }

void estimator_configure(const estimation::EkfConfig& config) { g_ekf_config = config; }
const estimation::EkfConfig& estimator_config() { return g_ekf_config; }

EstimatorResult estimator_run(const hal::SensorFrame& frame, ImuAccumulator& acc, Estimate& out) {
  if (acc.count == 0) return EstimatorResult::kWaiting;  // no new IMU sample since the last run
  // The time step is the frames' tick count (sensor_frame.hpp), never a clock reading.
  const uint32_t ticks = frame.source_tick - g_last_source_tick;  // mod 2^32
  if (g_ekf.initialized) {
    if (ticks == 0) {  // the same sample again: no time has passed, nothing to estimate
      acc = ImuAccumulator{};
      ++g_stats.repeated_frames;
      return EstimatorResult::kWaiting;
    }
    if (ticks > kMaxBridgedTicks) {
      // A gap longer than the firmware's stale-frame limit (or a source whose count went back):
      // no prediction over it is worth keeping, so start again from this frame.
      ++g_stats.gap_restarts;
      estimator_reset();
    } else if (ticks > acc.count) {
      g_stats.lost_frame_ticks += ticks - acc.count;
    }
  }
  estimation::ImuMeasurement imu;
  for (int i = 0; i < 3; ++i) {
    imu.gyro_rad_s(i) = acc.gyro_sum_rad_s[i] / acc.count;
    imu.accel_m_s2(i) = acc.accel_sum_m_s2[i] / acc.count;
  }
  acc = ImuAccumulator{};
  ++g_stats.runs;

  const double* q = frame.imu.q_WI_wxyz;
  const Eigen::Matrix3d R_WI = cassie::rotation_from_quaternion(q[0], q[1], q[2], q[3]);
  const Eigen::Vector3d gravity_I = R_WI.transpose() * Eigen::Vector3d(0.0, 0.0, -g_ekf_config.gravity_m_s2);
  estimation::LegMeasurementResult legs[2];
  estimation::LegMeasurement measurements[2];
  for (int leg = 0; leg < 2; ++leg) {
    legs[leg] = estimation::measure_leg(g_geometry[leg], kLegConfig, kImu_B_m, leg_sensors(frame, leg), gravity_I,
                                        &g_contact[leg]);
    if (legs[leg].status == estimation::LegMeasurementStatus::kHeelSpringFailed) ++g_stats.heel_spring_failures;
    if (legs[leg].status == estimation::LegMeasurementStatus::kGrfFailed) ++g_stats.grf_failures;
    measurements[leg] = legs[leg].ekf;
    // Without a kinematic solution there is nothing to measure this tick: treat as lifted.
    if (legs[leg].status == estimation::LegMeasurementStatus::kHeelSpringFailed) measurements[leg].in_contact = false;
  }

  if (!g_ekf.initialized) {
    // Start with the IMU's attitude and the lower ankle on the ground (z = 0), at x = y = 0.
    double lowest = 0.0;
    for (int leg = 0; leg < 2; ++leg) lowest = std::fmin(lowest, (R_WI * measurements[leg].p_IC_I).z());
    estimation::ekf_initialize(g_ekf_config, R_WI, Eigen::Vector3d(0.0, 0.0, -lowest), measurements, g_ekf);
    ++g_stats.initializations;
    g_last_source_tick = frame.source_tick;
    publish(legs, imu.gyro_rad_s, frame, out);
    return EstimatorResult::kOk;
  }

  const double dt = kSourceTickPeriod_s * static_cast<double>(ticks);
  g_last_source_tick = frame.source_tick;
  const uint32_t gated_before = g_ekf.counters.gated_legs;
  const uint32_t constrained_before = g_ekf.counters.constrained_updates;
  const uint32_t touchdowns_before = g_ekf.counters.touchdowns;
  estimation::EkfStatus status = estimation::ekf_propagate(g_ekf_config, imu, dt, g_ekf, g_workspace);
  if (status == estimation::EkfStatus::kOk) {
    status = estimation::ekf_update(g_ekf_config, imu, measurements, g_ekf, g_workspace);
  }
  g_stats.gated_legs += g_ekf.counters.gated_legs - gated_before;
  g_stats.constrained_updates += g_ekf.counters.constrained_updates - constrained_before;
  g_stats.touchdowns += g_ekf.counters.touchdowns - touchdowns_before;
  g_runs_without_contact = measurements[0].in_contact || measurements[1].in_contact ? 0 : g_runs_without_contact + 1;
  if (status == estimation::EkfStatus::kDiverged && g_runs_without_contact >= kNoContactRuns) {
    // Without contacts only a non-finite state is a divergence (EstimatorResult::kNoContactReset).
    estimation::EkfConfig finite_only = g_ekf_config;
    finite_only.divergence_position_std_m = finite_only.divergence_velocity_std_m_s =
        finite_only.divergence_rotation_std_rad = HUGE_VAL;
    if (!estimation::ekf_diverged(finite_only, g_ekf)) {
      ++g_stats.no_contact_resets;
      estimator_reset();  // re-initialised from the next frame
      out.valid = false;
      return EstimatorResult::kNoContactReset;
    }
  }
  if (status == estimation::EkfStatus::kDiverged) {
    ++g_stats.divergences;
    estimator_reset();  // re-initialised from the next frame
    out.valid = false;
    return EstimatorResult::kDiverged;
  }
  if (status == estimation::EkfStatus::kRejectedInput) {
    ++g_stats.rejected_inputs;
    return EstimatorResult::kRejected;
  }
  publish(legs, imu.gyro_rad_s - g_ekf.gyro_bias_I, frame, out);
  return EstimatorResult::kOk;
}

}  // namespace fw
