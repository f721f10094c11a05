#pragma once
// The robot side of the gait NLP (host-only): Cassie's full or simple model from the firmware's own
// dynamics (algorithms/dynamics/), the NLP's coordinates, the outputs y^a of paper Sec. II-C and
// the left/right relabelling at impact. Everything is templated on the scalar for automatic differentiation.
//
// NLP coordinates (one node): x ∈ R^nv, x = [p_WB (3); roll φ, pitch θ, yaw ψ (ZYX: R_WB =
// Rz(ψ) Ry(θ) Rx(φ)); leg joints (model order)], and their first and second time derivatives ẋ, ẍ.
// Euler angles instead of the model's quaternion keep the collocation defects in R^nv; the stepping
// gait stays far from the ZYX singularity (|θ| ≤ 0.15 rad by a bound). The model's (q, v, v̇):
//   q = [p; quat(φ, θ, ψ); legs],  v = [ṗ; ω_B; leg rates],  v̇ = [p̈; ω̇_B; leg accelerations],
//   ω_B = E(φ, θ) (φ̇, θ̇, ψ̇),   ω̇_B = E (φ̈, θ̈, ψ̈) + Ė (φ̇, θ̇, ψ̇).
// The equations of motion (paper eq. eom) are then written in the model's velocity coordinates.
#include <Eigen/Core>
#include <cmath>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "algorithms/control/gait_outputs.hpp"
#include "algorithms/dynamics/cassie_constraints.hpp"
#include "algorithms/dynamics/cassie_dynamics.hpp"
#include "algorithms/dynamics/cassie_models.hpp"
#include "algorithms/dynamics/inverse_dynamics.hpp"
#include "algorithms/dynamics/tree_kinematics.hpp"
#include "gaits/gait_table.hpp"

namespace gaits::opt {

using dynamics::CassieDomain;
using dynamics::CassieModelKind;
using dynamics::CassieModelTraits;

// p̄_com = p_b + R [0, 0, −0.125]ᵀ (paper Sec. II-C).
constexpr double kAverageComOffsetZ_m = -0.125;

// Half the heel-to-toe length of the sole line (ZMP bound |M_pitch| ≤ ½ l f_z).
inline double half_sole_length_m() {
  const cassie::Vec3& h = cassie::kFootHeel_foot_m;
  const cassie::Vec3& t = cassie::kFootToe_foot_m;
  return 0.5 * std::sqrt((h.x - t.x) * (h.x - t.x) + (h.y - t.y) * (h.y - t.y) + (h.z - t.z) * (h.z - t.z));
}

template <CassieModelKind kKind>
struct GaitModel {
  static constexpr int kNq = CassieModelTraits<kKind>::kNq;
  static constexpr int kNv = CassieModelTraits<kKind>::kNv;
  static constexpr int kJointsPerLeg = CassieModelTraits<kKind>::kJointsPerLeg;
  static constexpr int kBodies = CassieModelTraits<kKind>::kBodies;
  dynamics::CassieModel<kKind> model;
  dynamics::CassieModel<kKind> model_no_gravity;  // for D(q) Δv = ID(q, 0, Δv) at impact
  dynamics::CassieConstraintGeometry geometry;
  cassie::SpringConfig springs = cassie::kSpringsMujoco;
  // Viscous damping b_i of each velocity coordinate besides the leaf springs' (F_s): generalized
  // force −b_i v_i, from the parameter table (cassie::reduced_joint_damping_Nms_per_rad; 0 on the
  // floating base). The simulator carries it; the equations of motion must too (issue 19: without
  // it the stored torques missed up to 8.5 N·m at the knee and 10 N·m at the foot).
  double damping_Nms_per_rad[kNv] = {};
  bool ok = false;

  GaitModel() {
    dynamics::ModelStatus s;
    if constexpr (kKind == CassieModelKind::kFull) {
      s = dynamics::make_cassie_full_model(model);
    } else {
      s = dynamics::make_cassie_simple_model(model);
    }
    model_no_gravity = model;
    model_no_gravity.gravity_mps2 = 0.0;
    geometry = dynamics::make_cassie_constraint_geometry();
    for (int side = 0; side < 2; ++side) {
      for (int j = 0; j < kJointsPerLeg; ++j) {
        cassie::LegJoint full = static_cast<cassie::LegJoint>(j);
        if constexpr (kKind == CassieModelKind::kSimple) full = cassie::kSimpleToFull[j];
        damping_Nms_per_rad[leg_index(side, j)] = cassie::reduced_joint_damping_Nms_per_rad(full);
      }
    }
    ok = s == dynamics::ModelStatus::kOk;
  }
  // Height of a sole above the ground from its axis point's z: the capsule's lowest point
  // (cassie::kSoleAxisHeightInContact_m, the one definition).
  template <typename S>
  static S sole_height_m(const S& axis_z_m) {
    return axis_z_m - S(cassie::kSoleAxisHeightInContact_m);
  }
  static constexpr int foot_body(int side) {
    return dynamics::cassie_body<kKind>(static_cast<cassie::LegSide>(side), CassieModelTraits<kKind>::kFoot);
  }
  static constexpr int leg_index(int side, int joint) { return 6 + side * kJointsPerLeg + joint; }
};

// Quaternion (w x y z) of R = Rz(ψ) Ry(θ) Rx(φ).
template <typename S>
void euler_to_quaternion(const S& roll, const S& pitch, const S& yaw, S* quat) {
  using std::cos;
  using std::sin;
  const S cr = cos(roll * 0.5), sr = sin(roll * 0.5);
  const S cp = cos(pitch * 0.5), sp = sin(pitch * 0.5);
  const S cy = cos(yaw * 0.5), sy = sin(yaw * 0.5);
  quat[0] = cr * cp * cy + sr * sp * sy;
  quat[1] = sr * cp * cy - cr * sp * sy;
  quat[2] = cr * sp * cy + sr * cp * sy;
  quat[3] = cr * cp * sy - sr * sp * cy;
}

// (q, v, v̇) of the model from the NLP's (x, ẋ, ẍ); any of v, vdot may be null.
template <typename S, int Nq, int Nv>
void nlp_to_model(const S* x, const S* xd, const S* xdd, Eigen::Matrix<S, Nq, 1>& q, Eigen::Matrix<S, Nv, 1>* v,
                  Eigen::Matrix<S, Nv, 1>* vdot) {
  using std::cos;
  using std::sin;
  for (int i = 0; i < 3; ++i) q(i) = x[i];
  S quat[4];
  euler_to_quaternion(x[3], x[4], x[5], quat);
  for (int i = 0; i < 4; ++i) q(3 + i) = quat[i];
  for (int i = 6; i < Nv; ++i) q(i + 1) = x[i];
  if (v == nullptr) return;
  const S cr = cos(x[3]), sr = sin(x[3]), cp = cos(x[4]), sp = sin(x[4]);
  const S dr = xd[3], dp = xd[4], dy = xd[5];
  for (int i = 0; i < 3; ++i) (*v)(i) = xd[i];
  (*v)(3) = dr - sp * dy;
  (*v)(4) = cr * dp + sr * cp * dy;
  (*v)(5) = -sr * dp + cr * cp * dy;
  for (int i = 6; i < Nv; ++i) (*v)(i) = xd[i];
  if (vdot == nullptr) return;
  const S ar = xdd[3], ap = xdd[4], ay = xdd[5];
  for (int i = 0; i < 3; ++i) (*vdot)(i) = xdd[i];
  (*vdot)(3) = ar - sp * ay - cp * dp * dy;
  (*vdot)(4) = cr * ap - sr * dr * dp + sr * cp * ay + cr * cp * dr * dy - sr * sp * dp * dy;
  (*vdot)(5) = -sr * ap - cr * dr * dp + cr * cp * ay - sr * cp * dr * dy - cr * sp * dp * dy;
  for (int i = 6; i < Nv; ++i) (*vdot)(i) = xdd[i];
}

// Sign and source of the left/right relabelling x' = P x (an involution): legs swapped; base y,
// roll, yaw and each leg's hip roll and hip yaw negated (gait-design-facts "Relabel at impact").
template <CassieModelKind kKind>
struct Relabel {
  static constexpr int kNv = CassieModelTraits<kKind>::kNv;
  static constexpr int kJ = CassieModelTraits<kKind>::kJointsPerLeg;
  int source[kNv];
  double sign[kNv];
  Relabel() {
    for (int i = 0; i < 6; ++i) {
      source[i] = i;
      sign[i] = (i == 1 || i == 3 || i == 5) ? -1.0 : 1.0;
    }
    for (int s = 0; s < 2; ++s) {
      for (int j = 0; j < kJ; ++j) {
        source[6 + s * kJ + j] = 6 + (1 - s) * kJ + j;
        sign[6 + s * kJ + j] = (j == 0 || j == 1) ? -1.0 : 1.0;  // hip roll, hip yaw
      }
    }
  }
  template <typename S>
  void apply(const S* in, S* out) const {
    for (int i = 0; i < kNv; ++i) out[i] = sign[i] * in[source[i]];
  }
};

// Outputs per domain (gaits/gait_table.hpp: kSsOutputs, kDsOutputs). SS (paper y^a): p̄_com − p_st
// (3), θ_hy^st, p̄_com − p_sw (3), θ_hy^sw, swing foot pitch. DS: p̄_com − p_st (3), θ_hy^st, pelvis
// roll, pelvis pitch (both feet hold their yaw, so the two hip yaws would be nearly dependent; roll
// and pitch complete the pelvis pose, the 6 DOF of the simple model in DS).

// y^a, ẏ^a, ÿ^a at (x, ẋ, ẍ) of the undeflected leg: spring deflections (and their rates) zeroed
// and the tarsus rigidly tied to the knee (paper Sec. II-C: "controlling the undeflected Cartesian
// positions of the legs", so the compliance stays in the passive dynamics).
// Stance leg = left (the NLP's SS domain is left stance). Positions in world axes [m]; foot pitch
// is the sine of the sole line's inclination d_z, the quantity held at zero by the contact rows.
template <typename S, CassieModelKind kKind, bool kSingleSupport>
void gait_outputs(const GaitModel<kKind>& gm, const S* x, const S* xd, const S* xdd, S* y, S* yd, S* ydd) {
  // One definition of the outputs for the plan and the controller: algorithms/control/gait_outputs.hpp.
  using GM = GaitModel<kKind>;
  constexpr int nq = GM::kNq, nv = GM::kNv;
  Eigen::Matrix<S, nq, 1> q;
  Eigen::Matrix<S, nv, 1> v, a;
  nlp_to_model<S, nq, nv>(x, xd, xdd, q, &v, &a);
  control::gait_outputs<S, kKind, kSingleSupport>(gm.model, gm.geometry, q, v, &a, x + 3, xd + 3, xdd + 3, y, yd,
                                                  ydd);
}

}  // namespace gaits::opt
