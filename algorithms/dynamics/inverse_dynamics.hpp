#pragma once
// Recursive Newton–Euler inverse dynamics (RNEA; Featherstone 2008, §5.3, Table 5.1):
//   τ = ID(q, q̇, q̈) = D(q) q̈ + h(q, q̇),
// so h(q, q̇) = C(q, q̇) q̇ + G(q) of paper eq. eom is ID(q, q̇, 0) and G(q) is ID(q, 0, 0).
//
// Forward pass, body coordinates, gravity entered as a fictitious upward acceleration of the world
// (a_world = [0; 0, 0, +g], g = model.gravity_mps2, so gravity acts along world −z):
//   a_i = X_i a_λ + S_i q̈_i + c_i,      f_i = I_i a_i + v_i ×f (I_i v_i),
// with X_i, v_i and c_i from tree_kinematics.hpp. Backward pass:
//   τ_i = S_iᵀ f_i,   f_λ += X_iᵀ f_i.
// For the free root S_0ᵀ f = [R_WB f_lin; n_B]: the generalized force on the base is the world-frame
// force and the body-frame moment about the body origin (MuJoCo's free-joint convention).
// Reflected rotor inertia adds armature_k q̈_k, matching MuJoCo's mass matrix (dof_armature).
// Joint damping and springs are not part of h (see cassie_springs in the Cassie models).
#include <Eigen/Core>
#include <array>

#include "algorithms/dynamics/rigid_body_model.hpp"
#include "algorithms/dynamics/spatial_algebra.hpp"
#include "algorithms/dynamics/tree_kinematics.hpp"

namespace dynamics {

template <typename S, int kMaxBodies>
struct RneaWorkspace {
  std::array<SpatialVector<S>, kMaxBodies> a;
  std::array<SpatialVector<S>, kMaxBodies> f;
};

// τ = D(q) q̈ + h(q, q̇). `kin` must come from compute_kinematics at (q, q̇).
template <typename S, int B, int Nq, int Nv>
void inverse_dynamics(const RigidBodyModel<B, Nq, Nv>& model, const TreeKinematics<S, B>& kin,
                      const Eigen::Matrix<S, Nv, 1>& qdd, Eigen::Matrix<S, Nv, 1>& tau,
                      RneaWorkspace<S, B>& ws) {
  SpatialVector<S> a_world = SpatialVector<S>::Zero();
  a_world(5) = S(model.gravity_mps2);
  for (int i = 0; i < B && i < model.num_bodies; ++i) {
    const Body& body = model.bodies[i];
    const SpatialVector<S>& a_parent = body.parent >= 0 ? ws.a[body.parent] : a_world;
    SpatialVector<S> a = motion_to_child(kin.X_parent[i], a_parent) + kin.c[i];
    const int nv = joint_nv(body.joint);
    for (int k = 0; k < nv; ++k) {
      a += motion_subspace_column<S>(body, kin.R_WB[i], k) * qdd(body.v_index + k);
    }
    ws.a[i] = a;
    ws.f[i] = apply_inertia(body.inertia, a) +
              cross_force(kin.v[i], apply_inertia(body.inertia, kin.v[i]));
  }
  for (int i = B - 1; i >= 0; --i) {
    if (i >= model.num_bodies) continue;
    const Body& body = model.bodies[i];
    const int nv = joint_nv(body.joint);
    for (int k = 0; k < nv; ++k) {
      const int iv = body.v_index + k;
      tau(iv) = motion_subspace_column<S>(body, kin.R_WB[i], k).dot(ws.f[i]);
      if (nv == 1) tau(iv) += S(body.armature_kgm2) * qdd(iv);
    }
    if (body.parent >= 0) ws.f[body.parent] += force_to_parent(kin.X_parent[i], ws.f[i]);
  }
}

// h(q, q̇) = C(q, q̇) q̇ + G(q) = ID(q, q̇, 0).
template <typename S, int B, int Nq, int Nv>
void bias_forces(const RigidBodyModel<B, Nq, Nv>& model, const TreeKinematics<S, B>& kin,
                 Eigen::Matrix<S, Nv, 1>& h, RneaWorkspace<S, B>& ws) {
  const Eigen::Matrix<S, Nv, 1> zero = Eigen::Matrix<S, Nv, 1>::Zero();
  inverse_dynamics(model, kin, zero, h, ws);
}

}  // namespace dynamics
