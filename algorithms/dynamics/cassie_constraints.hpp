#pragma once
// Holonomic constraints h_v = [Γ_v, Γ_loop] of Cassie's walking domains (paper Sec. II-A-2,
// eq. eom) with their Jacobians J_v = ∂h_v/∂q (in velocity coordinates: ḣ_v = J_v v) and the
// drift terms J̇_v v, templated on the scalar for automatic differentiation.
//
// Rows, in this order:
//   foot contact, per stance foot (left first), 5 rows — gait-design-facts "sole contact 5 rows
//   (x, y, z, pitch, yaw)". The sole is the foot's toe–heel contact line (the capsule axis of the
//   table, toe and heel points in the foot frame). With s the line's midpoint and d = R_WF a the
//   world direction of the unit line axis a = (heel − toe)/|heel − toe|:
//     rows 0–2  p_W(s)                 sole position x, y, z [m]
//     row  3    d_z                    sole pitch (sine of the line's inclination) [-]
//     row  4    atan2(d_y, d_x)        sole yaw [rad]
//   Rotation about the line itself (foot roll on a line contact) stays free. With ω the foot's
//   world angular velocity, ḋ = ω × d:  ḋ_z = (d × e_z)·ω,  d/dt atan2 = (e_z − d_z d)·ω / ρ,
//   ρ = d_x² + d_y². Singular only for a vertical sole line (ρ → 0), reported as a status.
//   loop rows, per leg (left, right), 1 row each:
//     full model:   Γ_f = |p_heelpoint − p_ball| − L_achilles (paper Γ_f, L = 0.5012 m), the
//                   achilles rod between its ball joint on hip pitch and its connect point on the
//                   heel spring. With r = p_heelpoint − p_ball, u = r/|r|:  J = uᵀ (J_heel − J_ball),
//                   J̇ v = uᵀ (a_heel − a_ball) + (|ṙ|² − (u·ṙ)²)/|r|.
//     simple model: Γ_s = θ_knee + θ_tarsus − c, c = their sum at the table's initial pose (the
//                   paper's 13° relation in the MuJoCo sign convention); J̇ v = 0.
// Drift terms of points use the bias accelerations of tree_kinematics.hpp (q̈ = 0, no gravity).
// Geometry comes from the parameter table once, in CassieConstraintGeometry (a const Config).
#include <Eigen/Core>
#include <cmath>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "algorithms/cassie/loop_closure_points.hpp"
#include "algorithms/dynamics/cassie_models.hpp"
#include "algorithms/dynamics/scalar_value.hpp"
#include "algorithms/dynamics/tree_kinematics.hpp"

namespace dynamics {

enum class CassieDomain { kDoubleSupport, kSingleSupportLeft, kSingleSupportRight };

constexpr int kFootContactRows = 5;
constexpr int cassie_domain_rows(CassieDomain domain) {
  return (domain == CassieDomain::kDoubleSupport ? 2 : 1) * kFootContactRows + 2;
}

enum class ConstraintStatus { kOk, kSoleLineVertical, kAchillesRodDegenerate };

template <typename S, int Nc, int Nv>
struct HolonomicConstraints {
  Eigen::Matrix<S, Nc, 1> gamma;   // h_v(q)
  Eigen::Matrix<S, Nc, Nv> J;      // ḣ_v = J v
  Eigen::Matrix<S, Nc, 1> Jdot_v;  // J̇ v
};

// Constraint geometry from the parameter table (per side: 0 left, 1 right).
struct CassieConstraintGeometry {
  Eigen::Vector3d sole_mid_foot_m[2];        // midpoint of toe and heel, foot frame
  Eigen::Vector3d sole_axis_foot[2];         // unit toe → heel direction, foot frame
  Eigen::Vector3d achilles_ball_hip_pitch_m[2];
  Eigen::Vector3d achilles_point_heel_spring_m[2];
  double achilles_length_m = 0.0;
  double knee_plus_tarsus_rad[2] = {0.0, 0.0};  // Γ_s constant
};

inline CassieConstraintGeometry make_cassie_constraint_geometry() {
  CassieConstraintGeometry g;
  for (int s = 0; s < 2; ++s) {
    const cassie::LegSide side = s == 0 ? cassie::LegSide::kLeft : cassie::LegSide::kRight;
    const Eigen::Vector3d toe = cassie_detail::to_eigen(cassie::kFootToe_foot_m);
    const Eigen::Vector3d heel = cassie_detail::to_eigen(cassie::kFootHeel_foot_m);
    g.sole_mid_foot_m[s] = 0.5 * (toe + heel);
    g.sole_axis_foot[s] = (heel - toe).normalized();
    g.achilles_ball_hip_pitch_m[s] = cassie_detail::to_eigen(cassie::achilles_ball_in_hip_pitch(side));
    g.achilles_point_heel_spring_m[s] = cassie_detail::to_eigen(cassie::achilles_point_in_heel_spring(side));
    g.knee_plus_tarsus_rad[s] =
        cassie::initial_leg_angle(side, cassie::kKnee) + cassie::initial_leg_angle(side, cassie::kTarsus);
  }
  g.achilles_length_m = cassie::kAchillesRodLength_m;
  return g;
}

// The 5 sole-contact rows of the foot body `foot_body`, written at `row`.
template <typename S, int B, int Nq, int Nv, int Nc>
ConstraintStatus foot_contact_rows(const RigidBodyModel<B, Nq, Nv>& model, const TreeKinematics<S, B>& kin,
                                   int foot_body, const Eigen::Vector3d& sole_mid_foot_m,
                                   const Eigen::Vector3d& sole_axis_foot, int row,
                                   HolonomicConstraints<S, Nc, Nv>& out) {
  const Vector3<S> r_mid = sole_mid_foot_m.template cast<S>();
  Eigen::Matrix<S, 3, Nv> J_lin, J_ang;
  point_jacobian(model, kin, foot_body, r_mid, J_lin, J_ang);
  out.gamma.template segment<3>(row) = point_position_W(kin, foot_body, r_mid);
  out.J.template block<3, Nv>(row, 0) = J_lin;
  out.Jdot_v.template segment<3>(row) = point_bias_acceleration_W(kin, foot_body, r_mid);

  const Vector3<S> d = kin.R_WB[foot_body] * sole_axis_foot.template cast<S>();
  const S rho = d(0) * d(0) + d(1) * d(1);
  if (!(value_of(rho) > 1e-8)) return ConstraintStatus::kSoleLineVertical;
  const Vector3<S> w = angular_velocity_W(kin, foot_body);
  const Vector3<S> alpha = angular_bias_acceleration_W(kin, foot_body);
  const Vector3<S> d_dot = w.cross(d);
  const Vector3<S> d_ddot = alpha.cross(d) + w.cross(d_dot);
  // pitch row: Γ = d_z
  const Vector3<S> pitch_dir(d(1), -d(0), S(0));  // d × e_z
  out.gamma(row + 3) = d(2);
  out.J.row(row + 3) = pitch_dir.transpose().lazyProduct(J_ang);
  out.Jdot_v(row + 3) = d_ddot(2);
  // yaw row: Γ = atan2(d_y, d_x)
  Vector3<S> yaw_dir = -d(2) * d;
  yaw_dir(2) += S(1);
  out.gamma(row + 4) = atan2_generic(d(1), d(0));
  out.J.row(row + 4) = (yaw_dir / rho).transpose().lazyProduct(J_ang);
  const S cross_rate = d(0) * d_dot(1) - d(1) * d_dot(0);
  const S rho_dot = S(2) * (d(0) * d_dot(0) + d(1) * d_dot(1));
  out.Jdot_v(row + 4) = (d(0) * d_ddot(1) - d(1) * d_ddot(0)) / rho - cross_rate * rho_dot / (rho * rho);
  return ConstraintStatus::kOk;
}

// Γ_f of one leg (full model), written at `row`.
template <typename S, int B, int Nq, int Nv, int Nc>
ConstraintStatus achilles_row(const RigidBodyModel<B, Nq, Nv>& model, const TreeKinematics<S, B>& kin,
                              int hip_pitch_body, int heel_spring_body, const Eigen::Vector3d& ball_hip_pitch_m,
                              const Eigen::Vector3d& point_heel_spring_m, double length_m, int row,
                              HolonomicConstraints<S, Nc, Nv>& out) {
  using std::sqrt;
  const Vector3<S> r_ball = ball_hip_pitch_m.template cast<S>();
  const Vector3<S> r_heel = point_heel_spring_m.template cast<S>();
  const Vector3<S> r = point_position_W(kin, heel_spring_body, r_heel) - point_position_W(kin, hip_pitch_body, r_ball);
  const S dist = sqrt(r.squaredNorm());
  if (!(value_of(dist) > 1e-6)) return ConstraintStatus::kAchillesRodDegenerate;
  const Vector3<S> u = r / dist;
  Eigen::Matrix<S, 3, Nv> J_heel, J_ball, J_ang;
  point_jacobian(model, kin, heel_spring_body, r_heel, J_heel, J_ang);
  point_jacobian(model, kin, hip_pitch_body, r_ball, J_ball, J_ang);
  const Vector3<S> r_dot = point_velocity_W(kin, heel_spring_body, r_heel) - point_velocity_W(kin, hip_pitch_body, r_ball);
  const Vector3<S> a =
      point_bias_acceleration_W(kin, heel_spring_body, r_heel) - point_bias_acceleration_W(kin, hip_pitch_body, r_ball);
  const S u_rdot = u.dot(r_dot);
  out.gamma(row) = dist - S(length_m);
  out.J.row(row) = u.transpose().lazyProduct(J_heel - J_ball);
  out.Jdot_v(row) = u.dot(a) + (r_dot.squaredNorm() - u_rdot * u_rdot) / dist;
  return ConstraintStatus::kOk;
}

// Γ_s of one leg (simple model), written at `row`.
template <typename S, int Nq, int Nv, int Nc>
void knee_tarsus_row(const Eigen::Matrix<S, Nq, 1>& q, cassie::LegSide side, double constant_rad, int row,
                     HolonomicConstraints<S, Nc, Nv>& out) {
  constexpr CassieModelKind kSimple = CassieModelKind::kSimple;
  const int knee = CassieModelTraits<kSimple>::kKnee;
  const int tarsus = CassieModelTraits<kSimple>::kTarsus;
  out.gamma(row) = q(cassie_q_index<kSimple>(side, knee)) + q(cassie_q_index<kSimple>(side, tarsus)) - S(constant_rad);
  out.J.row(row).setZero();
  out.J(row, cassie_v_index<kSimple>(side, knee)) = S(1);
  out.J(row, cassie_v_index<kSimple>(side, tarsus)) = S(1);
  out.Jdot_v(row) = S(0);
}

// All constraints of `kDomain` for the full or simple model. `kin` from compute_kinematics(q, v).
template <typename S, CassieModelKind kKind, CassieDomain kDomain>
ConstraintStatus cassie_domain_constraints(
    const CassieModel<kKind>& model, const CassieConstraintGeometry& geometry,
    const Eigen::Matrix<S, CassieModelTraits<kKind>::kNq, 1>& q,
    const TreeKinematics<S, CassieModelTraits<kKind>::kBodies>& kin,
    HolonomicConstraints<S, cassie_domain_rows(kDomain), CassieModelTraits<kKind>::kNv>& out) {
  using Traits = CassieModelTraits<kKind>;
  int row = 0;
  for (int s = 0; s < 2; ++s) {
    const bool stance = kDomain == CassieDomain::kDoubleSupport ||
                        (kDomain == CassieDomain::kSingleSupportLeft && s == 0) ||
                        (kDomain == CassieDomain::kSingleSupportRight && s == 1);
    if (!stance) continue;
    const cassie::LegSide side = static_cast<cassie::LegSide>(s);
    const ConstraintStatus status =
        foot_contact_rows(model, kin, cassie_body<kKind>(side, Traits::kFoot), geometry.sole_mid_foot_m[s],
                          geometry.sole_axis_foot[s], row, out);
    if (status != ConstraintStatus::kOk) return status;
    row += kFootContactRows;
  }
  for (int s = 0; s < 2; ++s) {
    const cassie::LegSide side = static_cast<cassie::LegSide>(s);
    if constexpr (kKind == CassieModelKind::kFull) {
      const ConstraintStatus status = achilles_row(
          model, kin, cassie_body<kKind>(side, Traits::kHipPitch), cassie_body<kKind>(side, Traits::kHeelSpring),
          geometry.achilles_ball_hip_pitch_m[s], geometry.achilles_point_heel_spring_m[s],
          geometry.achilles_length_m, row, out);
      if (status != ConstraintStatus::kOk) return status;
    } else {
      knee_tarsus_row(q, side, geometry.knee_plus_tarsus_rad[s], row, out);
    }
    ++row;
  }
  return ConstraintStatus::kOk;
}

}  // namespace dynamics
