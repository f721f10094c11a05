#pragma once
// Description of a kinematic tree of rigid bodies (Featherstone's model, Pinocchio's Model/Data
// split: this is the const model; tree_kinematics.hpp holds the per-call data).
//
// Bodies are numbered 0..num_bodies−1 in topological order (parent index < own index); parent −1
// is the world. Each body carries exactly one joint connecting it to its parent:
//   kRevolute   1 DOF, rotation θ = q − q_offset about the unit `axis` of the joint frame;
//   kPrismatic  1 DOF, translation (q − q_offset)·axis along the joint frame's `axis`;
//   kFixed      0 DOF (a weld; the body moves with its parent);
//   kFree       6 DOF floating base, only on a root body (parent −1). q = [p_WB (3); quaternion
//               w x y z (4)], q̇ = [v_WB_W (3): linear velocity of the body origin in world
//               coordinates; ω_WB_B (3): angular velocity in body coordinates]. This is MuJoCo's
//               free-joint convention, and also what MuJoCo's three world-axis slide joints + a
//               ball joint on one body give (Cassie's cassie.xml pelvis).
// The joint frame J is fixed in the parent at `X_PJ` (R_PJ, p_PJ); the body frame B coincides with J
// at q = q_offset, and moves with the joint otherwise. For kFree, X_PJ must be the identity: the
// body pose is q itself. Inertia is about the body origin in body coordinates.
// `armature` adds a reflected rotor inertia (kg m²) to the joint's diagonal of the mass matrix, as
// MuJoCo's dof_armature does.
//
// Sizes: kMaxBodies bounds every loop; kNq and kNv (configuration and velocity dimensions) are
// compile-time so that all vectors and matrices are fixed-size. `finalize_model` checks the
// description against them and assigns each body its q and v addresses.
#include <Eigen/Core>
#include <array>

#include "algorithms/dynamics/spatial_algebra.hpp"

namespace dynamics {

enum class JointType { kFixed, kRevolute, kPrismatic, kFree };

struct Body {
  int parent = -1;
  JointType joint = JointType::kFixed;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit, joint frame (1-DOF joints)
  double q_offset = 0.0;                            // joint value at which B coincides with J
  double armature_kgm2 = 0.0;                       // 1-DOF joints only
  Pose<double> X_PJ;                                // joint frame in the parent frame
  SpatialInertia<double> inertia;                   // about the body origin, body coordinates
  // Filled by finalize_model:
  int q_index = 0;
  int v_index = 0;
};

constexpr int joint_nq(JointType type) {
  return type == JointType::kFree ? 7 : (type == JointType::kFixed ? 0 : 1);
}
constexpr int joint_nv(JointType type) {
  return type == JointType::kFree ? 6 : (type == JointType::kFixed ? 0 : 1);
}

template <int kMaxBodies_, int kNq_, int kNv_>
struct RigidBodyModel {
  static constexpr int kMaxBodies = kMaxBodies_;
  static constexpr int kNq = kNq_;
  static constexpr int kNv = kNv_;
  int num_bodies = 0;
  std::array<Body, kMaxBodies> bodies;
  double gravity_mps2 = 9.81;  // along world −z
};

enum class ModelStatus {
  kOk,
  kTooManyBodies,
  kParentNotBeforeChild,   // parent index ≥ own index, or < −1
  kFreeJointNotAtRoot,     // kFree with a parent, or with a non-identity X_PJ
  kAxisNotUnit,            // |axis| differs from 1 by more than 1e-9 on a 1-DOF joint
  kNegativeMass,
  kDimensionMismatch,      // Σ joint nq ≠ kNq or Σ joint nv ≠ kNv
};

// Checks the model and assigns q_index / v_index in body order. Call once after filling bodies.
template <int B, int Nq, int Nv>
ModelStatus finalize_model(RigidBodyModel<B, Nq, Nv>& model) {
  if (model.num_bodies < 0 || model.num_bodies > B) return ModelStatus::kTooManyBodies;
  int nq = 0;
  int nv = 0;
  for (int i = 0; i < B && i < model.num_bodies; ++i) {
    Body& body = model.bodies[i];
    if (body.parent < -1 || body.parent >= i) return ModelStatus::kParentNotBeforeChild;
    if (body.joint == JointType::kFree) {
      const bool identity = (body.X_PJ.R_PC - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() == 0.0 &&
                            body.X_PJ.p_PC.cwiseAbs().maxCoeff() == 0.0;
      if (body.parent != -1 || !identity) return ModelStatus::kFreeJointNotAtRoot;
    }
    if (body.joint == JointType::kRevolute || body.joint == JointType::kPrismatic) {
      const double n = body.axis.norm();
      if (!(n > 1.0 - 1e-9 && n < 1.0 + 1e-9)) return ModelStatus::kAxisNotUnit;
    }
    if (!(body.inertia.mass_kg >= 0.0)) return ModelStatus::kNegativeMass;
    body.q_index = nq;
    body.v_index = nv;
    nq += joint_nq(body.joint);
    nv += joint_nv(body.joint);
  }
  if (nq != Nq || nv != Nv) return ModelStatus::kDimensionMismatch;
  return ModelStatus::kOk;
}

}  // namespace dynamics
