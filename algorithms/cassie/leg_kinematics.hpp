#pragma once
// Forward kinematics of one Cassie leg in the 22-DOF tree (paper Sec. II-A / III-A-1): poses of
// the 8 leg bodies in the pelvis frame P and the world frame W, named points (ankle pivot, toe,
// heel, achilles anchors) and their Jacobians. Open chain: the achilles loop is handled in
// achilles_loop.hpp / constrained_jacobian.hpp.
//
// Joint j rotates body j about its local z axis through its origin; R_parent_j(θ) = R_xml Rz(θ − ref).
// Jacobians of a point p fixed in body b: column j = z_j × (p − o_j) for the joints j on the path
// from the pelvis to b, zero otherwise (geometric Jacobian of a revolute chain).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "algorithms/cassie/leg_geometry.hpp"

namespace cassie {

// Poses of the leg bodies in the pelvis frame (index LegJoint: the body moved by that joint).
struct LegPoses {
  Eigen::Matrix3d R_PB[kNumLegJoints];
  Eigen::Vector3d p_PB_m[kNumLegJoints];
};

// Pelvis pose in the world.
struct BasePose {
  Eigen::Vector3d p_WB_m;
  Eigen::Matrix3d R_WB;
};

// Unit quaternion (w x y z) of the 22-DOF q → rotation matrix (world-from-pelvis).
Eigen::Matrix3d rotation_from_quaternion(double w, double x, double y, double z);
// Base pose from the 22-DOF q (q[0..2] position, q[3..6] quaternion).
BasePose base_pose_from_q(const Eigen::Matrix<double, kFullNq, 1>& q);
// Leg joint angles of `side` from the 22-DOF q.
LegVector leg_angles_from_q(const Eigen::Matrix<double, kFullNq, 1>& q, LegSide side);

// Poses of all 8 leg bodies in the pelvis frame.
void leg_forward_kinematics(const LegGeometry& geometry, const LegVector& q_leg_rad, LegPoses* poses);

// Body pose in the world: R_WBody = R_WB R_PBody, p = p_WB + R_WB p_P.
void body_pose_world(const BasePose& base, const LegPoses& poses, LegJoint body, Eigen::Matrix3d* R_W,
                     Eigen::Vector3d* p_W_m);

// A point fixed in `body` (body-frame coordinates) → pelvis frame.
Eigen::Vector3d point_in_pelvis(const LegPoses& poses, LegJoint body, const Eigen::Vector3d& p_body_m);

// Named points, pelvis frame.
Eigen::Vector3d ankle_pivot_P(const LegGeometry& geometry, const LegPoses& poses);
Eigen::Vector3d toe_P(const LegGeometry& geometry, const LegPoses& poses);
Eigen::Vector3d heel_P(const LegGeometry& geometry, const LegPoses& poses);
Eigen::Vector3d achilles_ball_P(const LegGeometry& geometry, const LegPoses& poses);    // on hip pitch
Eigen::Vector3d achilles_heel_point_P(const LegGeometry& geometry, const LegPoses& poses); // on heel spring

// Jacobian (pelvis frame) of a point fixed in `body`, given in the pelvis frame as p_P_m, with
// respect to the 8 leg joints: ṗ_P = J q̇_leg.
void point_jacobian_P(const LegGeometry& geometry, const LegPoses& poses, LegJoint body,
                      const Eigen::Vector3d& p_P_m, LegJacobian* J_P);

// Angular-velocity Jacobian (pelvis frame) of `body`: ω_PBody_P = J q̇_leg.
void body_angular_jacobian_P(const LegGeometry& geometry, const LegPoses& poses, LegJoint body,
                             LegJacobian* J_P);

// World-frame Jacobian of a point with respect to the full 22-DOF velocity v (layout in
// cassie_parameters.hpp: v_WB_W, ω_WB_B, legs): ṗ_W = v_WB_W + R_WB (ω_B × p_P + J_P q̇_leg), so
// columns 0..2 = I, 3..5 = −R_WB [p_P]×, this leg's columns = R_WB J_P, the other leg's = 0.
void point_jacobian_W(const BasePose& base, const Eigen::Vector3d& p_P_m, const LegJacobian& J_P,
                      LegSide side, FullJacobian* J_W);

}  // namespace cassie
