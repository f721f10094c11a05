#pragma once
// Quasi-static ground reaction force at the ankle pivot of one leg (paper Sec. III-A-1):
//     F_grf = −(J̄ᵀ)⁺ ū,   ū = [u_hr, u_hy, u_hp, u_k, −k_s q_shin − b_s q̇_shin,
//                                 −k_h q_heel − b_h q̇_heel, u_foot]
// (paper eq. for F_grf,i; the torque vector of jpreher's stack, control-estimation facts). ū are
// the joint-side torques the motors and the two leaf springs apply to the active joints; F is the
// force the ground applies to the robot at the ankle pivot, in the PELVIS frame [N]. J̄ᵀ is 7×3,
// so F is its least-squares solution (column-pivoting QR; the foot column of J̄ is zero, so the
// foot torque only enters the residual). Assumes the heel-spring angle is already known
// (heel_spring_solver.hpp) and that leg inertia and gravity are negligible (quasi-static).
//
// Two optional refinements (GrfConfig; both off = the paper's formula exactly):
//  - transmit_foot_torque: the foot motor torque is the ground's moment about the foot axis a
//    (line contact of the foot capsule: no other moment), M = −u_foot a; its reaction acts on every
//    joint up to the tarsus, adding (z_j·a)(−u_foot) to joint j before the loop elimination.
//  - compensate_leg_gravity: adds the generalized gravity torque of the leg bodies (lumped 22-DOF
//    tree), τ_g,j = Σ_{b below j} m_b (z_j × (c_b − o_j))·g_P; needs the gravity vector in pelvis
//    axes (g_P = R_WBᵀ (0, 0, −9.81)).
// Both enter a joint-space torque τ (8 joints) reduced through the achilles loop exactly like the
// constraint force: ū_i = τ_{a_i} + (−J_c,p⁻¹ J_c,a)_i τ_tarsus, from eliminating the rod force λ in
// 0 = τ + J_eeᵀ F + J_cᵀ λ.
//
// Axial leg force (input of the contact classifier): the component of F along the leg axis from
// the ankle pivot to the hip-pitch joint centre, positive when the ground pushes the foot toward
// the hip (compression): F_axial = F · (p_hip − p_ankle)/|p_hip − p_ankle|.
#include <Eigen/Core>

#include "algorithms/cassie/constrained_jacobian.hpp"

namespace cassie {

enum class GrfStatus : int {
  kOk = 0,
  kNonFiniteInput,
  kSingularPassive,   // J_c,p ≈ 0: J̄ undefined
  kRankDeficient,     // J̄ has rank < 3: F not determined
};

struct GrfConfig {
  SpringConfig springs = kSpringsMujoco;
  bool include_spring_damping = true;
  ConstrainedJacobianConfig jacobian;
  double min_relative_singular = 1e-6;  // QR rank threshold, relative
  bool transmit_foot_torque = true;
  bool compensate_leg_gravity = true;
};

using MotorTorques = Eigen::Matrix<double, kNumMotorsPerLeg, 1>;  // joint side [Nm], kLegActuators order

struct GrfEstimate {
  Eigen::Vector3d F_P_N;       // ground on robot, at the ankle pivot, pelvis frame (zero on failure)
  double axial_N;              // along ankle → hip pitch (0 on failure)
  ActiveVector u_bar_Nm;       // the ū used
  GrfStatus status;
};

// Spring-aware active torque vector ū (kActiveJoints order).
ActiveVector active_torques(const GrfConfig& config, const LegVector& q_rad, const LegVector& qd_rad_s,
                            const MotorTorques& motor_torque_Nm);

// F from J̄ (already computed) and ū.
GrfStatus grf_from_jacobian(const ActiveJacobian& J_bar_P, const ActiveVector& u_bar_Nm,
                            double min_relative_singular, Eigen::Vector3d* F_P_N);

// Full pipeline for one leg: FK, J̄, ū, least squares, axial force.
// gravity_P_m_s2: gravity in pelvis axes (used only with compensate_leg_gravity).
GrfEstimate estimate_ground_reaction_force(const LegGeometry& geometry, const GrfConfig& config,
                                           const LegVector& q_rad, const LegVector& qd_rad_s,
                                           const MotorTorques& motor_torque_Nm,
                                           const Eigen::Vector3d& gravity_P_m_s2);

}  // namespace cassie
