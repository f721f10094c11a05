#pragma once
// The nonlinear constraint blocks of the gait NLP (gait_problem.hpp), one functor each, templated
// on the scalar so AdBlock differentiates them. Variable order inside each block: nonlinear first.
#include <Eigen/Core>

#include "gaits/bezier.hpp"
#include "gaits/optimizer/gait_model.hpp"

namespace gaits::opt {

// C1 at a node of domain kDomain (paper eq. eom in the model's velocity coordinates):
//   rows 0..nv−1:  ID(q, v, v̇) − F_s(q, v) + b ∘ v − J_vᵀ λ   (+ the linear −B u block)
// with b the table's joint damping (GaitModel::damping_Nms_per_rad).
//   rows nv..:     J_v v̇ + J̇_v v = 0                        (ḧ_v = 0)
// z = [x, ẋ, ẍ, λ]; nonlinear: x, ẋ.
template <CassieModelKind kKind, CassieDomain kDomain>
struct DynamicsFunctor {
  using GM = GaitModel<kKind>;
  static constexpr int kNv = GM::kNv, kNq = GM::kNq;
  static constexpr int kNc = dynamics::cassie_domain_rows(kDomain);
  static constexpr int kN = 3 * kNv + kNc;
  static constexpr int kM = kNv + kNc;
  const GM* gm;
  template <class S>
  void operator()(const S* z, S* f) const {
    Eigen::Matrix<S, kNq, 1> q;
    Eigen::Matrix<S, kNv, 1> v, a, tau;
    nlp_to_model<S, kNq, kNv>(z, z + kNv, z + 2 * kNv, q, &v, &a);
    dynamics::TreeKinematics<S, GM::kBodies> kin;
    dynamics::compute_kinematics(gm->model, q, v, kin);
    dynamics::RneaWorkspace<S, GM::kBodies> ws;
    dynamics::inverse_dynamics(gm->model, kin, a, tau, ws);
    const Eigen::Matrix<S, kNv, 1> fs = dynamics::cassie_spring_forces<S, kKind>(gm->springs, q, v);
    dynamics::HolonomicConstraints<S, kNc, kNv> hc;
    dynamics::cassie_domain_constraints<S, kKind, kDomain>(gm->model, gm->geometry, q, kin, hc);
    const S* lambda = z + 3 * kNv;
    for (int i = 0; i < kNv; ++i) {
      S r = tau(i) - fs(i);
      if (gm->damping_Nms_per_rad[i] != 0.0) r += gm->damping_Nms_per_rad[i] * v(i);  // − F_damping
      for (int c = 0; c < kNc; ++c) r -= hc.J(c, i) * lambda[c];
      f[i] = r;
    }
    for (int c = 0; c < kNc; ++c) {
      S r = hc.Jdot_v(c);
      for (int i = 0; i < kNv; ++i) r += hc.J(c, i) * a(i);
      f[kNv + c] = r;
    }
  }
};

// C2 output dynamics, actual part: y^a + (k_d ẏ^a + ÿ^a) / k_p (the Bézier part is AlphaFunctor).
// Divided by k_p so that the residual is an output error in the output's own unit (m or rad): the
// constraint violation IPOPT reports is then directly the tracking error of the gait.
// z = [x, ẋ, ẍ]; nonlinear: x, ẋ.
template <CassieModelKind kKind, bool kSingleSupport>
struct OutputDynamicsFunctor {
  using GM = GaitModel<kKind>;
  static constexpr int kNv = GM::kNv;
  static constexpr int kOut = kSingleSupport ? kSsOutputs : kDsOutputs;
  static constexpr int kN = 3 * kNv;
  static constexpr int kM = kOut;
  const GM* gm;
  double kp, kd;
  template <class S>
  void operator()(const S* z, S* f) const {
    S y[kOut], yd[kOut], ydd[kOut];
    gait_outputs<S, kKind, kSingleSupport>(*gm, z, z + kNv, z + 2 * kNv, y, yd, ydd);
    for (int i = 0; i < kOut; ++i) f[i] = y[i] + (kd * yd[i] + ydd[i]) / kp;
  }
};

// C2 at the first node of a domain: y^a and ẏ^a. z = [x, ẋ]; all nonlinear.
template <CassieModelKind kKind, bool kSingleSupport>
struct OutputStartFunctor {
  using GM = GaitModel<kKind>;
  static constexpr int kNv = GM::kNv;
  static constexpr int kOut = kSingleSupport ? kSsOutputs : kDsOutputs;
  static constexpr int kN = 2 * kNv;
  static constexpr int kM = 2 * kOut;
  const GM* gm;
  template <class S>
  void operator()(const S* z, S* f) const {
    S zero[kNv];
    for (int i = 0; i < kNv; ++i) zero[i] = S(0.0);
    S y[kOut], yd[kOut], ydd[kOut];
    gait_outputs<S, kKind, kSingleSupport>(*gm, z, z + kNv, zero, y, yd, ydd);
    for (int i = 0; i < kOut; ++i) {
      f[i] = y[i];
      f[kOut + i] = yd[i];
    }
  }
};

// Bézier part of one output row at phase s of a domain of duration T:
//   mode 0: −(B(s) + (B''(s)/T² + k_d B'(s)/T) / k_p),  mode 1: −B(s),  mode 2: −B'(s)/T.
// z = [T, α_0..α_6]; nonlinear: T.
struct AlphaFunctor {
  static constexpr int kN = 1 + kBezierCoefficients;
  static constexpr int kM = 1;
  int mode;
  double s, kp, kd;
  template <class S>
  void operator()(const S* z, S* f) const {
    const S& T = z[0];
    const S* alpha = z + 1;
    const double ss = s;
    if (mode == 0) {
      f[0] = -(bezier_value<S>(alpha, S(ss)) +
               (bezier_d2<S>(alpha, S(ss)) / (T * T) + kd * bezier_d1<S>(alpha, S(ss)) / T) / kp);
    } else if (mode == 1) {
      f[0] = -bezier_value<S>(alpha, S(ss));
    } else {
      f[0] = -bezier_d1<S>(alpha, S(ss)) / T;
    }
  }
};

// Trapezoidal collocation defect of one coordinate over one interval of a domain with N intervals:
//   a_{k+1} − a_k − (T / 2N)(d_k + d_{k+1}).   z = [T, a_k, a_{k+1}, d_k, d_{k+1}]; nonlinear: T.
struct CollocationFunctor {
  static constexpr int kN = 5;
  static constexpr int kM = 1;
  double inv_2n;
  template <class S>
  void operator()(const S* z, S* f) const {
    f[0] = z[2] - z[1] - z[0] * inv_2n * (z[3] + z[4]);
  }
};

// Rows fixed at the first node of double support (after impact and relabelling):
//   0..2  left (just landed) sole height (GaitModel::sole_height_m: the capsule's lowest point on
//         the ground), pitch, yaw;  3 left loop (Γ_f or Γ_s);  4..15 J_ds v⁺ = 0
//   (both feet at rest, loops consistent: the impact's post-impact condition);  16 step width
//   y_left − y_right.
// The right (old stance) foot and the right loop are NOT constrained at position level here: they
// are the relabelled left foot and loop of the end of SS, held by ḧ = 0 since this node, so
// imposing them would duplicate rows (exactly for the linear Γ_s, up to the collocation drift
// otherwise) and break LICQ.
// z = [x, ẋ]; all nonlinear.
template <CassieModelKind kKind>
struct DoubleSupportStartFunctor {
  using GM = GaitModel<kKind>;
  static constexpr int kNv = GM::kNv, kNq = GM::kNq;
  static constexpr int kNc = dynamics::cassie_domain_rows(CassieDomain::kDoubleSupport);
  static constexpr int kN = 2 * kNv;
  static constexpr int kM = 4 + kNc + 1;
  const GM* gm;
  template <class S>
  void operator()(const S* z, S* f) const {
    Eigen::Matrix<S, kNq, 1> q;
    Eigen::Matrix<S, kNv, 1> v;
    nlp_to_model<S, kNq, kNv>(z, z + kNv, nullptr, q, &v, nullptr);
    dynamics::TreeKinematics<S, GM::kBodies> kin;
    dynamics::compute_kinematics(gm->model, q, v, kin);
    dynamics::HolonomicConstraints<S, kNc, kNv> hc;
    dynamics::cassie_domain_constraints<S, kKind, CassieDomain::kDoubleSupport>(gm->model, gm->geometry, q, kin, hc);
    // Sole yaw measured heel → toe (the contact row's atan2 of toe → heel sits at ±π for a foot
    // pointing forward, where it wraps).
    const dynamics::Vector3<S> d = kin.R_WB[GM::foot_body(0)] * gm->geometry.sole_axis_foot[0].template cast<S>();
    using std::atan2;
    f[0] = GM::sole_height_m(hc.gamma(2));
    f[1] = hc.gamma(3);
    f[2] = atan2(-d(1), -d(0));
    f[3] = hc.gamma(10);
    for (int c = 0; c < kNc; ++c) {
      S r = S(0.0);
      for (int i = 0; i < kNv; ++i) r += hc.J(c, i) * v(i);
      f[4 + c] = r;
    }
    f[4 + kNc] = hc.gamma(1) - hc.gamma(6);
  }
};

// Swing (right) sole height above the ground [m] (GaitModel::sole_height_m), yaw [rad] (heel → toe
// direction) and pitch (sine). z = [x]; nonlinear.
template <CassieModelKind kKind>
struct SwingFootFunctor {
  using GM = GaitModel<kKind>;
  static constexpr int kNv = GM::kNv, kNq = GM::kNq;
  static constexpr int kN = kNv;
  static constexpr int kM = 3;
  const GM* gm;
  template <class S>
  void operator()(const S* z, S* f) const {
    Eigen::Matrix<S, kNq, 1> q;
    nlp_to_model<S, kNq, kNv>(z, nullptr, nullptr, q, nullptr, nullptr);
    dynamics::TreeKinematics<S, GM::kBodies> kin;
    dynamics::compute_poses(gm->model, q, kin);
    const dynamics::Vector3<S> r = gm->geometry.sole_mid_foot_m[1].template cast<S>();
    const dynamics::Vector3<S> p = dynamics::point_position_W(kin, GM::foot_body(1), r);
    const dynamics::Vector3<S> d = kin.R_WB[GM::foot_body(1)] * gm->geometry.sole_axis_foot[1].template cast<S>();
    using std::atan2;
    f[0] = GM::sole_height_m(p(2));
    f[1] = atan2(-d(1), -d(0));  // heel → toe: 0 for a foot pointing forward
    f[2] = d(2);                 // sine of the sole line's inclination (the swing sole pitch output)
  }
};

// Swing (right) sole velocity [m/s], world axes, of its axis midpoint (the touchdown bounds).
// z = [x, ẋ]; all nonlinear.
template <CassieModelKind kKind>
struct SwingFootVelocityFunctor {
  using GM = GaitModel<kKind>;
  static constexpr int kNv = GM::kNv, kNq = GM::kNq;
  static constexpr int kN = 2 * kNv;
  static constexpr int kM = 3;
  const GM* gm;
  template <class S>
  void operator()(const S* z, S* f) const {
    Eigen::Matrix<S, kNq, 1> q;
    Eigen::Matrix<S, kNv, 1> v;
    nlp_to_model<S, kNq, kNv>(z, z + kNv, nullptr, q, &v, nullptr);
    dynamics::TreeKinematics<S, GM::kBodies> kin;
    dynamics::compute_kinematics(gm->model, q, v, kin);
    const dynamics::Vector3<S> r = gm->geometry.sole_mid_foot_m[1].template cast<S>();
    const dynamics::Vector3<S> p = dynamics::point_velocity_W(kin, GM::foot_body(1), r);
    for (int i = 0; i < 3; ++i) f[i] = p(i);
  }
};

// Mean height rate of the swing sole over one interval of duration h (fixed: T_ss is):
// (z(x_b) − z(x_a)) / h. z = [x_a, x_b]; all nonlinear.
template <CassieModelKind kKind>
struct SwingFootMeanRateFunctor {
  using GM = GaitModel<kKind>;
  static constexpr int kNv = GM::kNv, kNq = GM::kNq;
  static constexpr int kN = 2 * kNv;
  static constexpr int kM = 1;
  const GM* gm;
  double inv_h;
  template <class S>
  void operator()(const S* z, S* f) const {
    S height[2];
    for (int k = 0; k < 2; ++k) {
      Eigen::Matrix<S, kNq, 1> q;
      nlp_to_model<S, kNq, kNv>(z + k * kNv, nullptr, nullptr, q, nullptr, nullptr);
      dynamics::TreeKinematics<S, GM::kBodies> kin;
      dynamics::compute_poses(gm->model, q, kin);
      const dynamics::Vector3<S> r = gm->geometry.sole_mid_foot_m[1].template cast<S>();
      height[k] = dynamics::point_position_W(kin, GM::foot_body(1), r)(2);
    }
    f[0] = (height[1] - height[0]) * inv_h;
  }
};

// Perfectly inelastic impact of the right foot at the end of single support (paper Sec. II-A-2),
// written as D(q⁻)(v⁺ − v⁻) − J_ds(q⁻)ᵀ Λ = 0 with v⁺ the relabelled first DS velocity mapped back
// (P is an involution). J_ds v⁺ = 0 is the DS start row set (relabelled). D Δv = ID(q, 0, Δv)
// without gravity. z = [x⁻, ẋ⁻, ẋ_ds0, Λ]; nonlinear: x⁻.
template <CassieModelKind kKind>
struct ImpactFunctor {
  using GM = GaitModel<kKind>;
  static constexpr int kNv = GM::kNv, kNq = GM::kNq;
  static constexpr int kNc = dynamics::cassie_domain_rows(CassieDomain::kDoubleSupport);
  static constexpr int kN = 3 * kNv + kNc;
  static constexpr int kM = kNv;
  const GM* gm;
  Relabel<kKind> relabel;
  template <class S>
  void operator()(const S* z, S* f) const {
    Eigen::Matrix<S, kNq, 1> q;
    Eigen::Matrix<S, kNv, 1> v_minus, v_plus, dv, Ddv;
    S xd_plus[kNv];
    relabel.apply(z + 2 * kNv, xd_plus);
    nlp_to_model<S, kNq, kNv>(z, z + kNv, nullptr, q, &v_minus, nullptr);
    nlp_to_model<S, kNq, kNv>(z, xd_plus, nullptr, q, &v_plus, nullptr);
    dv = v_plus - v_minus;
    const Eigen::Matrix<S, kNv, 1> zero = Eigen::Matrix<S, kNv, 1>::Zero();
    dynamics::TreeKinematics<S, GM::kBodies> kin;
    dynamics::compute_kinematics(gm->model_no_gravity, q, zero, kin);
    dynamics::RneaWorkspace<S, GM::kBodies> ws;
    dynamics::inverse_dynamics(gm->model_no_gravity, kin, dv, Ddv, ws);
    dynamics::HolonomicConstraints<S, kNc, kNv> hc;
    dynamics::cassie_domain_constraints<S, kKind, CassieDomain::kDoubleSupport>(gm->model, gm->geometry, q, kin, hc);
    const S* impulse = z + 3 * kNv;
    for (int i = 0; i < kNv; ++i) {
      S r = Ddv(i);
      for (int c = 0; c < kNc; ++c) r -= hc.J(c, i) * impulse[c];
      f[i] = r;
    }
  }
};

}  // namespace gaits::opt
