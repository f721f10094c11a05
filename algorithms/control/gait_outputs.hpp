#pragma once
// The actual outputs y^a(q) of the baked gaits (paper Sec. II-C and III-B), firmware-grade: header-
// only, fixed-size Eigen, no heap, templated on the scalar (double in the firmware, the optimizer's
// TapeScalar in gaits/optimizer/gait_model.hpp, which calls these same functions: one definition of
// the outputs for the plan and for the controller).
//
// Outputs (gaits/gait_table.hpp), LEFT stance (a right-stance step is evaluated on the mirrored
// state, mirror_state() below):
//   DS (6): p̄_com − p_st (x, y, z) [m], stance hip yaw [rad], pelvis roll, pelvis pitch [rad];
//   SS (9): p̄_com − p_st (3), stance hip yaw, p̄_com − p_sw (3), swing hip yaw, swing sole pitch
//           (z of the unit sole axis in the world, the sine of its inclination);
// with p̄_com = p_WB + R_WB [0, 0, −0.125]ᵀ, p_st / p_sw the foot body origins (the ankle pivot on
// the tarsus axis), positions in world axes. Evaluated on the undeflected leg: spring deflections
// (and rates) zeroed and the tarsus rigid, θ_t = c − θ_k (the simple model's Γ_s constant c,
// CassieConstraintGeometry::knee_plus_tarsus_rad), so the outputs depend on the pelvis orientation
// R_WB and the ten motor angles only, and the springs stay in the passive dynamics. The pelvis
// position cancels in every difference (p̄_com and the feet share p_WB).
//
// Pelvis roll and pitch are ZYX Euler angles of R_WB = Rz(ψ) Ry(θ) Rx(φ). The caller passes them
// with their rates (and accelerations): the optimizer has them as coordinates, the firmware
// computes them from the IMU orientation (euler_zyx below); the hip yaws are read from q.
#include <Eigen/Core>
#include <cmath>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "algorithms/dynamics/cassie_constraints.hpp"
#include "algorithms/dynamics/cassie_models.hpp"
#include "algorithms/dynamics/tree_kinematics.hpp"

namespace control {

using dynamics::CassieModelKind;
using dynamics::CassieModelTraits;

// p̄_com = p_WB + R_WB [0, 0, −0.125]ᵀ (paper Sec. II-C).
constexpr double kAverageComOffsetZ_m = -0.125;

constexpr int kMotorsPerLeg = cassie::kNumMotorsPerLeg;  // hip roll, hip yaw, hip pitch, knee, foot

// Velocity index (model coordinates) of leg joint `joint` (cassie::LegJoint) on side 0/1.
template <CassieModelKind kKind>
constexpr int leg_v_index(int side, cassie::LegJoint joint) {
  return 6 + side * CassieModelTraits<kKind>::kJointsPerLeg + CassieModelTraits<kKind>::leg_joint_of(joint);
}
template <CassieModelKind kKind>
constexpr int foot_body(int side) {
  return dynamics::cassie_body<kKind>(static_cast<cassie::LegSide>(side), CassieModelTraits<kKind>::kFoot);
}

// The undeflected leg in place: springs (full model) and their rates and accelerations zeroed, the
// tarsus tied to the knee, θ_t = c − θ_k. The simple model has no springs and carries the tarsus as
// a coordinate that its own constraint ties; it is left as given. `a` may be null.
template <typename S, CassieModelKind kKind, int Nq, int Nv>
void undeflect_legs(const dynamics::CassieConstraintGeometry& geometry, Eigen::Matrix<S, Nq, 1>& q,
                    Eigen::Matrix<S, Nv, 1>& v, Eigen::Matrix<S, Nv, 1>* a) {
  if constexpr (kKind == CassieModelKind::kFull) {
    for (int side = 0; side < 2; ++side) {
      const int is = leg_v_index<kKind>(side, cassie::kShin), ih = leg_v_index<kKind>(side, cassie::kHeelSpring);
      q(is + 1) = S(0.0);
      q(ih + 1) = S(0.0);
      v(is) = S(0.0);
      v(ih) = S(0.0);
      if (a != nullptr) {
        (*a)(is) = S(0.0);
        (*a)(ih) = S(0.0);
      }
    }
    // The measured tarsus carries the heel spring's deflection through the achilles loop; with it
    // in the outputs the zero dynamics of the full model are unstable (the heel spring diverges
    // with a ~3 ms time constant in single support: build/host/gait-check, docs/gaits.md).
    for (int side = 0; side < 2; ++side) {
      const int ik = leg_v_index<kKind>(side, cassie::kKnee), it = leg_v_index<kKind>(side, cassie::kTarsus);
      q(it + 1) = S(geometry.knee_plus_tarsus_rad[side]) - q(ik + 1);
      v(it) = -v(ik);
      if (a != nullptr) (*a)(it) = -(*a)(ik);
    }
  }
}

// y^a, ẏ^a (and ÿ^a if `a` and `ydd` are given) from the kinematics `kin` of the undeflected
// configuration (q, v) (compute_kinematics on the output of undeflect_legs). Left stance. Without
// accelerations only the poses and the velocities kin.v of the pelvis and the feet are read.
// rp / rp_d / rp_dd: pelvis roll and pitch, their first and second time derivatives (DS only;
// rp_dd may be null when ydd is).
template <typename S, CassieModelKind kKind, bool kSingleSupport>
void gait_outputs_from_kinematics(const dynamics::CassieModel<kKind>& model,
                                  const dynamics::CassieConstraintGeometry& geometry,
                                  const dynamics::TreeKinematics<S, CassieModelTraits<kKind>::kBodies>& kin,
                                  const Eigen::Matrix<S, CassieModelTraits<kKind>::kNq, 1>& q,
                                  const Eigen::Matrix<S, CassieModelTraits<kKind>::kNv, 1>& v,
                                  const Eigen::Matrix<S, CassieModelTraits<kKind>::kNv, 1>* a, const S* rp,
                                  const S* rp_d, const S* rp_dd, S* y, S* yd, S* ydd) {
  constexpr int nv = CassieModelTraits<kKind>::kNv;
  Eigen::Matrix<S, 3, nv> Jl, Ja;
  const bool with_acc = a != nullptr && ydd != nullptr;
  auto point = [&](int body, const dynamics::Vector3<S>& r, S* p, S* pd, S* pdd) {
    const dynamics::Vector3<S> pos = dynamics::point_position_W(kin, body, r);
    const dynamics::Vector3<S> vel = dynamics::point_velocity_W(kin, body, r);
    for (int i = 0; i < 3; ++i) {
      p[i] = pos(i);
      pd[i] = vel(i);
    }
    if (!with_acc) return;
    dynamics::point_jacobian(model, kin, body, r, Jl, Ja);
    const dynamics::Vector3<S> acc = Jl.lazyProduct(*a) + dynamics::point_bias_acceleration_W(kin, body, r);
    for (int i = 0; i < 3; ++i) pdd[i] = acc(i);
  };
  S c[3], cd[3], cdd[3], f[3], fd[3], fdd[3];
  const dynamics::Vector3<S> zero = dynamics::Vector3<S>::Zero();
  point(0, dynamics::Vector3<S>(S(0.0), S(0.0), S(kAverageComOffsetZ_m)), c, cd, cdd);
  point(foot_body<kKind>(0), zero, f, fd, fdd);
  for (int i = 0; i < 3; ++i) {
    y[i] = c[i] - f[i];
    yd[i] = cd[i] - fd[i];
    if (with_acc) ydd[i] = cdd[i] - fdd[i];
  }
  const int hy_st = leg_v_index<kKind>(0, cassie::kHipYaw);
  y[3] = q(hy_st + 1);
  yd[3] = v(hy_st);
  if (with_acc) ydd[3] = (*a)(hy_st);
  if constexpr (!kSingleSupport) {
    for (int k = 0; k < 2; ++k) {
      y[4 + k] = rp[k];
      yd[4 + k] = rp_d[k];
      if (with_acc) ydd[4 + k] = rp_dd[k];
    }
  } else {
    point(foot_body<kKind>(1), zero, f, fd, fdd);
    for (int i = 0; i < 3; ++i) {
      y[4 + i] = c[i] - f[i];
      yd[4 + i] = cd[i] - fd[i];
      if (with_acc) ydd[4 + i] = cdd[i] - fdd[i];
    }
    const int hy_sw = leg_v_index<kKind>(1, cassie::kHipYaw);
    y[7] = q(hy_sw + 1);
    yd[7] = v(hy_sw);
    if (with_acc) ydd[7] = (*a)(hy_sw);
    const int fb = foot_body<kKind>(1);
    const dynamics::Vector3<S> d = kin.R_WB[fb] * geometry.sole_axis_foot[1].template cast<S>();
    const dynamics::Vector3<S> w = dynamics::angular_velocity_W(kin, fb);
    const dynamics::Vector3<S> dd = w.cross(d);
    y[8] = d(2);
    yd[8] = dd(2);
    if (with_acc) {
      dynamics::point_jacobian(model, kin, fb, zero, Jl, Ja);
      const dynamics::Vector3<S> wd = Ja.lazyProduct(*a) + dynamics::angular_bias_acceleration_W(kin, fb);
      const dynamics::Vector3<S> ddd = wd.cross(d) + w.cross(dd);
      ydd[8] = ddd(2);
    }
  }
}

// The whole evaluation on a model configuration (q, v, a) as given (deflected springs allowed):
// undeflect, kinematics, outputs. Returns false for a degenerate quaternion (outputs untouched).
template <typename S, CassieModelKind kKind, bool kSingleSupport>
bool gait_outputs(const dynamics::CassieModel<kKind>& model, const dynamics::CassieConstraintGeometry& geometry,
                  Eigen::Matrix<S, CassieModelTraits<kKind>::kNq, 1> q,
                  Eigen::Matrix<S, CassieModelTraits<kKind>::kNv, 1> v,
                  Eigen::Matrix<S, CassieModelTraits<kKind>::kNv, 1>* a, const S* rp, const S* rp_d,
                  const S* rp_dd, S* y, S* yd, S* ydd) {
  undeflect_legs<S, kKind>(geometry, q, v, a);
  dynamics::TreeKinematics<S, CassieModelTraits<kKind>::kBodies> kin;
  if (dynamics::compute_kinematics(model, q, v, kin) != dynamics::KinematicsStatus::kOk) return false;
  gait_outputs_from_kinematics<S, kKind, kSingleSupport>(model, geometry, kin, q, v, a, rp, rp_d, rp_dd, y, yd,
                                                         ydd);
  return true;
}

// ---------------------------------------------------------------------------------------------
// What the controller needs beyond y and ẏ: each leg's motor Jacobians with the pelvis orientation
// held (paper Sec. III-B, Y = ∂y^a/∂q restricted to the motor columns), from the same kinematics.
//   J_foot[side] (3 × 5): ∂p_foot_W/∂θ_m with R_WB fixed; the knee column carries the rigid
//                         tarsus, ∂/∂θ_k − ∂/∂θ_t (θ_t = c − θ_k); the foot column is zero (the
//                         foot origin is on the foot joint's axis).
//   J_pitch[side] (1 × 5): ∂d_z/∂θ_m of the sole axis d (the swing sole pitch output).
// For p̄_com − p_foot the Jacobian is −J_foot (p̄_com is on the pelvis).
// ---------------------------------------------------------------------------------------------
struct LegMotorJacobians {
  Eigen::Matrix<double, 3, kMotorsPerLeg> J_foot[2];
  Eigen::Matrix<double, 1, kMotorsPerLeg> J_pitch[2];
  double pitch_per_tarsus[2];  // ∂d_z/∂θ_tarsus (the shin spring's axis is parallel to it)
  Eigen::Vector3d foot_per_tarsus[2], foot_per_shin[2];  // ∂p_foot/∂θ of the tarsus and shin spring
};

constexpr cassie::LegJoint kMotorJoint[kMotorsPerLeg] = {cassie::kHipRoll, cassie::kHipYaw, cassie::kHipPitch,
                                                         cassie::kKnee, cassie::kFoot};

// Each column from the joint's own pose (every leg joint of these models is a hinge on the foot's
// chain): for joint j with world axis w = R_Wj a_j, ∂ω/∂θ_j = w and ∂p/∂θ_j = w × (p − p_j) —
// the columns dynamics::point_jacobian builds, without the 3 × nv matrices or the pelvis's six.
template <CassieModelKind kKind>
void leg_motor_jacobians(const dynamics::CassieModel<kKind>& model, const dynamics::CassieConstraintGeometry& geometry,
                         const dynamics::TreeKinematics<double, CassieModelTraits<kKind>::kBodies>& kin,
                         LegMotorJacobians& out) {
  using Traits = CassieModelTraits<kKind>;
  for (int side = 0; side < 2; ++side) {
    const int fb = foot_body<kKind>(side);
    const Eigen::Vector3d& p_foot = kin.p_WB[fb];
    auto column = [&](cassie::LegJoint joint, Eigen::Vector3d& lin, Eigen::Vector3d& ang) {
      const int b = dynamics::cassie_body<kKind>(static_cast<cassie::LegSide>(side), Traits::leg_joint_of(joint));
      ang = kin.R_WB[b] * model.bodies[b].axis;
      lin = ang.cross(p_foot - kin.p_WB[b]);
    };
    const Eigen::Vector3d d = kin.R_WB[fb] * geometry.sole_axis_foot[side];
    Eigen::Vector3d lin_t, ang_t;
    column(cassie::kTarsus, lin_t, ang_t);
    out.pitch_per_tarsus[side] = ang_t.cross(d)(2);
    out.foot_per_tarsus[side] = lin_t;
    if constexpr (kKind == CassieModelKind::kFull) {
      Eigen::Vector3d ang_s;
      column(cassie::kShin, out.foot_per_shin[side], ang_s);
    } else {
      out.foot_per_shin[side].setZero();
    }
    for (int m = 0; m < kMotorsPerLeg; ++m) {
      Eigen::Vector3d lin, ang;
      column(kMotorJoint[m], lin, ang);
      if (kMotorJoint[m] == cassie::kKnee) {
        lin -= lin_t;
        ang -= ang_t;
      }
      out.J_foot[side].col(m) = lin;
      out.J_pitch[side](0, m) = ang.cross(d)(2);
    }
  }
}

// The four hip and knee motor rates (or torques) of one leg for a task t: A u = t with
// A = [J_foot(:, 0..3) (3 rows); e_1ᵀ (the hip yaw row)], over hip roll, hip yaw, hip pitch, knee.
// The last row gives u_1 = t_3 at once; the rest is the 3 × 3 system M (u_0, u_2, u_3) =
// t_0..2 − c_1 t_3 with M = [c_0 c_2 c_3] (c_k the columns of J_foot), solved by its adjugate,
// M⁻¹ = [c_2 × c_3; c_3 × c_0; c_0 × c_2]ᵀ / det M. det A = det M (expansion along the last row).
// False (u zero) if |det A| ≤ 1e-6 (the straight knee) or the result is not finite. The same
// solution as a pivoted LU of A to rounding (tests/algorithms/control/test_walking_measurement.cpp).
inline bool solve_hip_knee(const Eigen::Matrix<double, 3, kMotorsPerLeg>& J, const Eigen::Vector4d& t,
                           Eigen::Vector4d& u) {
  const Eigen::Vector3d c0 = J.col(0), c1 = J.col(1), c2 = J.col(2), c3 = J.col(3);
  const Eigen::Vector3d r0 = c2.cross(c3), r1 = c3.cross(c0), r2 = c0.cross(c2);
  const double det = c0.dot(r0);
  if (!(std::fabs(det) > 1e-6)) {
    u.setZero();
    return false;
  }
  const Eigen::Vector3d b = t.head<3>() - c1 * t(3);
  u << r0.dot(b) / det, t(3), r1.dot(b) / det, r2.dot(b) / det;
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(u(i))) {
      u.setZero();
      return false;
    }
  }
  return true;
}

// ZYX Euler angles (roll φ, pitch θ, yaw ψ) of R = Rz(ψ) Ry(θ) Rx(φ).
inline void euler_zyx(const Eigen::Matrix3d& R, double* roll, double* pitch, double* yaw) {
  const double s = -R(2, 0);
  *pitch = std::asin(s > 1.0 ? 1.0 : (s < -1.0 ? -1.0 : s));
  *roll = std::atan2(R(2, 1), R(2, 2));
  *yaw = std::atan2(R(1, 0), R(0, 0));
}

// Euler-angle rates from the body angular velocity ω_B (inverse of ω_B = E(φ, θ)(φ̇, θ̇, ψ̇)):
//   φ̇ = ω_x + tanθ (sinφ ω_y + cosφ ω_z),  θ̇ = cosφ ω_y − sinφ ω_z,  ψ̇ = (sinφ ω_y + cosφ ω_z) / cosθ.
// |θ| stays far from π/2 on a standing or walking robot; cosθ is floored for finiteness.
inline void euler_zyx_rates(double roll, double pitch, const double* w_B, double* rates) {
  const double cr = std::cos(roll), sr = std::sin(roll);
  double cp = std::cos(pitch);
  if (cp < 1e-3) cp = 1e-3;
  const double sp = std::sin(pitch);
  const double a = sr * w_B[1] + cr * w_B[2];
  rates[0] = w_B[0] + sp / cp * a;
  rates[1] = cr * w_B[1] - sr * w_B[2];
  rates[2] = a / cp;
}

}  // namespace control
