#include "algorithms/cassie/ground_reaction_force.hpp"

#include <Eigen/QR>
#include <cmath>

namespace cassie {

ActiveVector active_torques(const GrfConfig& config, const LegVector& q, const LegVector& qd,
                            const MotorTorques& u) {
  const double damping = config.include_spring_damping ? 1.0 : 0.0;
  ActiveVector ub;
  ub << u[0], u[1], u[2], u[3],
      -config.springs.shin_stiffness_Nm_per_rad * (q[kShin] - kShinSpringRest_rad) -
          damping * config.springs.shin_damping_Nms_per_rad * qd[kShin],
      -config.springs.heel_stiffness_Nm_per_rad * (q[kHeelSpring] - kHeelSpringRest_rad) -
          damping * config.springs.heel_damping_Nms_per_rad * qd[kHeelSpring],
      u[4];
  return ub;
}

GrfStatus grf_from_jacobian(const ActiveJacobian& J_bar_P, const ActiveVector& u_bar, double min_relative_singular,
                            Eigen::Vector3d* F_P_N) {
  F_P_N->setZero();
  const Eigen::Matrix<double, kNumActive, 3> A = J_bar_P.transpose();
  Eigen::ColPivHouseholderQR<Eigen::Matrix<double, kNumActive, 3>> qr(A);
  qr.setThreshold(min_relative_singular);
  if (qr.rank() < 3) return GrfStatus::kRankDeficient;
  const ActiveVector rhs = -u_bar;
  *F_P_N = qr.solve(rhs);
  return GrfStatus::kOk;
}

GrfEstimate estimate_ground_reaction_force(const LegGeometry& g, const GrfConfig& config, const LegVector& q,
                                           const LegVector& qd, const MotorTorques& u,
                                           const Eigen::Vector3d& gravity_P) {
  GrfEstimate e;
  e.F_P_N.setZero();
  e.axial_N = 0.0;
  e.u_bar_Nm.setZero();
  if (!q.allFinite() || !qd.allFinite() || !u.allFinite() || !gravity_P.allFinite()) {
    e.status = GrfStatus::kNonFiniteInput;
    return e;
  }
  LegPoses poses;
  leg_forward_kinematics(g, q, &poses);
  ConstrainedLegJacobian cj;
  if (constrained_ankle_jacobian(g, poses, config.jacobian, &cj) != ConstrainedJacobianStatus::kOk) {
    e.status = GrfStatus::kSingularPassive;
    return e;
  }
  const ActiveVector u_active = active_torques(config, q, qd, u);
  LegVector tau = leg_from_active(u_active, 0.0);
  if (config.transmit_foot_torque) {
    const Eigen::Vector3d a = poses.R_PB[kFoot].col(2);
    const double moment = -u[kNumMotorsPerLeg - 1];
    int j = kFoot;
    for (int depth = 0; depth < kNumLegJoints && j != kParentPelvis; ++depth) {
      tau[j] += poses.R_PB[j].col(2).dot(a) * moment;
      j = g.parent[j];
    }
  }
  if (config.compensate_leg_gravity) {
    for (int b = 0; b < kNumLegJoints; ++b) {
      const Eigen::Vector3d c = point_in_pelvis(poses, static_cast<LegJoint>(b), g.com_m[b]);
      const Eigen::Vector3d weight = g.mass_kg[b] * gravity_P;
      int j = b;
      for (int depth = 0; depth < kNumLegJoints && j != kParentPelvis; ++depth) {
        tau[j] += poses.R_PB[j].col(2).cross(c - poses.p_PB_m[j]).dot(weight);
        j = g.parent[j];
      }
    }
  }
  for (int i = 0; i < kNumActive; ++i) e.u_bar_Nm[i] = tau[kActiveJoints[i]] + cj.passive_per_active[i] * tau[kPassiveJoint];
  e.status = grf_from_jacobian(cj.J_bar_P, e.u_bar_Nm, config.min_relative_singular, &e.F_P_N);
  if (e.status != GrfStatus::kOk) return e;
  const Eigen::Vector3d axis = poses.p_PB_m[kHipPitch] - cj.p_ankle_P_m;
  e.axial_N = e.F_P_N.dot(axis) / axis.norm();
  return e;
}

}  // namespace cassie
