#include "algorithms/estimation/leg_measurement.hpp"

#include <cmath>

#include "algorithms/cassie/achilles_loop.hpp"
#include "algorithms/cassie/leg_kinematics.hpp"

namespace estimation {

LegMeasurementResult measure_leg(const cassie::LegGeometry& geometry, const LegMeasurementConfig& config,
                                 const Eigen::Vector3d& p_BI_B_m, const LegSensors& s,
                                 const Eigen::Vector3d& gravity_I_m_s2, cassie::ContactClassifierState* contact) {
  LegMeasurementResult r{};
  r.status = LegMeasurementStatus::kOk;
  r.grf_P_N.setZero();

  cassie::LegVector q = cassie::LegVector::Zero();
  cassie::LegVector qd = cassie::LegVector::Zero();
  for (int m = 0; m < cassie::kNumMotorsPerLeg; ++m) {
    const cassie::LegJoint j = cassie::kLegActuators[m].joint;
    q(j) = s.motor_position_rad[m];
    qd(j) = s.motor_velocity_rad_s[m];
  }
  q(cassie::kShin) = s.shin_rad;
  qd(cassie::kShin) = s.shin_rate_rad_s;
  q(cassie::kTarsus) = s.tarsus_rad;
  qd(cassie::kTarsus) = s.tarsus_rate_rad_s;

  const cassie::HeelSpringResult heel =
      cassie::solve_heel_spring(geometry, config.heel, q(cassie::kKnee), q(cassie::kShin), q(cassie::kTarsus));
  if (heel.status != cassie::HeelSpringStatus::kOk) {
    r.status = LegMeasurementStatus::kHeelSpringFailed;
    r.ekf.in_contact = contact->in_contact;
    r.q_rad = q;
    return r;
  }
  q(cassie::kHeelSpring) = heel.heel_spring_rad;

  cassie::LegPoses poses;
  cassie::leg_forward_kinematics(geometry, q, &poses);
  // Heel-spring rate from the loop's velocity constraint: J_c θ̇ = 0 with θ̇_heel the unknown.
  cassie::AchillesConstraint loop;
  if (cassie::achilles_constraint(geometry, poses, &loop) == cassie::AchillesLoopStatus::kOk &&
      std::fabs(loop.J_c(cassie::kHeelSpring)) > 1e-6) {
    double others = 0.0;
    for (int j = 0; j < cassie::kNumLegJoints; ++j) {
      if (j != cassie::kHeelSpring) others += loop.J_c(j) * qd(j);
    }
    qd(cassie::kHeelSpring) = -others / loop.J_c(cassie::kHeelSpring);
  }
  r.q_rad = q;

  const Eigen::Vector3d p_ankle_P = cassie::ankle_pivot_P(geometry, poses);
  cassie::LegJacobian J;
  cassie::point_jacobian_P(geometry, poses, cassie::kTarsus, p_ankle_P, &J);
  r.ekf.p_IC_I = p_ankle_P - p_BI_B_m;
  r.ekf.v_joint_I = J * qd;
  const double n2 = config.encoder_noise_rad * config.encoder_noise_rad;
  const double r2 = config.encoder_rate_noise_rad_s * config.encoder_rate_noise_rad_s;
  r.ekf.position_cov = n2 * (J * J.transpose());
  r.ekf.velocity_cov = r2 * (J * J.transpose());

  cassie::MotorTorques torque;
  for (int m = 0; m < cassie::kNumMotorsPerLeg; ++m) torque(m) = s.motor_torque_Nm[m];
  const cassie::GrfEstimate grf =
      cassie::estimate_ground_reaction_force(geometry, config.grf, q, qd, torque, gravity_I_m_s2);
  if (grf.status == cassie::GrfStatus::kOk) {
    r.grf_P_N = grf.F_P_N;
    r.axial_force_N = grf.axial_N;
    cassie::contact_classifier_update(config.contact, contact, grf.axial_N, config.sample_period_s);
  } else {
    r.status = LegMeasurementStatus::kGrfFailed;
  }
  r.ekf.in_contact = contact->in_contact;
  r.ekf.force_norm_N = r.grf_P_N.norm();
  return r;
}

}  // namespace estimation
