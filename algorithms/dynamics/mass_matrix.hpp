#pragma once
// Composite-rigid-body algorithm (CRBA; Featherstone 2008, §6.2, Table 6.2) for the joint-space
// mass matrix D(q) of paper eq. eom.
//
// Composite inertias, leaves to root:  I^c_i = I_i + Σ_{children j} X_jᵀ I^c_j X_j.
// Then for every DOF column s of body i:  F = I^c_i s,  D(i, i') = s'ᵀ F for the DOFs s' of body i,
// and walking to the root, F ← X_jᵀ F (force transform to the parent), D(j, i) = D(i, j) = s_jᵀ F
// for each ancestor DOF. The composite inertia transform uses the compact form of
// spatial_algebra.hpp (inertia_to_parent). Reflected rotor inertia is added on the diagonal
// (MuJoCo's dof_armature). Only the poses of `kin` are used (compute_poses suffices).
#include <Eigen/Core>
#include <array>

#include "algorithms/dynamics/rigid_body_model.hpp"
#include "algorithms/dynamics/spatial_algebra.hpp"
#include "algorithms/dynamics/tree_kinematics.hpp"

namespace dynamics {

template <typename S, int kMaxBodies>
struct CrbaWorkspace {
  std::array<SpatialInertia<S>, kMaxBodies> composite;
};

template <typename S, int B, int Nq, int Nv>
void mass_matrix(const RigidBodyModel<B, Nq, Nv>& model, const TreeKinematics<S, B>& kin,
                 Eigen::Matrix<S, Nv, Nv>& D, CrbaWorkspace<S, B>& ws) {
  D.setZero();
  for (int i = 0; i < B && i < model.num_bodies; ++i) {
    ws.composite[i] = cast_inertia<S>(model.bodies[i].inertia);
  }
  for (int i = B - 1; i > 0; --i) {
    if (i >= model.num_bodies) continue;
    const int parent = model.bodies[i].parent;
    if (parent >= 0) add_inertia(ws.composite[parent], inertia_to_parent(kin.X_parent[i], ws.composite[i]));
  }
  for (int i = 0; i < B && i < model.num_bodies; ++i) {
    const Body& body = model.bodies[i];
    const int nv = joint_nv(body.joint);
    for (int k = 0; k < nv; ++k) {
      const int col = body.v_index + k;
      SpatialVector<S> F = apply_inertia(ws.composite[i], motion_subspace_column<S>(body, kin.R_WB[i], k));
      for (int k2 = 0; k2 < nv; ++k2) {
        D(body.v_index + k2, col) = motion_subspace_column<S>(body, kin.R_WB[i], k2).dot(F);
      }
      if (nv == 1) D(col, col) += S(body.armature_kgm2);
      int j = i;
      for (int depth = 0; depth < B; ++depth) {
        const int parent = model.bodies[j].parent;
        if (parent < 0) break;
        F = force_to_parent(kin.X_parent[j], F);
        j = parent;
        const Body& ancestor = model.bodies[j];
        const int nv_a = joint_nv(ancestor.joint);
        for (int k2 = 0; k2 < nv_a; ++k2) {
          const int row = ancestor.v_index + k2;
          D(row, col) = motion_subspace_column<S>(ancestor, kin.R_WB[j], k2).dot(F);
          D(col, row) = D(row, col);
        }
      }
    }
  }
}

}  // namespace dynamics
