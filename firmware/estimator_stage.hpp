#pragma once
// The estimator task's work (500 Hz): builds both legs' measurements from the newest valid sensor
// frame, runs the contact-aided EKF (algorithms/estimation/contact_ekf.hpp) on the IMU samples
// averaged since the previous run, and publishes the floating-base estimate for the controller.
// The filter's state, workspace and the contact classifiers are static here (no heap).
#include <cstdint>

#include "algorithms/estimation/contact_ekf.hpp"
#include "hal/sensor_frame.hpp"

namespace fw {

// The estimate the controller uses. W world, B pelvis, H heading frame (W rotated by the pelvis
// yaw about z: forward/left velocities independent of where the robot faces).
struct Estimate {
  double p_WB_m[3] = {0.0, 0.0, 0.0};
  double q_WB_wxyz[4] = {1.0, 0.0, 0.0, 0.0};
  double v_WB_W_m_s[3] = {0.0, 0.0, 0.0};
  double v_WB_H_m_s[3] = {0.0, 0.0, 0.0};
  double w_WB_B_rad_s[3] = {0.0, 0.0, 0.0};
  bool contact[2] = {false, false};    // left, right (75 N / 5 ms classifier)
  double grf_B_N[2][3] = {};           // ground on robot at each ankle, pelvis frame
  double axial_force_N[2] = {0.0, 0.0};
  uint32_t source_sequence = 0;        // sensor frame the estimate was made from
  uint32_t source_tick = 0;            // and its source tick (SensorFrame::source_tick)
  bool valid = false;
};

// The IMU samples accumulated by the input stage since the estimator's previous run.
struct ImuAccumulator {
  double gyro_sum_rad_s[3] = {0.0, 0.0, 0.0};
  double accel_sum_m_s2[3] = {0.0, 0.0, 0.0};
  uint32_t count = 0;
};
void imu_accumulate(ImuAccumulator& acc, const hal::ImuSample& imu);

struct EstimatorStats {
  uint32_t runs = 0;
  uint32_t initializations = 0;
  uint32_t rejected_inputs = 0;
  uint32_t gated_legs = 0;
  uint32_t constrained_updates = 0;
  uint32_t touchdowns = 0;         // contact points set from the kinematics at touchdown
  uint32_t divergences = 0;
  uint32_t heel_spring_failures = 0;
  uint32_t grf_failures = 0;
  uint32_t lost_frame_ticks = 0;   // source ticks bridged without a frame (propagated over, IMU held)
  uint32_t repeated_frames = 0;    // runs on a frame of the same tick as the previous run (skipped)
  uint32_t gap_restarts = 0;       // gaps beyond kMaxBridgedTicks: the filter started again
  uint32_t no_contact_resets = 0;  // covariance limit reached without contacts: re-initialised, no fault
};

// Time step (estimator_run): dt = (frame.source_tick − previous run's source_tick) × 500 µs, so
// the estimate depends on the frames only, not on when they arrived. Lost frames: the gap is
// propagated over in one step with the mean of the IMU samples that did arrive (the EKF's process
// noise grows with dt, so the kinematic update weighs in more after a gap). Gaps up to the
// firmware's stale-frame limit (20 ticks = 10 ms, firmware_config) are bridged; a longer gap, or a
// tick count that went backwards, re-initialises the filter from the frame after it.
constexpr uint32_t kMaxBridgedTicks = 20;

// kNoContactReset: no leg in contact for kNoContactRuns or more (a held or lifted robot), and
// the filter's covariance passed its divergence limits with a finite state. Without contacts
// only the IMU drives the filter, so position, velocity and (through the unobserved gyro bias)
// heading and tilt are expected to grow uncertain without bound: that is the filter being honest,
// not a divergence. The filter is re-initialised from the IMU's attitude on the next run and no
// fault is raised. A non-finite state is a divergence with or without contacts.
enum class EstimatorResult : uint8_t { kOk, kWaiting, kRejected, kDiverged, kNoContactReset };
constexpr uint32_t kNoContactRuns = 250;  // 0.5 s at 500 Hz (jpreher: reset after 0.5 s without contact)

void estimator_reset();
// One run. kDiverged: the filter was reset and the caller must raise Fault::kEstimatorDivergence.
EstimatorResult estimator_run(const hal::SensorFrame& frame, ImuAccumulator& imu, Estimate& out);
const EstimatorStats& estimator_stats();
// The filter's parameters (default: EkfConfig{}). Host tools and tests compare variants with it;
// takes effect at the next run (call estimator_reset() too to start a comparison cleanly).
void estimator_configure(const estimation::EkfConfig& config);
const estimation::EkfConfig& estimator_config();

}  // namespace fw
