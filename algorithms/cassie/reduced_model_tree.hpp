#pragma once
// Body trees of the two rigid-body models of paper Sec. II-A, derived at compile time from the
// parameter table. The rods of the 6-bar mechanism are not coordinates of these models; their
// masses are lumped rigidly into a parent so both models keep the total mass 33.312 kg:
//   achilles rod → hip-pitch, at the rod's qpos0 orientation (ball joint at identity);
//   knee-spring (jointless) → knee;
//   foot-crank and plantar rod → tarsus, at the initial configuration (crank −1.5244 rad,
//   plantar rod +1.5244 rad, facts "Initial configuration").
// Full model (22 DOF): per leg 8 bodies, one hinge each, index = LegJoint.
// Simple model (18 DOF): shin and heel spring welded at 0 rad: shin → knee, heel spring → tarsus;
// per leg 6 bodies, index = SimpleLegJoint.
// Every body's hinge is about its local z through its origin; body orientation at joint angle θ is
// quat ⊗ Rz(θ − ref_rad). Joint limits, damping and armature: table.body[source_body].
#include "algorithms/cassie/loop_closure_points.hpp"

namespace cassie {

struct TreeBody {
  const char* name;   // without side prefix
  int parent;         // index in the same tree, or kParentPelvis
  Vec3 pos_m;         // in the parent (at the parent's joint angle = its ref)
  Quat quat;          // in the parent
  double ref_rad;
  LegBody source_body;  // sim-model body whose joint this is
  Inertial inertial;    // lumped, body frame
};

// Adds `child`, rigidly attached at `pose` (child frame in the parent frame), to `parent`.
constexpr Inertial lump(const Inertial& parent, const Inertial& child, const Pose& pose) {
  const double m = parent.mass_kg + child.mass_kg;
  const Vec3 c_child = transform(pose, child.com_m);
  const Vec3 c = (1.0 / m) * (parent.mass_kg * parent.com_m + child.mass_kg * c_child);
  const SymInertia i = parent.inertia + point_mass_inertia(parent.mass_kg, parent.com_m - c) +
                       rotate_inertia(to_matrix(pose.q), child.inertia) +
                       point_mass_inertia(child.mass_kg, c_child - c);
  return {m, c, i};
}

constexpr TreeBody tree_body(const BodyParams& b, int parent, const Inertial& inertial, LegBody src) {
  return {b.name, parent, b.pos_m, b.quat, b.ref_rad, src, inertial};
}

// Inertial of the tarsus with crank and plantar rod lumped at the initial configuration.
constexpr Inertial tarsus_with_foot_linkage(LegSide side) {
  const LegTable t = leg_table(side);
  const SimLegConfiguration c = initial_configuration(side);
  const Pose crank = hinge_pose(t.body[kBodyFootCrank], c.foot_crank_rad);
  const Pose rod = compose(crank, hinge_pose(t.body[kBodyPlantarRod], c.plantar_rod_rad));
  return lump(lump(t.body[kBodyTarsus].inertial, t.body[kBodyFootCrank].inertial, crank),
              t.body[kBodyPlantarRod].inertial, rod);
}
constexpr Inertial hip_pitch_with_achilles(LegSide side) {
  const LegTable t = leg_table(side);
  return lump(t.body[kBodyHipPitch].inertial, t.body[kBodyAchillesRod].inertial,
              xml_pose(t.body[kBodyAchillesRod]));
}
constexpr Inertial knee_with_spring(LegSide side) {
  const LegTable t = leg_table(side);
  return lump(t.body[kBodyKnee].inertial, t.body[kBodyKneeSpring].inertial,
              xml_pose(t.body[kBodyKneeSpring]));
}

struct FullLegTree {
  TreeBody body[kNumLegJoints];
};
struct SimpleLegTree {
  TreeBody body[kNumSimpleLegJoints];
};

constexpr FullLegTree full_model_leg(LegSide side) {
  const LegTable t = leg_table(side);
  FullLegTree f{};
  f.body[kHipRoll] = tree_body(t.body[kBodyHipRoll], kParentPelvis, t.body[kBodyHipRoll].inertial, kBodyHipRoll);
  f.body[kHipYaw] = tree_body(t.body[kBodyHipYaw], kHipRoll, t.body[kBodyHipYaw].inertial, kBodyHipYaw);
  f.body[kHipPitch] = tree_body(t.body[kBodyHipPitch], kHipYaw, hip_pitch_with_achilles(side), kBodyHipPitch);
  f.body[kKnee] = tree_body(t.body[kBodyKnee], kHipPitch, knee_with_spring(side), kBodyKnee);
  f.body[kShin] = tree_body(t.body[kBodyShin], kKnee, t.body[kBodyShin].inertial, kBodyShin);
  f.body[kTarsus] = tree_body(t.body[kBodyTarsus], kShin, tarsus_with_foot_linkage(side), kBodyTarsus);
  f.body[kHeelSpring] =
      tree_body(t.body[kBodyHeelSpring], kTarsus, t.body[kBodyHeelSpring].inertial, kBodyHeelSpring);
  f.body[kFoot] = tree_body(t.body[kBodyFoot], kTarsus, t.body[kBodyFoot].inertial, kBodyFoot);
  return f;
}

constexpr SimpleLegTree simple_model_leg(LegSide side) {
  const LegTable t = leg_table(side);
  SimpleLegTree s{};
  s.body[kSimpleHipRoll] = tree_body(t.body[kBodyHipRoll], kParentPelvis, t.body[kBodyHipRoll].inertial, kBodyHipRoll);
  s.body[kSimpleHipYaw] = tree_body(t.body[kBodyHipYaw], kSimpleHipRoll, t.body[kBodyHipYaw].inertial, kBodyHipYaw);
  s.body[kSimpleHipPitch] =
      tree_body(t.body[kBodyHipPitch], kSimpleHipYaw, hip_pitch_with_achilles(side), kBodyHipPitch);
  const Pose shin = hinge_pose(t.body[kBodyShin], kShinSpringRest_rad);
  s.body[kSimpleKnee] = tree_body(t.body[kBodyKnee], kSimpleHipPitch,
                                  lump(knee_with_spring(side), t.body[kBodyShin].inertial, shin), kBodyKnee);
  // Tarsus hangs from the knee through the welded shin.
  const Pose knee_tarsus = compose(shin, xml_pose(t.body[kBodyTarsus]));
  const Pose heel = hinge_pose(t.body[kBodyHeelSpring], kHeelSpringRest_rad);
  TreeBody tarsus = tree_body(t.body[kBodyTarsus], kSimpleKnee,
                              lump(tarsus_with_foot_linkage(side), t.body[kBodyHeelSpring].inertial, heel),
                              kBodyTarsus);
  tarsus.pos_m = knee_tarsus.p;
  tarsus.quat = knee_tarsus.q;
  s.body[kSimpleTarsus] = tarsus;
  s.body[kSimpleFoot] = tree_body(t.body[kBodyFoot], kSimpleTarsus, t.body[kBodyFoot].inertial, kBodyFoot);
  return s;
}

}  // namespace cassie
