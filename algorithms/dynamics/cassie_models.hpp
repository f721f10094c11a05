#pragma once
// Cassie's two rigid-body models of paper Sec. II-A as dynamics::RigidBodyModel, built from the
// one parameter table (algorithms/cassie/) — no physical number is restated here.
//
//   full model   (22 DOF): pelvis (free base) + per leg hip roll, hip yaw, hip pitch, knee, shin
//                (knee leaf spring), tarsus, heel spring, foot   — cassie::full_model_leg()
//   simple model (18 DOF): shin and heel spring welded at rest   — cassie::simple_model_leg()
// Achilles rod, foot crank and plantar rod are lumped into their parents by the table
// (reduced_model_tree.hpp), so these are trees; the achilles loop is the holonomic constraint Γ_f
// (cassie_constraints.hpp).
//
// Coordinates are exactly the firmware's (cassie_parameters.hpp): q = [p_WB; quat_WB (w x y z);
// left leg; right leg], v = [v_WB_W; ω_WB_B; left leg rates; right leg rates] — the kFree
// convention of rigid_body_model.hpp — and the same as qpos/qvel of the generated reduced MuJoCo
// models (host_sim/model/cassie_mjcf.hpp). Body numbering: 0 pelvis, then 1 + side·(joints per
// leg) + joint index. Each hinge is about the body's local z with MuJoCo's `ref` offset, and carries
// the table's reflected rotor inertia as armature.
#include <Eigen/Core>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "algorithms/cassie/reduced_model_tree.hpp"
#include "algorithms/dynamics/rigid_body_model.hpp"

namespace dynamics {

enum class CassieModelKind { kFull, kSimple };

template <CassieModelKind kKind>
struct CassieModelTraits;

template <>
struct CassieModelTraits<CassieModelKind::kFull> {
  static constexpr int kJointsPerLeg = cassie::kNumLegJoints;
  static constexpr int kNq = cassie::kFullNq;
  static constexpr int kNv = cassie::kFullNv;
  static constexpr int kHipPitch = cassie::kHipPitch;
  static constexpr int kKnee = cassie::kKnee;
  static constexpr int kTarsus = cassie::kTarsus;
  static constexpr int kFoot = cassie::kFoot;
  static constexpr int kHeelSpring = cassie::kHeelSpring;  // only the full model has it
  static constexpr int kShin = cassie::kShin;
  static constexpr int kBodies = 1 + 2 * kJointsPerLeg;
  // Index (within a leg) of the leg joint driven by each of the 5 motors of a leg.
  static constexpr int leg_joint_of(cassie::LegJoint j) { return j; }
};

template <>
struct CassieModelTraits<CassieModelKind::kSimple> {
  static constexpr int kJointsPerLeg = cassie::kNumSimpleLegJoints;
  static constexpr int kNq = cassie::kSimpleNq;
  static constexpr int kNv = cassie::kSimpleNv;
  static constexpr int kHipPitch = cassie::kSimpleHipPitch;
  static constexpr int kKnee = cassie::kSimpleKnee;
  static constexpr int kTarsus = cassie::kSimpleTarsus;
  static constexpr int kFoot = cassie::kSimpleFoot;
  static constexpr int kHeelSpring = -1;
  static constexpr int kShin = -1;
  static constexpr int kBodies = 1 + 2 * kJointsPerLeg;
  static constexpr int leg_joint_of(cassie::LegJoint j) {
    for (int k = 0; k < cassie::kNumSimpleLegJoints; ++k) {
      if (cassie::kSimpleToFull[k] == j) return k;
    }
    return -1;
  }
};

template <CassieModelKind kKind>
using CassieModel = RigidBodyModel<CassieModelTraits<kKind>::kBodies, CassieModelTraits<kKind>::kNq,
                                   CassieModelTraits<kKind>::kNv>;
using CassieFullModel = CassieModel<CassieModelKind::kFull>;
using CassieSimpleModel = CassieModel<CassieModelKind::kSimple>;

// Body index of leg joint `leg_joint` (the model's own per-leg index) on `side`.
template <CassieModelKind kKind>
constexpr int cassie_body(cassie::LegSide side, int leg_joint) {
  return 1 + static_cast<int>(side) * CassieModelTraits<kKind>::kJointsPerLeg + leg_joint;
}
// Velocity index of leg joint `leg_joint` on `side` (= 6 + side·joints per leg + joint).
template <CassieModelKind kKind>
constexpr int cassie_v_index(cassie::LegSide side, int leg_joint) {
  return 6 + static_cast<int>(side) * CassieModelTraits<kKind>::kJointsPerLeg + leg_joint;
}
template <CassieModelKind kKind>
constexpr int cassie_q_index(cassie::LegSide side, int leg_joint) {
  return 7 + static_cast<int>(side) * CassieModelTraits<kKind>::kJointsPerLeg + leg_joint;
}

namespace cassie_detail {

inline Eigen::Vector3d to_eigen(const cassie::Vec3& v) { return Eigen::Vector3d(v.x, v.y, v.z); }

inline Eigen::Matrix3d to_eigen(const cassie::Mat3& m) {
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out(i, j) = m.m[i][j];
  }
  return out;
}

inline SpatialInertia<double> to_spatial_inertia(const cassie::Inertial& in) {
  return spatial_inertia_from_com(in.mass_kg, to_eigen(in.com_m), to_eigen(cassie::to_matrix(in.inertia)));
}

template <typename LegTree, int kJoints, int B, int Nq, int Nv>
void add_leg(RigidBodyModel<B, Nq, Nv>& model, cassie::LegSide side, const LegTree& tree) {
  const cassie::LegTable table = cassie::leg_table(side);
  for (int j = 0; j < kJoints; ++j) {
    const cassie::TreeBody& tb = tree.body[j];
    Body& body = model.bodies[1 + static_cast<int>(side) * kJoints + j];
    body.parent = tb.parent == cassie::kParentPelvis ? 0 : 1 + static_cast<int>(side) * kJoints + tb.parent;
    body.joint = JointType::kRevolute;
    body.axis = Eigen::Vector3d::UnitZ();
    body.q_offset = tb.ref_rad;
    body.armature_kgm2 = table.body[tb.source_body].armature_kgm2;
    body.X_PJ.R_PC = to_eigen(cassie::to_matrix(tb.quat));
    body.X_PJ.p_PC = to_eigen(tb.pos_m);
    body.inertia = to_spatial_inertia(tb.inertial);
  }
}

template <int B, int Nq, int Nv>
void add_pelvis(RigidBodyModel<B, Nq, Nv>& model) {
  Body& pelvis = model.bodies[0];
  pelvis.parent = -1;
  pelvis.joint = JointType::kFree;
  pelvis.inertia = to_spatial_inertia(cassie::kPelvisInertial);
  model.gravity_mps2 = cassie::kGravity_m_s2;
}

}  // namespace cassie_detail

// The 22-DOF full model. Returns kOk unless the table and the q layout disagree.
inline ModelStatus make_cassie_full_model(CassieFullModel& model) {
  for (Body& body : model.bodies) body = Body();
  model.num_bodies = CassieModelTraits<CassieModelKind::kFull>::kBodies;
  cassie_detail::add_pelvis(model);
  for (cassie::LegSide side : {cassie::LegSide::kLeft, cassie::LegSide::kRight}) {
    cassie_detail::add_leg<cassie::FullLegTree, cassie::kNumLegJoints>(model, side, cassie::full_model_leg(side));
  }
  return finalize_model(model);
}

// The 18-DOF simple model (shin and heel spring welded).
inline ModelStatus make_cassie_simple_model(CassieSimpleModel& model) {
  for (Body& body : model.bodies) body = Body();
  model.num_bodies = CassieModelTraits<CassieModelKind::kSimple>::kBodies;
  cassie_detail::add_pelvis(model);
  for (cassie::LegSide side : {cassie::LegSide::kLeft, cassie::LegSide::kRight}) {
    cassie_detail::add_leg<cassie::SimpleLegTree, cassie::kNumSimpleLegJoints>(model, side,
                                                                               cassie::simple_model_leg(side));
  }
  return finalize_model(model);
}

}  // namespace dynamics
