#pragma once
// Cassie's constrained hybrid dynamics (paper Sec. II-A-2) on the full or the simple model:
//   D(q) q̈ + h(q, q̇) = B u + J_vᵀ λ + F_s,    J_v q̈ + J̇_v q̇ = 0        (paper eq. eom)
// and the perfectly inelastic impact map at touchdown. Templated on the scalar (double, or
// Eigen's AutoDiffScalar with fixed-size derivatives for the gait optimizer), fixed-size, no heap.
//
//  - B (nv × 10): joint-side torque of the 10 motors in the table's actuator order (left hip roll,
//    hip yaw, hip pitch, knee, foot, then right), B(v_index(joint), motor) = 1; u in N m at the joint.
//  - F_s: leaf-spring torques on the shin and heel-spring joints (full model only; welded in the
//    simple model): F_s = −k (θ − θ_rest) − b θ̇ with k, b from a cassie::SpringConfig. The paper
//    writes F_s = k_s q + k_b q̇, i.e. k_s = −k, k_b = −b on those joints.
//  - h = C q̇ + G from RNEA, D from CRBA; other joint damping (MuJoCo's 1 N m s/rad on the motor
//    joints) is not part of eq. eom and is left to the caller.
#include <Eigen/Core>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "algorithms/dynamics/cassie_constraints.hpp"
#include "algorithms/dynamics/cassie_models.hpp"
#include "algorithms/dynamics/constrained_dynamics.hpp"
#include "algorithms/dynamics/inverse_dynamics.hpp"
#include "algorithms/dynamics/mass_matrix.hpp"
#include "algorithms/dynamics/tree_kinematics.hpp"

namespace dynamics {

constexpr int kCassieNumMotors = cassie::kNumMotors;

// Velocity index of motor m (0..9).
template <CassieModelKind kKind>
constexpr int cassie_motor_v_index(int motor) {
  const cassie::LegSide side = motor < cassie::kNumMotorsPerLeg ? cassie::LegSide::kLeft : cassie::LegSide::kRight;
  const cassie::LegJoint joint = cassie::kLegActuators[motor % cassie::kNumMotorsPerLeg].joint;
  return cassie_v_index<kKind>(side, CassieModelTraits<kKind>::leg_joint_of(joint));
}

// The actuation matrix B of eq. eom.
template <CassieModelKind kKind>
Eigen::Matrix<double, CassieModelTraits<kKind>::kNv, kCassieNumMotors> cassie_actuation_matrix() {
  Eigen::Matrix<double, CassieModelTraits<kKind>::kNv, kCassieNumMotors> B;
  B.setZero();
  for (int m = 0; m < kCassieNumMotors; ++m) B(cassie_motor_v_index<kKind>(m), m) = 1.0;
  return B;
}

// B u without forming B.
template <typename S, CassieModelKind kKind>
void add_actuation(const Eigen::Matrix<S, kCassieNumMotors, 1>& u_Nm,
                   Eigen::Matrix<S, CassieModelTraits<kKind>::kNv, 1>& tau) {
  for (int m = 0; m < kCassieNumMotors; ++m) tau(cassie_motor_v_index<kKind>(m)) += u_Nm(m);
}

// Leaf-spring generalized forces F_s (zero for the simple model).
template <typename S, CassieModelKind kKind>
Eigen::Matrix<S, CassieModelTraits<kKind>::kNv, 1> cassie_spring_forces(
    const cassie::SpringConfig& springs, const Eigen::Matrix<S, CassieModelTraits<kKind>::kNq, 1>& q,
    const Eigen::Matrix<S, CassieModelTraits<kKind>::kNv, 1>& v) {
  Eigen::Matrix<S, CassieModelTraits<kKind>::kNv, 1> f = Eigen::Matrix<S, CassieModelTraits<kKind>::kNv, 1>::Zero();
  if constexpr (kKind == CassieModelKind::kFull) {
    for (cassie::LegSide side : {cassie::LegSide::kLeft, cassie::LegSide::kRight}) {
      const int qs = cassie_q_index<kKind>(side, cassie::kShin), vs = cassie_v_index<kKind>(side, cassie::kShin);
      const int qh = cassie_q_index<kKind>(side, cassie::kHeelSpring);
      const int vh = cassie_v_index<kKind>(side, cassie::kHeelSpring);
      f(vs) = -springs.shin_stiffness_Nm_per_rad * (q(qs) - S(cassie::kShinSpringRest_rad)) -
              springs.shin_damping_Nms_per_rad * v(vs);
      f(vh) = -springs.heel_stiffness_Nm_per_rad * (q(qh) - S(cassie::kHeelSpringRest_rad)) -
              springs.heel_damping_Nms_per_rad * v(vh);
    }
  }
  return f;
}

enum class CassieDynamicsStatus {
  kOk,
  kDegenerateQuaternion,
  kSoleLineVertical,
  kAchillesRodDegenerate,
  kMassMatrixNotPositiveDefinite,
  kConstraintsRankDeficient,
};

template <typename S, CassieModelKind kKind, CassieDomain kDomain>
struct CassieDynamicsWorkspace {
  static constexpr int kNv = CassieModelTraits<kKind>::kNv;
  static constexpr int kNc = cassie_domain_rows(kDomain);
  TreeKinematics<S, CassieModelTraits<kKind>::kBodies> kin;
  CrbaWorkspace<S, CassieModelTraits<kKind>::kBodies> crba;
  RneaWorkspace<S, CassieModelTraits<kKind>::kBodies> rnea;
  Eigen::Matrix<S, kNv, kNv> D;
  Eigen::Matrix<S, kNv, 1> h;
  Eigen::Matrix<S, kNv, 1> rhs;  // B u + F_s − h
  HolonomicConstraints<S, kNc, kNv> constraints;
  ConstrainedDynamicsWorkspace<S, kNv, kNc> kkt;
};

namespace cassie_detail {
inline CassieDynamicsStatus to_status(ConstraintStatus s) {
  return s == ConstraintStatus::kSoleLineVertical ? CassieDynamicsStatus::kSoleLineVertical
                                                  : CassieDynamicsStatus::kAchillesRodDegenerate;
}
inline CassieDynamicsStatus to_status(ConstrainedDynamicsStatus s) {
  return s == ConstrainedDynamicsStatus::kMassMatrixNotPositiveDefinite
             ? CassieDynamicsStatus::kMassMatrixNotPositiveDefinite
             : CassieDynamicsStatus::kConstraintsRankDeficient;
}
}  // namespace cassie_detail

// Constrained forward dynamics of domain kDomain (paper eq. eom): q̈ [rad/s², m/s²] and the
// constraint forces λ (row order of cassie_constraints.hpp: N for sole positions, N m-like for
// the angle rows, N along the achilles rod / N m for Γ_s). ws.D, ws.h, ws.constraints hold the
// terms used, for inspection.
template <typename S, CassieModelKind kKind, CassieDomain kDomain>
CassieDynamicsStatus cassie_forward_dynamics(
    const CassieModel<kKind>& model, const CassieConstraintGeometry& geometry, const cassie::SpringConfig& springs,
    const Eigen::Matrix<S, CassieModelTraits<kKind>::kNq, 1>& q,
    const Eigen::Matrix<S, CassieModelTraits<kKind>::kNv, 1>& v, const Eigen::Matrix<S, kCassieNumMotors, 1>& u_Nm,
    Eigen::Matrix<S, CassieModelTraits<kKind>::kNv, 1>& qdd,
    Eigen::Matrix<S, cassie_domain_rows(kDomain), 1>& lambda, CassieDynamicsWorkspace<S, kKind, kDomain>& ws) {
  if (compute_kinematics(model, q, v, ws.kin) != KinematicsStatus::kOk) {
    return CassieDynamicsStatus::kDegenerateQuaternion;
  }
  mass_matrix(model, ws.kin, ws.D, ws.crba);
  bias_forces(model, ws.kin, ws.h, ws.rnea);
  ws.rhs = cassie_spring_forces<S, kKind>(springs, q, v) - ws.h;
  add_actuation<S, kKind>(u_Nm, ws.rhs);
  const ConstraintStatus cs = cassie_domain_constraints<S, kKind, kDomain>(model, geometry, q, ws.kin, ws.constraints);
  if (cs != ConstraintStatus::kOk) return cassie_detail::to_status(cs);
  const ConstrainedDynamicsStatus ds =
      constrained_forward_dynamics(ws.D, ws.rhs, ws.constraints.J, ws.constraints.Jdot_v, qdd, lambda, ws.kkt);
  if (ds != ConstrainedDynamicsStatus::kOk) return cassie_detail::to_status(ds);
  return CassieDynamicsStatus::kOk;
}

// Perfectly inelastic impact into domain kDomain (e.g. touchdown into double support): q is
// continuous, v⁺ = v⁻ + D⁻¹ J_vᵀ Λ with J_v v⁺ = 0; Λ is the impulse [N s, ...].
template <typename S, CassieModelKind kKind, CassieDomain kDomain>
CassieDynamicsStatus cassie_impact(const CassieModel<kKind>& model, const CassieConstraintGeometry& geometry,
                                   const Eigen::Matrix<S, CassieModelTraits<kKind>::kNq, 1>& q,
                                   const Eigen::Matrix<S, CassieModelTraits<kKind>::kNv, 1>& v_minus,
                                   Eigen::Matrix<S, CassieModelTraits<kKind>::kNv, 1>& v_plus,
                                   Eigen::Matrix<S, cassie_domain_rows(kDomain), 1>& impulse,
                                   CassieDynamicsWorkspace<S, kKind, kDomain>& ws) {
  // Poses only matter for D and J; velocities are set so the constraint drift terms stay finite.
  if (compute_kinematics(model, q, v_minus, ws.kin) != KinematicsStatus::kOk) {
    return CassieDynamicsStatus::kDegenerateQuaternion;
  }
  mass_matrix(model, ws.kin, ws.D, ws.crba);
  const ConstraintStatus cs = cassie_domain_constraints<S, kKind, kDomain>(model, geometry, q, ws.kin, ws.constraints);
  if (cs != ConstraintStatus::kOk) return cassie_detail::to_status(cs);
  const ConstrainedDynamicsStatus ds = inelastic_impact(ws.D, ws.constraints.J, v_minus, v_plus, impulse, ws.kkt);
  if (ds != ConstrainedDynamicsStatus::kOk) return cassie_detail::to_status(ds);
  return CassieDynamicsStatus::kOk;
}

}  // namespace dynamics
