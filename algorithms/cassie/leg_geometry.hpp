#pragma once
// Run-time (Eigen) form of one leg of the 22-DOF tree, built once from the parameter table
// (reduced_model_tree.hpp, loop_closure_points.hpp). This is the const "model" the firmware-grade
// kinematics reads; it holds no state and allocates nothing.
#include <Eigen/Core>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "algorithms/cassie/loop_closure_points.hpp"
#include "algorithms/cassie/reduced_model_tree.hpp"

namespace cassie {

using LegVector = Eigen::Matrix<double, kNumLegJoints, 1>;        // LegJoint order
using ActiveVector = Eigen::Matrix<double, kNumActive, 1>;        // kActiveJoints order
using LegJacobian = Eigen::Matrix<double, 3, kNumLegJoints>;      // d(point)/d(leg joints)
using FullJacobian = Eigen::Matrix<double, 3, kFullNv>;           // d(point)/d(v), v of the 22-DOF model

inline Eigen::Vector3d to_eigen(const Vec3& v) { return {v.x, v.y, v.z}; }
inline Eigen::Matrix3d to_eigen(const Mat3& m) {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r(i, j) = m.m[i][j];
  }
  return r;
}

struct LegGeometry {
  LegSide side;
  int parent[kNumLegJoints];                 // LegJoint index, or kParentPelvis
  Eigen::Vector3d p_parent_m[kNumLegJoints]; // body origin (= joint centre) in the parent frame
  Eigen::Matrix3d R_parent[kNumLegJoints];   // body orientation in the parent at joint = ref
  double ref_rad[kNumLegJoints];
  Eigen::Vector3d achilles_ball_hip_pitch_m;     // rod ball joint, hip-pitch frame
  Eigen::Vector3d achilles_point_heel_spring_m;  // rod end connect point, heel-spring frame
  Eigen::Vector3d ankle_tarsus_m;                // foot joint origin (paper's end effector), tarsus frame
  Eigen::Vector3d toe_foot_m;                    // foot capsule end points, foot frame
  Eigen::Vector3d heel_foot_m;
  double achilles_length_m;
  double mass_kg[kNumLegJoints];             // lumped 22-DOF tree inertials (reduced_model_tree.hpp)
  Eigen::Vector3d com_m[kNumLegJoints];      // body frame
};

inline LegGeometry make_leg_geometry(LegSide side) {
  const FullLegTree tree = full_model_leg(side);
  LegGeometry g{};
  g.side = side;
  for (int j = 0; j < kNumLegJoints; ++j) {
    g.parent[j] = tree.body[j].parent;
    g.p_parent_m[j] = to_eigen(tree.body[j].pos_m);
    g.R_parent[j] = to_eigen(to_matrix(tree.body[j].quat));
    g.ref_rad[j] = tree.body[j].ref_rad;
    g.mass_kg[j] = tree.body[j].inertial.mass_kg;
    g.com_m[j] = to_eigen(tree.body[j].inertial.com_m);
  }
  g.achilles_ball_hip_pitch_m = to_eigen(achilles_ball_in_hip_pitch(side));
  g.achilles_point_heel_spring_m = to_eigen(achilles_point_in_heel_spring(side));
  g.ankle_tarsus_m = to_eigen(tree.body[kFoot].pos_m);
  // The foot frame is z-mirrored and both points have z = 0: same on both sides.
  g.toe_foot_m = to_eigen(kFootToe_foot_m);
  g.heel_foot_m = to_eigen(kFootHeel_foot_m);
  g.achilles_length_m = kAchillesRodLength_m;
  return g;
}

}  // namespace cassie
