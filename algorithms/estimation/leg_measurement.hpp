#pragma once
// The estimator's front end for one leg (seed paper Sec. III-A): from the leg's encoders and
// measured torques to what the EKF consumes — the ankle pivot relative to the IMU (f_FK) and its
// joint-induced velocity (J θ̇), the quasi-static GRF, and the contact flag of the 75 N / 5 ms
// classifier.
//
// Steps: heel-spring deflection from the closed achilles loop (no encoder on Cassie); its rate
// from the loop's velocity constraint J_c θ̇ = 0; forward kinematics of the 22-DOF leg to the
// ankle pivot and its Jacobian; GRF F = −(J̄ᵀ)⁺ ū with spring torques (ground_reaction_force.hpp).
// The IMU axes are the pelvis axes, so pelvis-frame vectors are IMU-frame vectors; only the
// origin moves by the IMU site offset.
#include <Eigen/Core>

#include "algorithms/cassie/contact_classifier.hpp"
#include "algorithms/cassie/ground_reaction_force.hpp"
#include "algorithms/cassie/heel_spring_solver.hpp"
#include "algorithms/cassie/leg_geometry.hpp"
#include "algorithms/estimation/contact_ekf.hpp"

namespace estimation {

// What one leg's sensors report (joint side, SI). Motor order: hip roll, hip yaw, hip pitch,
// knee, foot (cassie::kLegActuators); encoder-only joints: shin, tarsus.
struct LegSensors {
  double motor_position_rad[cassie::kNumMotorsPerLeg];
  double motor_velocity_rad_s[cassie::kNumMotorsPerLeg];
  double motor_torque_Nm[cassie::kNumMotorsPerLeg];
  double shin_rad, shin_rate_rad_s;
  double tarsus_rad, tarsus_rate_rad_s;
};

struct LegMeasurementConfig {
  cassie::HeelSpringConfig heel;
  cassie::GrfConfig grf;
  cassie::ContactClassifierConfig contact;
  double encoder_noise_rad = 1.75e-4;  // per joint (simulation value of the facts; hardware 0.018)
  double encoder_rate_noise_rad_s = 0.02;
  double sample_period_s = 0.002;      // the estimator's period (500 Hz)
};

enum class LegMeasurementStatus : uint8_t {
  kOk,
  kHeelSpringFailed,  // loop not closable from the encoders: no kinematic measurement this tick
  kGrfFailed,         // GRF undefined (singular J̄): contact state held
};

struct LegMeasurementResult {
  LegMeasurement ekf;             // input to ekf_update
  Eigen::Vector3d grf_P_N;        // ground on robot at the ankle, pelvis frame
  double axial_force_N;
  cassie::LegVector q_rad;        // the full leg configuration used (heel spring solved)
  LegMeasurementStatus status;
};

// `gravity_I_m_s2`: gravity in IMU/pelvis axes (for the GRF's leg-gravity compensation).
LegMeasurementResult measure_leg(const cassie::LegGeometry& geometry, const LegMeasurementConfig& config,
                                 const Eigen::Vector3d& p_BI_B_m, const LegSensors& sensors,
                                 const Eigen::Vector3d& gravity_I_m_s2, cassie::ContactClassifierState* contact);

}  // namespace estimation
