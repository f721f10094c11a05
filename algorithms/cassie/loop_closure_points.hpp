#pragma once
// Points that close Cassie's two kinematic loops per leg (facts "Closed kinematic loops"),
// derived at compile time from the parameter table exactly as MuJoCo derives the second point of
// a `connect` equality: the rod end is carried to the other body at qpos0 (every hinge at its ref,
// every ball at identity). So at qpos0 the achilles distance is exactly kAchillesRodLength_m.
//
//  achilles loop: ball joint on hip-pitch (achilles-rod body origin) — rod of length 0.5012 —
//                 point on the heel spring (facts compiled: 0.119434 −0.008663 ∓0.001568)
//  plantar loop:  crank on tarsus — plantar rod of length 0.35012 — point on the foot
//                 (facts compiled: 0.055120 0.006000 ±0.014840)
#include "algorithms/cassie/cassie_parameters.hpp"

namespace cassie {

struct Pose {
  Vec3 p;  // child origin in the parent
  Quat q;  // child orientation in the parent
};
constexpr Pose compose(const Pose& a, const Pose& b) { return {a.p + rotate(a.q, b.p), a.q * b.q}; }
constexpr Pose inverse(const Pose& a) {
  const Quat qi = conjugate(a.q);
  return {-1.0 * rotate(qi, a.p), qi};
}
constexpr Vec3 transform(const Pose& a, const Vec3& v) { return a.p + rotate(a.q, v); }

// Pose of a body in its parent at joint value `angle_rad` (hinge: q_PB ⊗ Rz(angle − ref)).
constexpr Pose hinge_pose(const BodyParams& b, double angle_rad) {
  return {b.pos_m, b.quat * rot_z_quat_from_angle(angle_rad - b.ref_rad)};
}
// Pose at qpos0 (XML pose).
constexpr Pose xml_pose(const BodyParams& b) { return {b.pos_m, b.quat}; }

// Achilles ball joint centre in the hip-pitch frame.
constexpr Vec3 achilles_ball_in_hip_pitch(LegSide side) {
  return leg_table(side).body[kBodyAchillesRod].pos_m;
}

// Achilles connect point in the heel-spring frame (derived at qpos0).
constexpr Vec3 achilles_point_in_heel_spring(LegSide side) {
  const LegTable t = leg_table(side);
  const Pose hp_heel = compose(
      compose(compose(xml_pose(t.body[kBodyKnee]), xml_pose(t.body[kBodyShin])),
              xml_pose(t.body[kBodyTarsus])),
      xml_pose(t.body[kBodyHeelSpring]));
  const Vec3 rod_end_hp = transform(xml_pose(t.body[kBodyAchillesRod]), kAchillesRodEnd_rod);
  return transform(inverse(hp_heel), rod_end_hp);
}

// Plantar connect point in the foot frame (derived at qpos0).
constexpr Vec3 plantar_point_in_foot(LegSide side) {
  const LegTable t = leg_table(side);
  const Pose tarsus_rod = compose(xml_pose(t.body[kBodyFootCrank]), xml_pose(t.body[kBodyPlantarRod]));
  const Vec3 rod_end_tarsus = transform(tarsus_rod, kPlantarRodEnd_rod);
  return transform(inverse(xml_pose(t.body[kBodyFoot])), rod_end_tarsus);
}

}  // namespace cassie
