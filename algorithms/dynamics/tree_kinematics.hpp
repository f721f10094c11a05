#pragma once
// Forward kinematics of a RigidBodyModel: per-body placement, world pose, spatial velocity and the
// velocity-product ("bias") acceleration, plus point and angular Jacobians built from them. This is
// the first pass shared by RNEA (inverse_dynamics.hpp), CRBA (mass_matrix.hpp) and the holonomic
// constraints (J_v and J̇_v q̇ of paper eq. eom).
//
// Recursion (Featherstone 2008, §5.3), body i with parent λ(i), joint motion subspace S_i:
//   X_i  = placement of body i in its parent (joint frame ∘ joint motion),
//   v_i  = X_i v_λ + S_i q̇_i,
//   c_i  = Ṡ_i q̇_i + v_i ×m (S_i q̇_i)       (the joint's velocity-product term),
//   a⁰_i = X_i a⁰_λ + c_i                    (acceleration at q̈ = 0, no gravity),
// all in body-i coordinates. For a revolute or prismatic joint S_i is a constant [axis; 0] or
// [0; axis]. For the free root S_0 = [0, 1; R_WBᵀ, 0] (columns: world linear velocity, body angular
// velocity), so v_0 = [ω_B; R_WBᵀ ṗ] and Ṡ_0 q̇_0 = [0; −ω_B × R_WBᵀ ṗ]; v_0 ×m v_0 = 0.
// The spatial acceleration in body coordinates is the time derivative of the body-coordinate
// velocity, so the classical acceleration of a body-fixed point r is
//   p̈ = R_WB (a_lin + α × r + ω × (v + ω × r)).
#include <Eigen/Core>
#include <array>
#include <cmath>

#include "algorithms/dynamics/rigid_body_model.hpp"
#include "algorithms/dynamics/spatial_algebra.hpp"

namespace dynamics {

enum class KinematicsStatus { kOk, kDegenerateQuaternion };

template <typename S, int kMaxBodies>
struct TreeKinematics {
  std::array<Pose<S>, kMaxBodies> X_parent;         // body i in its parent (or world)
  std::array<Matrix3<S>, kMaxBodies> R_WB;          // world-from-body rotation
  std::array<Vector3<S>, kMaxBodies> p_WB;          // body origin in world [m]
  std::array<SpatialVector<S>, kMaxBodies> v;       // body velocity, body coordinates
  std::array<SpatialVector<S>, kMaxBodies> c;       // joint velocity-product acceleration
  std::array<SpatialVector<S>, kMaxBodies> a_bias;  // acceleration at q̈ = 0, no gravity
};

// Column k of the motion subspace S_i (body-i coordinates). For the free root it depends on the
// body's orientation, hence `R_WB`.
template <typename S>
SpatialVector<S> motion_subspace_column(const Body& body, const Matrix3<S>& R_WB, int k) {
  SpatialVector<S> s = SpatialVector<S>::Zero();
  switch (body.joint) {
    case JointType::kRevolute:
      s.template head<3>() = body.axis.template cast<S>();
      break;
    case JointType::kPrismatic:
      s.template tail<3>() = body.axis.template cast<S>();
      break;
    case JointType::kFree:
      if (k < 3) {
        s.template tail<3>() = R_WB.row(k).transpose();
      } else {
        s(k - 3) = S(1);
      }
      break;
    case JointType::kFixed:
      break;
  }
  return s;
}

// A joint axis exactly along the joint frame's z (every Cassie joint, cassie_models.hpp: MuJoCo's
// convention), for which joint_placement and joint_axis_W take shortcuts.
inline bool axis_is_unit_z(const Eigen::Vector3d& axis) { return axis(0) == 0.0 && axis(1) == 0.0 && axis(2) == 1.0; }

// Placement of body `body` in its parent for joint configuration q (the body's own q entries).
// Returns false for a free joint whose quaternion is (near) zero. Always inlined (into the pose
// pass: a call per body cost ~20 instructions of ~300).
template <typename S, typename QVector>
EIGEN_ALWAYS_INLINE bool joint_placement(const Body& body, const QVector& q, Pose<S>& X) {
  const int iq = body.q_index;
  switch (body.joint) {
    case JointType::kFixed:
      X.R_PC = body.X_PJ.R_PC.template cast<S>();
      X.p_PC = body.X_PJ.p_PC.template cast<S>();
      return true;
    case JointType::kRevolute:
      if (axis_is_unit_z(body.axis)) {
        // A hinge about z: R_PJ Rz(θ) = [c r0 + s r1, c r1 − s r0, r2] for the columns r_k of R_PJ,
        // 12 products instead of Rodrigues' matrix and a 3 × 3 product (the same rotation).
        using std::cos;
        using std::sin;
        const S angle = S(q(iq)) - S(body.q_offset);
        const S c = cos(angle);
        const S s = sin(angle);
        const Eigen::Matrix3d& R = body.X_PJ.R_PC;
        for (int r = 0; r < 3; ++r) {
          X.R_PC(r, 0) = c * R(r, 0) + s * R(r, 1);
          X.R_PC(r, 1) = c * R(r, 1) - s * R(r, 0);
          X.R_PC(r, 2) = S(R(r, 2));
        }
      } else {
        X.R_PC = body.X_PJ.R_PC.template cast<S>() *
                 rotation_about_axis<S>(body.axis, S(q(iq)) - S(body.q_offset));
      }
      X.p_PC = body.X_PJ.p_PC.template cast<S>();
      return true;
    case JointType::kPrismatic:
      X.R_PC = body.X_PJ.R_PC.template cast<S>();
      X.p_PC = body.X_PJ.p_PC.template cast<S>() +
               (body.X_PJ.R_PC * body.axis).template cast<S>() * (S(q(iq)) - S(body.q_offset));
      return true;
    case JointType::kFree: {
      const S w = q(iq + 3), x = q(iq + 4), y = q(iq + 5), z = q(iq + 6);
      const S n2 = w * w + x * x + y * y + z * z;
      if (!(n2 > S(1e-12))) return false;
      X.R_PC = rotation_from_quaternion<S>(w, x, y, z);
      X.p_PC << q(iq), q(iq + 1), q(iq + 2);
      return true;
    }
  }
  return false;
}

// Poses only (enough for the mass matrix and for positions of points).
template <typename S, int B, int Nq, int Nv>
KinematicsStatus compute_poses(const RigidBodyModel<B, Nq, Nv>& model,
                               const Eigen::Matrix<S, Nq, 1>& q, TreeKinematics<S, B>& kin) {
  for (int i = 0; i < B && i < model.num_bodies; ++i) {
    const Body& body = model.bodies[i];
    if (!joint_placement<S>(body, q, kin.X_parent[i])) return KinematicsStatus::kDegenerateQuaternion;
    if (body.parent < 0) {
      kin.R_WB[i] = kin.X_parent[i].R_PC;
      kin.p_WB[i] = kin.X_parent[i].p_PC;
    } else {
      // noalias: the products are written in place (no temporary; the operands are other bodies').
      kin.R_WB[i].noalias() = kin.R_WB[body.parent] * kin.X_parent[i].R_PC;
      kin.p_WB[i] = kin.p_WB[body.parent];
      kin.p_WB[i].noalias() += kin.R_WB[body.parent] * kin.X_parent[i].p_PC;
    }
  }
  return KinematicsStatus::kOk;
}

// Poses, velocities and bias accelerations (see the file comment for the recursion).
template <typename S, int B, int Nq, int Nv>
KinematicsStatus compute_kinematics(const RigidBodyModel<B, Nq, Nv>& model,
                                    const Eigen::Matrix<S, Nq, 1>& q,
                                    const Eigen::Matrix<S, Nv, 1>& qd, TreeKinematics<S, B>& kin) {
  const KinematicsStatus status = compute_poses(model, q, kin);
  if (status != KinematicsStatus::kOk) return status;
  for (int i = 0; i < B && i < model.num_bodies; ++i) {
    const Body& body = model.bodies[i];
    const int iv = body.v_index;
    if (body.joint == JointType::kFree) {
      const Vector3<S> v_lin_W(qd(iv), qd(iv + 1), qd(iv + 2));
      const Vector3<S> w_B(qd(iv + 3), qd(iv + 4), qd(iv + 5));
      const Vector3<S> v_lin_B = kin.R_WB[i].transpose() * v_lin_W;
      kin.v[i].template head<3>() = w_B;
      kin.v[i].template tail<3>() = v_lin_B;
      kin.c[i].template head<3>().setZero();
      kin.c[i].template tail<3>() = -w_B.cross(v_lin_B);
      kin.a_bias[i] = kin.c[i];
      continue;
    }
    SpatialVector<S> v_parent = SpatialVector<S>::Zero();
    SpatialVector<S> a_parent = SpatialVector<S>::Zero();
    if (body.parent >= 0) {
      v_parent = motion_to_child(kin.X_parent[i], kin.v[body.parent]);
      a_parent = motion_to_child(kin.X_parent[i], kin.a_bias[body.parent]);
    }
    if (body.joint == JointType::kFixed) {
      kin.v[i] = v_parent;
      kin.c[i].setZero();
    } else {
      const SpatialVector<S> v_joint = motion_subspace_column<S>(body, kin.R_WB[i], 0) * qd(iv);
      kin.v[i] = v_parent + v_joint;
      kin.c[i] = cross_motion(kin.v[i], v_joint);
    }
    kin.a_bias[i] = a_parent + kin.c[i];
  }
  return KinematicsStatus::kOk;
}

// World direction R_WB a of a 1-DOF joint's axis a (a hinge about z: the third column). Always
// inlined: a call per joint of body_velocity cost as much as the arithmetic (callgrind).
template <typename S>
EIGEN_ALWAYS_INLINE Vector3<S> joint_axis_W(const Body& body, const Matrix3<S>& R_WB) {
  if (axis_is_unit_z(body.axis)) return R_WB.col(2);
  return R_WB * body.axis.template cast<S>();
}

// The velocity of body `b` alone (body coordinates, as kin.v[b]) from the poses of compute_poses
// and q̇: the columns of point_jacobian at b's origin times q̇, summed over b's ancestors j,
//   ω_W = Σ_j R_Wj s_ω q̇_j,   ṗ_W = Σ_j (R_Wj s_v + R_Wj s_ω × (p_b − p_j)) q̇_j,
// then v_b = [R_Wbᵀ ω_W; R_Wbᵀ ṗ_W]. For the free root the sum is ω_W = R_W0 ω_0 and
// ṗ_W = v_0 + ω_W × (p_b − p_0). The same velocity as the recursive pass to rounding, cheaper when a
// few bodies' velocities are all that is needed (the walking controller reads the pelvis's and the
// feet's: 3 of 17 bodies, 2 kHz).
template <typename S, int B, int Nq, int Nv>
SpatialVector<S> body_velocity(const RigidBodyModel<B, Nq, Nv>& model, const TreeKinematics<S, B>& kin, int b,
                               const Eigen::Matrix<S, Nv, 1>& qd) {
  Vector3<S> w_W = Vector3<S>::Zero();
  Vector3<S> v_W = Vector3<S>::Zero();
  const Vector3<S>& p_b = kin.p_WB[b];
  int j = b;
  for (int depth = 0; depth < B && j >= 0; ++depth) {
    const Body& body = model.bodies[j];
    const int iv = body.v_index;
    switch (body.joint) {
      case JointType::kRevolute: {
        const Vector3<S> w_j = joint_axis_W(body, kin.R_WB[j]) * qd(iv);
        w_W += w_j;
        v_W += w_j.cross(p_b - kin.p_WB[j]);
        break;
      }
      case JointType::kPrismatic:
        v_W += joint_axis_W(body, kin.R_WB[j]) * qd(iv);
        break;
      case JointType::kFree: {
        const Vector3<S> w_j = kin.R_WB[j] * Vector3<S>(qd(iv + 3), qd(iv + 4), qd(iv + 5));
        w_W += w_j;
        v_W += Vector3<S>(qd(iv), qd(iv + 1), qd(iv + 2)) + w_j.cross(p_b - kin.p_WB[j]);
        break;
      }
      case JointType::kFixed:
        break;
    }
    j = body.parent;
  }
  SpatialVector<S> v;
  v.template head<3>() = kin.R_WB[b].transpose() * w_W;
  v.template tail<3>() = kin.R_WB[b].transpose() * v_W;
  return v;
}

// World-frame Jacobians of a point fixed on body `b` at r_B (body coordinates):
//   ṗ_W = J_lin_W q̇,   ω_W = J_ang_W q̇.
// Column of DOF k on an ancestor j with subspace column s = [s_ω; s_v] (j coordinates):
//   ω = R_Wj s_ω,   ṗ = R_Wj s_v + ω × (p_W − p_Wj).
template <typename S, int B, int Nq, int Nv>
void point_jacobian(const RigidBodyModel<B, Nq, Nv>& model, const TreeKinematics<S, B>& kin, int b,
                    const Vector3<S>& r_B, Eigen::Matrix<S, 3, Nv>& J_lin_W,
                    Eigen::Matrix<S, 3, Nv>& J_ang_W) {
  J_lin_W.setZero();
  J_ang_W.setZero();
  const Vector3<S> p_W = kin.p_WB[b] + kin.R_WB[b] * r_B;
  int j = b;
  for (int depth = 0; depth < B && j >= 0; ++depth) {
    const Body& body = model.bodies[j];
    const int nv = joint_nv(body.joint);
    for (int k = 0; k < nv; ++k) {
      const SpatialVector<S> s = motion_subspace_column<S>(body, kin.R_WB[j], k);
      const Vector3<S> w = kin.R_WB[j] * s.template head<3>();
      const Vector3<S> lin = kin.R_WB[j] * s.template tail<3>() + w.cross(p_W - kin.p_WB[j]);
      J_ang_W.col(body.v_index + k) = w;
      J_lin_W.col(body.v_index + k) = lin;
    }
    j = body.parent;
  }
}

// World position of a body-fixed point.
template <typename S, int B>
Vector3<S> point_position_W(const TreeKinematics<S, B>& kin, int b, const Vector3<S>& r_B) {
  return kin.p_WB[b] + kin.R_WB[b] * r_B;
}

// World velocity of a body-fixed point: R_WB (v + ω × r).
template <typename S, int B>
Vector3<S> point_velocity_W(const TreeKinematics<S, B>& kin, int b, const Vector3<S>& r_B) {
  const Vector3<S> w = kin.v[b].template head<3>();
  return kin.R_WB[b] * (kin.v[b].template tail<3>() + w.cross(r_B));
}

// J̇ q̇ of the point Jacobian: the classical acceleration of the point at q̈ = 0, without gravity,
//   R_WB (a_lin + α × r + ω × (v + ω × r)).
template <typename S, int B>
Vector3<S> point_bias_acceleration_W(const TreeKinematics<S, B>& kin, int b, const Vector3<S>& r_B) {
  const Vector3<S> w = kin.v[b].template head<3>();
  const Vector3<S> v_point = kin.v[b].template tail<3>() + w.cross(r_B);
  const Vector3<S> alpha = kin.a_bias[b].template head<3>();
  const Vector3<S> a = kin.a_bias[b].template tail<3>() + alpha.cross(r_B) + w.cross(v_point);
  return kin.R_WB[b] * a;
}

// World angular velocity of body b, and J̇_ang q̇ = d/dt(R_WB ω_B) at q̈ = 0 = R_WB α_bias.
template <typename S, int B>
Vector3<S> angular_velocity_W(const TreeKinematics<S, B>& kin, int b) {
  return kin.R_WB[b] * kin.v[b].template head<3>();
}
template <typename S, int B>
Vector3<S> angular_bias_acceleration_W(const TreeKinematics<S, B>& kin, int b) {
  return kin.R_WB[b] * kin.a_bias[b].template head<3>();
}

}  // namespace dynamics
