#pragma once
// Test-only: a random rigid-body tree described twice, independently: as a dynamics::RigidBodyModel
// and as MJCF text for MuJoCo. Topology (free base, then a 5-link chain with one prismatic link,
// plus a welded side body and a revolute side branch):
//   0 free root;  1 R ← 0;  2 R ← 1;  3 P ← 2;  4 R ← 3;  5 R ← 4;  6 fixed ← 2;  7 R ← 0.
// Masses, COMs, principal inertias (satisfying the triangle inequality), inertia orientations,
// body placements, joint axes, joint refs and armatures are random. Inertia is handed to MuJoCo as
// principal moments + orientation (diaginertia + quat) so MuJoCo does no eigen-decomposition.
#include <Eigen/Geometry>

#include <cstdio>
#include <random>
#include <string>

#include "algorithms/dynamics/rigid_body_model.hpp"

namespace dynamics_test {

constexpr int kRandomTreeBodies = 8;
constexpr int kRandomTreeNq = 13;
constexpr int kRandomTreeNv = 12;
using RandomTreeModel = dynamics::RigidBodyModel<kRandomTreeBodies, kRandomTreeNq, kRandomTreeNv>;

inline Eigen::Quaterniond random_unit_quaternion(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q;
}

inline Eigen::Vector3d random_vector(std::mt19937& rng, double lo, double hi) {
  std::uniform_real_distribution<double> u(lo, hi);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

inline std::string fmt3(const Eigen::Vector3d& v) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g", v(0), v(1), v(2));
  return buf;
}
inline std::string fmt_quat(const Eigen::Quaterniond& q) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g %.17g", q.w(), q.x(), q.y(), q.z());
  return buf;
}
inline std::string fmt(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

struct RandomTree {
  RandomTreeModel model;
  std::string xml;
};

inline RandomTree make_random_tree(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  const int parents[kRandomTreeBodies] = {-1, 0, 1, 2, 3, 4, 2, 0};
  const dynamics::JointType types[kRandomTreeBodies] = {
      dynamics::JointType::kFree,     dynamics::JointType::kRevolute, dynamics::JointType::kRevolute,
      dynamics::JointType::kPrismatic, dynamics::JointType::kRevolute, dynamics::JointType::kRevolute,
      dynamics::JointType::kFixed,    dynamics::JointType::kRevolute};

  RandomTree out;
  out.model.num_bodies = kRandomTreeBodies;
  std::string bodies_xml[kRandomTreeBodies];
  for (int i = 0; i < kRandomTreeBodies; ++i) {
    dynamics::Body& b = out.model.bodies[i];
    b.parent = parents[i];
    b.joint = types[i];
    const double mass = 0.3 + 2.0 * u01(rng);
    const Eigen::Vector3d com = random_vector(rng, -0.2, 0.2);
    // Second moments x, y, z > 0 give principal moments (y+z, x+z, x+y): triangle inequality holds.
    const Eigen::Vector3d second = random_vector(rng, 0.002, 0.05);
    const Eigen::Vector3d principal(second(1) + second(2), second(0) + second(2), second(0) + second(1));
    const Eigen::Quaterniond iquat = random_unit_quaternion(rng);
    const Eigen::Matrix3d R_inertia = iquat.toRotationMatrix();
    const Eigen::Matrix3d I_com = R_inertia * principal.asDiagonal() * R_inertia.transpose();
    b.inertia = dynamics::spatial_inertia_from_com(mass, com, I_com);

    std::string joint_xml;
    Eigen::Vector3d pos = Eigen::Vector3d::Zero();
    Eigen::Quaterniond quat = Eigen::Quaterniond::Identity();
    if (b.joint == dynamics::JointType::kFree) {
      joint_xml = "<freejoint/>";
    } else {
      pos = random_vector(rng, -0.3, 0.3);
      quat = random_unit_quaternion(rng);
      b.X_PJ.R_PC = quat.toRotationMatrix();
      b.X_PJ.p_PC = pos;
      if (b.joint != dynamics::JointType::kFixed) {
        b.axis = random_vector(rng, -1.0, 1.0).normalized();
        b.q_offset = 2.0 * u01(rng) - 1.0;
        b.armature_kgm2 = 0.05 * u01(rng);
        joint_xml = std::string("<joint type=\"") +
                    (b.joint == dynamics::JointType::kRevolute ? "hinge" : "slide") + "\" axis=\"" +
                    fmt3(b.axis) + "\" ref=\"" + fmt(b.q_offset) + "\" armature=\"" +
                    fmt(b.armature_kgm2) + "\" damping=\"0\" limited=\"false\"/>";
      }
    }
    bodies_xml[i] = "<body pos=\"" + fmt3(pos) + "\" quat=\"" + fmt_quat(quat) + "\">" + joint_xml +
                    "<inertial pos=\"" + fmt3(com) + "\" quat=\"" + fmt_quat(iquat) + "\" mass=\"" +
                    fmt(mass) + "\" diaginertia=\"" + fmt3(principal) + "\"/>";
  }
  // Nest children inside parents (children have larger indices, so build from the leaves).
  std::string closed[kRandomTreeBodies];
  for (int i = kRandomTreeBodies - 1; i >= 0; --i) {
    std::string children;
    for (int j = i + 1; j < kRandomTreeBodies; ++j) {
      if (parents[j] == i) children += closed[j];
    }
    closed[i] = bodies_xml[i] + children + "</body>";
  }
  out.xml = std::string("<mujoco><compiler angle=\"radian\" inertiafromgeom=\"false\"/>") +
            "<option gravity=\"0 0 -9.81\"><flag contact=\"disable\"/></option><worldbody>" +
            closed[0] + "</worldbody></mujoco>";
  return out;
}

// A random configuration: free-base position and quaternion, joint values near their refs.
template <int Nq>
Eigen::Matrix<double, Nq, 1> random_tree_configuration(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  Eigen::Matrix<double, Nq, 1> q;
  for (int i = 0; i < Nq; ++i) q(i) = u(rng);
  const Eigen::Quaterniond quat = random_unit_quaternion(rng);
  q(3) = quat.w();
  q(4) = quat.x();
  q(5) = quat.y();
  q(6) = quat.z();
  return q;
}

}  // namespace dynamics_test
