#include "algorithms/cassie/leg_kinematics.hpp"

#include <cmath>

namespace cassie {

namespace {

Eigen::Matrix3d rot_z(double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  Eigen::Matrix3d r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

}  // namespace

Eigen::Matrix3d rotation_from_quaternion(double w, double x, double y, double z) {
  Eigen::Matrix3d r;
  r << 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y),  //
      2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x),   //
      2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y);
  return r;
}

BasePose base_pose_from_q(const Eigen::Matrix<double, kFullNq, 1>& q) {
  BasePose b;
  b.p_WB_m = q.segment<3>(kQBasePos);
  b.R_WB = rotation_from_quaternion(q[kQBaseQuat], q[kQBaseQuat + 1], q[kQBaseQuat + 2],
                                    q[kQBaseQuat + 3]);
  return b;
}

LegVector leg_angles_from_q(const Eigen::Matrix<double, kFullNq, 1>& q, LegSide side) {
  return q.segment<kNumLegJoints>(kQLegStart[static_cast<int>(side)]);
}

void leg_forward_kinematics(const LegGeometry& g, const LegVector& q_leg_rad, LegPoses* poses) {
  for (int j = 0; j < kNumLegJoints; ++j) {
    const Eigen::Matrix3d R_local = g.R_parent[j] * rot_z(q_leg_rad[j] - g.ref_rad[j]);
    const int p = g.parent[j];
    if (p == kParentPelvis) {
      poses->R_PB[j] = R_local;
      poses->p_PB_m[j] = g.p_parent_m[j];
    } else {
      poses->R_PB[j] = poses->R_PB[p] * R_local;
      poses->p_PB_m[j] = poses->p_PB_m[p] + poses->R_PB[p] * g.p_parent_m[j];
    }
  }
}

void body_pose_world(const BasePose& base, const LegPoses& poses, LegJoint body, Eigen::Matrix3d* R_W,
                     Eigen::Vector3d* p_W_m) {
  *R_W = base.R_WB * poses.R_PB[body];
  *p_W_m = base.p_WB_m + base.R_WB * poses.p_PB_m[body];
}

Eigen::Vector3d point_in_pelvis(const LegPoses& poses, LegJoint body, const Eigen::Vector3d& p_body_m) {
  return poses.p_PB_m[body] + poses.R_PB[body] * p_body_m;
}

Eigen::Vector3d ankle_pivot_P(const LegGeometry& g, const LegPoses& poses) {
  return point_in_pelvis(poses, kTarsus, g.ankle_tarsus_m);
}
Eigen::Vector3d toe_P(const LegGeometry& g, const LegPoses& poses) {
  return point_in_pelvis(poses, kFoot, g.toe_foot_m);
}
Eigen::Vector3d heel_P(const LegGeometry& g, const LegPoses& poses) {
  return point_in_pelvis(poses, kFoot, g.heel_foot_m);
}
Eigen::Vector3d achilles_ball_P(const LegGeometry& g, const LegPoses& poses) {
  return point_in_pelvis(poses, kHipPitch, g.achilles_ball_hip_pitch_m);
}
Eigen::Vector3d achilles_heel_point_P(const LegGeometry& g, const LegPoses& poses) {
  return point_in_pelvis(poses, kHeelSpring, g.achilles_point_heel_spring_m);
}

void point_jacobian_P(const LegGeometry& g, const LegPoses& poses, LegJoint body,
                      const Eigen::Vector3d& p_P_m, LegJacobian* J_P) {
  J_P->setZero();
  int j = body;
  for (int depth = 0; depth < kNumLegJoints && j != kParentPelvis; ++depth) {
    const Eigen::Vector3d z = poses.R_PB[j].col(2);
    J_P->col(j) = z.cross(p_P_m - poses.p_PB_m[j]);
    j = g.parent[j];
  }
}

void body_angular_jacobian_P(const LegGeometry& g, const LegPoses& poses, LegJoint body,
                             LegJacobian* J_P) {
  J_P->setZero();
  int j = body;
  for (int depth = 0; depth < kNumLegJoints && j != kParentPelvis; ++depth) {
    J_P->col(j) = poses.R_PB[j].col(2);
    j = g.parent[j];
  }
}

void point_jacobian_W(const BasePose& base, const Eigen::Vector3d& p_P_m, const LegJacobian& J_P,
                      LegSide side, FullJacobian* J_W) {
  J_W->setZero();
  J_W->block<3, 3>(0, kVBaseLin).setIdentity();
  J_W->block<3, 3>(0, kVBaseAng) = -base.R_WB * skew(p_P_m);
  J_W->block<3, kNumLegJoints>(0, kVLegStart[static_cast<int>(side)]) = base.R_WB * J_P;
}

}  // namespace cassie
