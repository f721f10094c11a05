#pragma once
// Internal to the checker (host_sim/gait_check/gait_checker.cpp): the Checker template, one
// instantiation per model in gait_checker_full.cpp and gait_checker_simple.cpp, so that the two
// compile in parallel (the single file took 159 s under ASan, the critical path of make -j2 test).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "algorithms/dynamics/cassie_constraints.hpp"
#include "algorithms/dynamics/cassie_dynamics.hpp"
#include "algorithms/dynamics/cassie_models.hpp"
#include "algorithms/dynamics/inverse_dynamics.hpp"
#include "algorithms/dynamics/mass_matrix.hpp"
#include "algorithms/dynamics/tree_kinematics.hpp"

#include "gaits/gait_tables.hpp"
#include "host_sim/gait_check/gait_checker.hpp"

namespace host_sim {

namespace {

using dynamics::CassieDomain;
using dynamics::CassieModelKind;

constexpr double kAverageComOffsetZ_m = -0.125;  // p̄_com = p_WB + R_WB [0, 0, −0.125]ᵀ (table prose)
constexpr double kPi = 3.14159265358979323846;
constexpr int kMotors = dynamics::kCassieNumMotors;
constexpr int kStanceToeMotor = 4;  // left foot motor, unpowered in SS (table bound u[4] = 0)

const char* const kJointNames[cassie::kNumLegJoints] = {"hip roll", "hip yaw",  "hip pitch",   "knee",
                                                         "shin",     "tarsus",   "heel spring", "foot"};
const char* const kDsOutputNames[gaits::kDsOutputs] = {"com-stance x", "com-stance y", "com-stance z",
                                                        "stance hip yaw", "pelvis roll", "pelvis pitch"};
const char* const kSsOutputNames[gaits::kSsOutputs] = {
    "com-stance x", "com-stance y", "com-stance z", "stance hip yaw", "com-swing x",
    "com-swing y",  "com-swing z",  "swing hip yaw", "swing sole pitch"};
const char* side_name(int s) { return s == 0 ? "left " : "right "; }

double wrap_angle(double a) { return std::remainder(a, 2.0 * kPi); }

// The worst value of one checked quantity over the step.
struct Worst {
  bool upper = true;
  double value = 0.0;
  double t_s = -1.0;
  std::string where;
  bool seen = false;
  explicit Worst(bool is_upper) : upper(is_upper) {}
  // `where_a` + `where_b` names the place; only copied when the worst value changes.
  void update(double v, double t, const char* where_a, const char* where_b) {
    if (!seen || (upper ? v > value : v < value)) {
      seen = true;
      value = v;
      t_s = t;
      where.assign(where_a);
      where.append(where_b);
    }
  }
};

template <CassieModelKind kKind>
struct Checker {
  using Traits = dynamics::CassieModelTraits<kKind>;
  static constexpr int kNq = Traits::kNq;
  static constexpr int kNv = Traits::kNv;
  static constexpr int kJ = Traits::kJointsPerLeg;
  static constexpr int kB = Traits::kBodies;
  static constexpr bool kFull = kKind == CassieModelKind::kFull;
  static constexpr int kNcDs = dynamics::cassie_domain_rows(CassieDomain::kDoubleSupport);
  using VecQ = Eigen::Matrix<double, kNq, 1>;
  using VecV = Eigen::Matrix<double, kNv, 1>;
  using MatVV = Eigen::Matrix<double, kNv, kNv>;
  using VecU = Eigen::Matrix<double, kMotors, 1>;

  // One domain: its outputs, Bézier coefficients and duration.
  struct Domain {
    bool single_support;
    int num_outputs;
    const double (*alpha)[gaits::kBezierCoefficients];
    double duration_s;
    double t0_s;  // start time since DS start
  };

  // Everything the controller computes at one instant.
  template <int kNc>
  struct Sample {
    VecV vdot;
    VecU u;
    Eigen::Matrix<double, kNc, 1> lambda;
    double y[gaits::kSsOutputs];
    double y_des[gaits::kSsOutputs];
    double yd_err[gaits::kSsOutputs];  // ẏ − Ḃ_α
  };

  const gaits::GaitTable& table;
  const gaits::GaitTable& next;  // the step the impact leads into (the table itself: one-step orbit)
  const GaitCheckConfig& config;
  dynamics::CassieModel<kKind> model;
  dynamics::CassieConstraintGeometry geometry;
  cassie::SpringConfig springs = cassie::kSpringsMujoco;
  VecV damping;                // joint damping besides the springs' (cassie::reduced_joint_damping_Nms_per_rad)
  Eigen::Matrix<double, kNv, kMotors> B;
  VecU torque_weight_inv;      // DS torque choice: (limit_m / largest limit)², see evaluate()
  double gamma_target[kNcDs];  // Γ* of the DS rows (sole poses at node 0, loops 0)
  double joint_lo[kNv], joint_hi[kNv];
  bool joint_limited[kNv];
  int full_joint[kJ];

  // Workspace (no allocation per step).
  dynamics::TreeKinematics<double, kB> kin, kin0;
  dynamics::CrbaWorkspace<double, kB> crba;
  dynamics::RneaWorkspace<double, kB> rnea;
  MatVV D;
  VecV h, r0, minv_r0;
  Eigen::LLT<MatVV> llt_D;
  Eigen::Matrix<double, kNv, kMotors> minv_B, A;
  VecV a0;
  dynamics::CassieDynamicsWorkspace<double, kKind, CassieDomain::kDoubleSupport> impact_ws;

  Checker(const gaits::GaitTable& t, const GaitCheckConfig& c, const gaits::GaitTable& n)
      : table(t), next(n), config(c) {}

  static constexpr int v_index(int side, int joint) { return 6 + side * kJ + joint; }

  bool init() {
    dynamics::ModelStatus s;
    if constexpr (kFull) {
      s = dynamics::make_cassie_full_model(model);
    } else {
      s = dynamics::make_cassie_simple_model(model);
    }
    if (s != dynamics::ModelStatus::kOk) return false;
    geometry = dynamics::make_cassie_constraint_geometry();
    B = dynamics::cassie_actuation_matrix<kKind>();
    {
      double max_limit = 0.0;
      for (int m = 0; m < kMotors; ++m) {
        torque_weight_inv(m) = cassie::joint_torque_limit_Nm(cassie::kLegActuators[m % 5]);
        max_limit = std::max(max_limit, torque_weight_inv(m));
      }
      for (int m = 0; m < kMotors; ++m) torque_weight_inv(m) = std::pow(torque_weight_inv(m) / max_limit, 2);
    }
    for (int j = 0; j < kJ; ++j) {
      if constexpr (kFull) {
        full_joint[j] = j;
      } else {
        full_joint[j] = cassie::kSimpleToFull[j];
      }
    }
    damping.setZero();
    for (int side = 0; side < 2; ++side) {
      for (int j = 0; j < kJ; ++j) {
        damping(v_index(side, j)) =
            cassie::reduced_joint_damping_Nms_per_rad(static_cast<cassie::LegJoint>(full_joint[j]));
      }
    }
    for (int i = 0; i < kNv; ++i) joint_limited[i] = false;
    for (int side = 0; side < 2; ++side) {
      const cassie::LegTable lt = cassie::leg_table(static_cast<cassie::LegSide>(side));
      for (int j = 0; j < kJ; ++j) {
        const cassie::BodyParams& b = lt.body[cassie::kJointBody[full_joint[j]]];
        const int i = v_index(side, j);
        joint_limited[i] = b.limited;
        joint_lo[i] = b.range_lo_rad;
        joint_hi[i] = b.range_hi_rad;
      }
    }
    return true;
  }

  // (q, v) of the model from the table's (x, ẋ): ZYX Euler → quaternion, Euler rates → body rate
  // ω_B = E(φ, θ) (φ̇, θ̇, ψ̇) (derivative of R = Rz Ry Rx, expressed in the body frame).
  static void table_to_model(const double* x, const double* xd, VecQ& q, VecV& v) {
    double quat[4];
    euler_zyx_to_quaternion(x[3], x[4], x[5], quat);
    for (int i = 0; i < 3; ++i) q(i) = x[i];
    for (int i = 0; i < 4; ++i) q(3 + i) = quat[i];
    for (int i = 6; i < kNv; ++i) q(i + 1) = x[i];
    const double cr = std::cos(x[3]), sr = std::sin(x[3]), cp = std::cos(x[4]), sp = std::sin(x[4]);
    for (int i = 0; i < 3; ++i) v(i) = xd[i];
    v(3) = xd[3] - sp * xd[5];
    v(4) = cr * xd[4] + sr * cp * xd[5];
    v(5) = -sr * xd[4] + cr * cp * xd[5];
    for (int i = 6; i < kNv; ++i) v(i) = xd[i];
  }

  // The inverse: (x, ẋ) from (q, v), with (φ̇, θ̇, ψ̇) = E⁻¹ ω_B.
  static void model_to_table(const VecQ& q, const VecV& v, double* x, double* xd) {
    const double quat[4] = {q(3), q(4), q(5), q(6)};
    double rpy[3];
    quaternion_to_euler_zyx(quat, rpy);
    for (int i = 0; i < 3; ++i) x[i] = q(i);
    for (int i = 0; i < 3; ++i) x[3 + i] = rpy[i];
    for (int i = 6; i < kNv; ++i) x[i] = q(i + 1);
    const double cr = std::cos(rpy[0]), sr = std::sin(rpy[0]), cp = std::cos(rpy[1]), tp = std::tan(rpy[1]);
    for (int i = 0; i < 3; ++i) xd[i] = v(i);
    xd[3] = v(3) + sr * tp * v(4) + cr * tp * v(5);
    xd[4] = cr * v(4) - sr * v(5);
    xd[5] = (sr * v(4) + cr * v(5)) / cp;
    for (int i = 6; i < kNv; ++i) xd[i] = v(i);
  }

  // Outputs y, their Jacobian J_y (ẏ = J_y v) and drift J̇_y v of one domain, evaluated on the
  // undeflected leg (table prose): kin0 is the kinematics of (q₀, v₀) with the springs zeroed and
  // the tarsus rigid, and the spring and tarsus columns of J_y are zeroed so that their own
  // accelerations do not enter.
  // Stance/swing points are the foot frame origins (the point gaits/gait_table.hpp calls p_stance,
  // p_swing: the optimizer's foot body origin); the COM proxy is p̄_com.
  template <int kOut>
  bool outputs(const VecQ& q, const VecV& v, double* y, double* yd,
               Eigen::Matrix<double, kOut, kNv>& Jy, double* bias) {
    VecQ q0 = q;
    VecV v0 = v;
    if constexpr (kFull) {
      // Fixed-size segments with constant indices (a loop over an index table trips GCC's
      // -Warray-bounds on the inlined Eigen accessors).
      constexpr int kS0 = v_index(0, cassie::kShin), kH0 = v_index(0, cassie::kHeelSpring);
      constexpr int kS1 = v_index(1, cassie::kShin), kH1 = v_index(1, cassie::kHeelSpring);
      static_assert(kH1 + 1 < kNq, "spring index");
      q0.template segment<1>(kS0 + 1).setZero();
      q0.template segment<1>(kH0 + 1).setZero();
      q0.template segment<1>(kS1 + 1).setZero();
      q0.template segment<1>(kH1 + 1).setZero();
      v0.template segment<1>(kS0).setZero();
      v0.template segment<1>(kH0).setZero();
      v0.template segment<1>(kS1).setZero();
      v0.template segment<1>(kH1).setZero();
      // Rigid tarsus θ_t = c − θ_k (gaits/gait_table.hpp: the undeflected leg).
      for (int side = 0; side < 2; ++side) {
        const int ik = v_index(side, cassie::kKnee), it = v_index(side, cassie::kTarsus);
        q0(it + 1) = geometry.knee_plus_tarsus_rad[side] - q0(ik + 1);
        v0(it) = -v0(ik);
      }
    }
    if (dynamics::compute_kinematics(model, q0, v0, kin0) != dynamics::KinematicsStatus::kOk) return false;
    Eigen::Matrix<double, 3, kNv> Jl, Ja, Jl_c, Ja_c;
    const Eigen::Vector3d com_offset(0.0, 0.0, kAverageComOffsetZ_m);
    const Eigen::Vector3d zero = Eigen::Vector3d::Zero();
    dynamics::point_jacobian(model, kin0, 0, com_offset, Jl_c, Ja_c);
    const Eigen::Vector3d p_c = dynamics::point_position_W(kin0, 0, com_offset);
    const Eigen::Vector3d b_c = dynamics::point_bias_acceleration_W(kin0, 0, com_offset);
    Jy.setZero();
    auto com_minus_foot = [&](int side, int row) {
      const int fb = dynamics::cassie_body<kKind>(static_cast<cassie::LegSide>(side), Traits::kFoot);
      dynamics::point_jacobian(model, kin0, fb, zero, Jl, Ja);
      const Eigen::Vector3d p_f = dynamics::point_position_W(kin0, fb, zero);
      const Eigen::Vector3d b_f = dynamics::point_bias_acceleration_W(kin0, fb, zero);
      for (int i = 0; i < 3; ++i) {
        y[row + i] = p_c(i) - p_f(i);
        Jy.row(row + i) = Jl_c.row(i) - Jl.row(i);
        bias[row + i] = b_c(i) - b_f(i);
      }
    };
    auto joint = [&](int side, int j, int row) {
      const int iv = v_index(side, j);
      y[row] = q0(iv + 1);
      Jy(row, iv) = 1.0;
      bias[row] = 0.0;
    };
    com_minus_foot(0, 0);
    joint(0, cassie::kHipYaw, 3);
    if constexpr (kOut == gaits::kDsOutputs) {
      // Pelvis roll and pitch: rows of (φ̇, θ̇, ψ̇) = E⁻¹ ω_B; η̈ = E⁻¹ (ω̇_B − Ė η̇).
      const double quat[4] = {q0(3), q0(4), q0(5), q0(6)};
      double rpy[3];
      quaternion_to_euler_zyx(quat, rpy);
      const double cr = std::cos(rpy[0]), sr = std::sin(rpy[0]), cp = std::cos(rpy[1]), sp = std::sin(rpy[1]);
      const double tp = sp / cp;
      const double wx = v0(3), wy = v0(4), wz = v0(5);
      const double dr = wx + sr * tp * wy + cr * tp * wz, dp = cr * wy - sr * wz, dy = (sr * wy + cr * wz) / cp;
      const double e0 = -cp * dp * dy;
      const double e1 = -sr * dr * dp + cr * cp * dr * dy - sr * sp * dp * dy;
      const double e2 = -cr * dr * dp - sr * cp * dr * dy - cr * sp * dp * dy;
      y[4] = rpy[0];
      y[5] = rpy[1];
      Jy(4, 3) = 1.0;
      Jy(4, 4) = sr * tp;
      Jy(4, 5) = cr * tp;
      Jy(5, 4) = cr;
      Jy(5, 5) = -sr;
      bias[4] = -(e0 + sr * tp * e1 + cr * tp * e2);
      bias[5] = -(cr * e1 - sr * e2);
    } else {
      com_minus_foot(1, 4);
      joint(1, cassie::kHipYaw, 7);
      // Swing sole pitch d_z, d = R_WF a: ḋ = ω × d, d̈ = ω̇ × d + ω × (ω × d).
      const int fb = dynamics::cassie_body<kKind>(cassie::LegSide::kRight, Traits::kFoot);
      dynamics::point_jacobian(model, kin0, fb, zero, Jl, Ja);
      const Eigen::Vector3d d = kin0.R_WB[fb] * geometry.sole_axis_foot[1];
      const Eigen::Vector3d w = dynamics::angular_velocity_W(kin0, fb);
      const Eigen::Vector3d al = dynamics::angular_bias_acceleration_W(kin0, fb);
      y[8] = d(2);
      Jy.row(8) = d(1) * Ja.row(0) - d(0) * Ja.row(1);
      bias[8] = al.cross(d)(2) + w.cross(w.cross(d))(2);
    }
    if constexpr (kFull) {
      for (int side = 0; side < 2; ++side) {
        Jy.col(v_index(side, cassie::kShin)).setZero();
        Jy.col(v_index(side, cassie::kHeelSpring)).setZero();
        // ∂θ_t/∂θ_k = −1: the tarsus column moves onto the knee (θ̈_t = −θ̈_k, no extra bias).
        Jy.col(v_index(side, cassie::kKnee)) -= Jy.col(v_index(side, cassie::kTarsus));
        Jy.col(v_index(side, cassie::kTarsus)).setZero();
      }
    }
    for (int o = 0; o < kOut; ++o) yd[o] = Jy.row(o).dot(v0);
    return true;
  }

  // The table's nodes a, b around t (t since DS start; DS nodes up to T_ds, SS nodes after) and
  // the weight of b, for linear interpolation between them.
  void bracket(double t, int& a, int& b, double& w) const {
    const int first = t <= table.ds_duration_s + 1e-12 ? 0 : table.num_ds_nodes;
    const int count = first == 0 ? table.num_ds_nodes : table.num_ss_nodes;
    a = first;
    while (a + 2 < first + count && table.nodes[a + 1].t_s < t) ++a;
    b = a + 1;
    const double span = table.nodes[b].t_s - table.nodes[a].t_s;
    w = span > 0.0 ? std::clamp((t - table.nodes[a].t_s) / span, 0.0, 1.0) : 0.0;
  }

  // Table torques linearly interpolated between the nodes.
  VecU table_torque(double t) const {
    int a, b;
    double w;
    bracket(t, a, b, w);
    VecU u;
    for (int m = 0; m < kMotors; ++m) u(m) = (1.0 - w) * table.nodes[a].u_Nm[m] + w * table.nodes[b].u_Nm[m];
    return u;
  }

  // The planned right-sole normal force [N] linearly interpolated between the (DS) nodes.
  double table_right_normal_force(double t) const {
    int a, b;
    double w;
    bracket(t, a, b, w);
    return (1.0 - w) * table.nodes[a].f_right_W_N[2] + w * table.nodes[b].f_right_W_N[2];
  }

  // The controller of one domain at (q, v), time t since DS start (see gait_checker.hpp):
  // v̇ and λ are affine in u through the constrained dynamics,
  //   λ = S⁻¹ (c − J D⁻¹ (F_s − h + B u)),  S = J D⁻¹ Jᵀ,  c = −J̇ v − 2ω_b J v − ω_b² (Γ − Γ*),
  //   v̇ = D⁻¹ (F_s − h + B u + Jᵀ λ) = a₀ + A u,
  // and the output rows J_y v̇ = ÿ_cmd − J̇_y v are G u = g with G = J_y A.
  template <CassieDomain kDom, int kOut>
  GaitCheckStatus evaluate(const VecQ& q, const VecV& v, double t, const Domain& dom,
                           Sample<dynamics::cassie_domain_rows(kDom)>& s) {
    constexpr int kNc = dynamics::cassie_domain_rows(kDom);
    if (dynamics::compute_kinematics(model, q, v, kin) != dynamics::KinematicsStatus::kOk) {
      return GaitCheckStatus::kDynamicsFailed;
    }
    dynamics::mass_matrix(model, kin, D, crba);
    dynamics::bias_forces(model, kin, h, rnea);
    // Passive forces: the leaf springs (F_s) and the table's joint damping −b ∘ v.
    r0 = dynamics::cassie_spring_forces<double, kKind>(springs, q, v) - damping.cwiseProduct(v) - h;
    dynamics::HolonomicConstraints<double, kNc, kNv> hc;
    if (dynamics::cassie_domain_constraints<double, kKind, kDom>(model, geometry, q, kin, hc) !=
        dynamics::ConstraintStatus::kOk) {
      return GaitCheckStatus::kDynamicsFailed;
    }
    llt_D.compute(D);
    if (llt_D.info() != Eigen::Success) return GaitCheckStatus::kDynamicsFailed;
    const Eigen::Matrix<double, kNv, kNc> minv_JT = llt_D.solve(hc.J.transpose());
    minv_r0 = llt_D.solve(r0);
    minv_B = llt_D.solve(B);
    const Eigen::Matrix<double, kNc, kNc> S = hc.J * minv_JT;
    const Eigen::LLT<Eigen::Matrix<double, kNc, kNc>> llt_S(S);
    if (llt_S.info() != Eigen::Success) return GaitCheckStatus::kDynamicsFailed;
    Eigen::Matrix<double, kNc, 1> c = -hc.Jdot_v;
    const double wb = config.baumgarte_rate_radps;
    if (wb > 0.0) {
      const Eigen::Matrix<double, kNc, 1> Jv = hc.J * v;
      const int feet_rows = kNc - 2;
      for (int r = 0; r < kNc; ++r) {
        double err = hc.gamma(r);
        if (r < feet_rows) {
          err -= gamma_target[r];
          if (r % dynamics::kFootContactRows == 4) err = wrap_angle(err);
        }
        c(r) -= 2.0 * wb * Jv(r) + wb * wb * err;
      }
    }
    const Eigen::Matrix<double, kNc, 1> lambda0 = llt_S.solve(c - hc.J * minv_r0);
    const Eigen::Matrix<double, kNc, kMotors> lambda_u = -llt_S.solve(hc.J * minv_B);
    a0 = minv_r0 + minv_JT * lambda0;
    A = minv_B + minv_JT * lambda_u;

    Eigen::Matrix<double, kOut, kNv> Jy;
    double yd[kOut], bias[kOut];
    if (!outputs<kOut>(q, v, s.y, yd, Jy, bias)) return GaitCheckStatus::kDynamicsFailed;
    const double T = dom.duration_s;
    const double phase = (t - dom.t0_s) / T;
    const double kp = table.bounds.kp, kd = table.bounds.kd;
    Eigen::Matrix<double, kOut, 1> g;
    for (int o = 0; o < kOut; ++o) {
      const double* alpha = dom.alpha[o];
      const double b0 = gaits::bezier_value(alpha, phase);
      const double b1 = gaits::bezier_d1(alpha, phase) / T;
      const double b2 = gaits::bezier_d2(alpha, phase) / (T * T);
      s.y_des[o] = b0;
      s.yd_err[o] = yd[o] - b1;
      const double ydd_cmd = b2 - kd * (yd[o] - b1) - kp * (s.y[o] - b0);
      g(o) = ydd_cmd - bias[o] - Jy.row(o).dot(a0);
    }
    const Eigen::Matrix<double, kOut, kMotors> G = Jy * A;
    if constexpr (kOut == gaits::kSsOutputs) {
      // Square: the 9 powered motors (left toe held at 0) for the 9 outputs.
      Eigen::Matrix<double, kOut, kOut> G9;
      for (int m = 0, col = 0; m < kMotors; ++m) {
        if (m == kStanceToeMotor) continue;
        if (col < kOut) G9.col(col) = G.col(m);
        ++col;
      }
      const Eigen::FullPivLU<Eigen::Matrix<double, kOut, kOut>> lu(G9);
      if (!lu.isInvertible()) return GaitCheckStatus::kOutputsSingular;
      const Eigen::Matrix<double, kOut, 1> u9 = lu.solve(g);
      for (int m = 0, col = 0; m < kMotors; ++m) {
        if (m == kStanceToeMotor) {
          s.u(m) = 0.0;
          continue;
        }
        s.u(m) = u9(col < kOut ? col : 0);
        ++col;
      }
    } else {
      // min Σ_m ((u_m − u_table,m) / limit_m)² subject to G u = g, with W⁻¹ = diag(limit_m²)
      // (normalised by the largest): u = u_t + W⁻¹ Gᵀ (G W⁻¹ Gᵀ)⁻¹ (g − G u_t). Each motor gives
      // up the same fraction of its range to the output rows. With unit weights the correction
      // spread evenly in N·m, and the lifting foot's toe motor (limit 45 N·m against 195.2 for the
      // knee), which sets that sole's pitch moment, moved by tenths of a N·m in the last DS step,
      // where f_z → 0 leaves the ZMP no room: excess 0.265 N·m on the full table (tolerance 0.08);
      // with the normalised weights 0.019 (the simple table's checks moved by < 0.01 of their
      // margins).
      const VecU u_ref = table_torque(t);
      if constexpr (kFull) {
        // The lifting (right) sole's normal force follows the plan's, linearly interpolated between
        // the DS nodes, as a 7th row: the load moves to the stance foot as planned and the lift
        // event f_z = 0 falls at T_ds (the paper's controller blends the stance feed-forward
        // between the feet in DS for the same reason). Without it the full model's foot unloaded
        // 2.4 ms early and the SS inherited the mismatch (docs/gaits.md). Only here: in the simple
        // model the outputs already fix the load split of the rigid closed chain, and the row is
        // nearly dependent on theirs (thousands of N m near the lift).
        constexpr int kRows = kOut + 1;
        constexpr int kLiftRow = dynamics::kFootContactRows + 2;
        Eigen::Matrix<double, kRows, kMotors> Ga;
        Eigen::Matrix<double, kRows, 1> ga;
        Ga.template topRows<kOut>() = G;
        ga.template head<kOut>() = g;
        Ga.row(kOut) = lambda_u.row(kLiftRow);
        ga(kOut) = table_right_normal_force(t) - lambda0(kLiftRow);
        const Eigen::Matrix<double, kMotors, kRows> WGt = torque_weight_inv.asDiagonal() * Ga.transpose();
        const Eigen::LLT<Eigen::Matrix<double, kRows, kRows>> llt_G(Ga * WGt);
        if (llt_G.info() != Eigen::Success) return GaitCheckStatus::kOutputsSingular;
        s.u = u_ref + WGt * llt_G.solve(ga - Ga * u_ref);
      } else {
        const Eigen::Matrix<double, kMotors, kOut> WGt = torque_weight_inv.asDiagonal() * G.transpose();
        const Eigen::LLT<Eigen::Matrix<double, kOut, kOut>> llt_G(G * WGt);
        if (llt_G.info() != Eigen::Success) return GaitCheckStatus::kOutputsSingular;
        s.u = u_ref + WGt * llt_G.solve(g - G * u_ref);
      }
    }
    s.lambda = lambda0 + lambda_u * s.u;
    s.vdot = a0 + A * s.u;
    return GaitCheckStatus::kOk;
  }

  // Configuration rate: ṗ = v_lin (world), quat rate ½ quat ⊗ (0, ω_B), joints q̇ = v.
  static void configuration_rate(const VecQ& q, const VecV& v, VecQ& qd) {
    for (int i = 0; i < 3; ++i) qd(i) = v(i);
    const double w = q(3), x = q(4), y = q(5), z = q(6), ox = v(3), oy = v(4), oz = v(5);
    qd(3) = 0.5 * (-x * ox - y * oy - z * oz);
    qd(4) = 0.5 * (w * ox + y * oz - z * oy);
    qd(5) = 0.5 * (w * oy + z * ox - x * oz);
    qd(6) = 0.5 * (w * oz + x * oy - y * ox);
    for (int i = 6; i < kNv; ++i) qd(i + 1) = v(i);
  }
  static void normalize_quaternion(VecQ& q) { q.template segment<4>(3).normalize(); }

  // --- The run ---------------------------------------------------------------------------------
  GaitCheckReport report;
  Worst friction_x{true}, friction_y{true}, normal{false}, zmp{true}, torsion{true}, torque{true};
  Worst joint_limit{true}, swing_min{false}, swing_max{true}, track_ds{true}, track_ss{true};
  Worst envelope{true};        // |u| − available torque at the joint's speed
  Worst landing_min{false};    // swing sole height in the last SS interval
  double last_interval_z = 0.0, last_interval_s = 0.0;  // swing sole height at the last SS interval's start
  Worst start_err_ds{true}, start_err_ss{true};
  Worst swing_yaw{true}, swing_pitch{true};  // |angle| − band
  Worst clear_window[3] = {Worst(false), Worst(false), Worst(false)};
  Worst clear_exact[3] = {Worst(false), Worst(false), Worst(false)};
  double clear_exact_dist[3] = {1e9, 1e9, 1e9};
  // The worst deviations of a state (x, ẋ) from a reference node, per kind of coordinate.
  struct StateWorst {
    Worst pos{true}, ang{true}, joint{true}, lin_vel{true}, rate{true}, joint_rate{true};
  };
  StateWorst plan;
  Worst plan_com{true}, plan_spring{true}, plan_torque{true}, plan_force{true};
  Worst node0_torque{true}, node0_force{true};  // the controller at the table's own node 0
  Worst plan_residual{true};                     // |y − B_α| at the table's own node states
  double lift_force_N = 0.0;

  double mu() const { return table.bounds.friction_mu; }

  void check_contacts(const double* lambda, int num_feet, double t) {
    for (int f = 0; f < num_feet; ++f) {
      const double* l = lambda + f * dynamics::kFootContactRows;
      const double fz = l[2];
      const char* w = side_name(f);
      friction_x.update(std::fabs(l[0]) - mu() * fz, t, w, "foot");
      friction_y.update(std::fabs(l[1]) - mu() * fz, t, w, "foot");
      normal.update(fz, t, w, "foot");
      zmp.update(std::fabs(l[3]) - table.bounds.half_sole_length_m * fz, t, w, "foot");
      torsion.update(std::fabs(l[4]) - table.bounds.torsion_arm_m * fz, t, w, "foot");
    }
  }

  void check_state(const VecQ& q, const VecV& v, const VecU& u, double t) {
    for (int m = 0; m < kMotors; ++m) {
      const cassie::ActuatorParams& act = cassie::kLegActuators[m % 5];
      const double limit = config.torque_limit_scale * cassie::joint_torque_limit_Nm(act);
      torque.update(std::fabs(u(m)) - limit, t, side_name(m / 5), act.name);
      // The torque–speed envelope at the motor joint's rate (cassie::available_joint_torque_Nm).
      const double omega = v(dynamics::cassie_motor_v_index<kKind>(m));
      envelope.update(std::fabs(u(m)) - config.torque_limit_scale * cassie::available_joint_torque_Nm(act, omega), t,
                      side_name(m / 5), act.name);
    }
    for (int side = 0; side < 2; ++side) {
      for (int j = 0; j < kJ; ++j) {
        const int i = v_index(side, j);
        if (!joint_limited[i]) continue;
        const double x = q(i + 1);
        joint_limit.update(std::max(joint_lo[i] - x, x - joint_hi[i]), t, side_name(side), kJointNames[full_joint[j]]);
      }
    }
  }

  // Tracking: the output error e = y − B_α must follow the commanded error dynamics
  // ë + k_d ė + k_p e = 0 from its value at the domain's start (t0): what the controller is for
  // (no saturation, no singular output map, no integration trouble). The start error itself — the
  // executed state at the switch against the plan's, e.g. the full model's spring deflections
  // moving the undeflected-leg outputs — is reported separately (informational); the plan
  // checks bound the motion it causes.
  template <int kNc>
  void check_tracking(const Sample<kNc>& s, int n, bool ss, double t, double t0, double* e0, double* ed0) {
    const bool start = t == t0;
    for (int o = 0; o < n; ++o) {
      const char* name = ss ? kSsOutputNames[o] : kDsOutputNames[o];
      const double e = s.y[o] - s.y_des[o];
      if (start) {
        e0[o] = e;
        ed0[o] = s.yd_err[o];
        (ss ? start_err_ss : start_err_ds).update(std::fabs(e), t, name, "");
      }
      const double e_pd = pd_error(e0[o], ed0[o], table.bounds.kp, table.bounds.kd, t - t0);
      (ss ? track_ss : track_ds).update(std::fabs(e - e_pd), t, name, "");
    }
  }

  // Solution at time τ of ë + k_d ė + k_p e = 0 from e(0) = e0, ė(0) = ė0 (all damping cases).
  static double pd_error(double e0, double ed0, double kp, double kd, double tau) {
    const double disc = kd * kd - 4.0 * kp;
    const double sigma = -0.5 * kd;
    if (disc > 1e-9 * kd * kd) {
      const double r1 = sigma + 0.5 * std::sqrt(disc), r2 = sigma - 0.5 * std::sqrt(disc);
      const double c1 = (ed0 - r2 * e0) / (r1 - r2);
      return c1 * std::exp(r1 * tau) + (e0 - c1) * std::exp(r2 * tau);
    }
    if (disc < -1e-9 * kd * kd) {
      const double w = 0.5 * std::sqrt(-disc);
      return std::exp(sigma * tau) * (e0 * std::cos(w * tau) + (ed0 - sigma * e0) / w * std::sin(w * tau));
    }
    return (e0 + (ed0 - sigma * e0) * tau) * std::exp(sigma * tau);
  }

  // Swing (right) sole height above the ground, from `kin` of the last evaluation: its capsule's
  // lowest point, the axis midpoint's z less cassie::kSoleAxisHeightInContact_m.
  double swing_height() const {
    const int fb = dynamics::cassie_body<kKind>(cassie::LegSide::kRight, Traits::kFoot);
    return dynamics::point_position_W(kin, fb, geometry.sole_mid_foot_m[1])(2) - cassie::kSoleAxisHeightInContact_m;
  }
  // Swing (right) sole axis midpoint velocity [m/s], world axes, from `kin` of the last evaluation.
  Eigen::Vector3d swing_velocity() const {
    const int fb = dynamics::cassie_body<kKind>(cassie::LegSide::kRight, Traits::kFoot);
    return dynamics::point_velocity_W(kin, fb, geometry.sole_mid_foot_m[1]);
  }

  // Swing (right) sole line's yaw (heel → toe, 0 pointing forward) and pitch (its inclination),
  // from `kin` of the last evaluation: what the NLP bounds at the nodes.
  void swing_sole_angles(double& yaw_rad, double& pitch_rad) const {
    const int fb = dynamics::cassie_body<kKind>(cassie::LegSide::kRight, Traits::kFoot);
    const Eigen::Vector3d d = kin.R_WB[fb] * geometry.sole_axis_foot[1];
    yaw_rad = std::atan2(-d(1), -d(0));
    pitch_rad = std::asin(std::clamp(d(2), -1.0, 1.0));
  }

  double total_com_z(const VecQ& q) {
    VecV zero = VecV::Zero();
    dynamics::compute_kinematics(model, q, zero, kin0);
    double m = 0.0, mz = 0.0;
    for (int b = 0; b < model.num_bodies && b < kB; ++b) {
      const dynamics::SpatialInertia<double>& I = model.bodies[b].inertia;
      m += I.mass_kg;
      mz += I.mass_kg * kin0.p_WB[b](2) + (kin0.R_WB[b] * I.h)(2);
    }
    return mz / m;
  }

  // Deviation of (x, ẋ) from node `ref` at time t into `w` (base angles wrapped to ±π).
  void compare_state(const double* x, const double* xd, const gaits::GaitNode& ref, double t, StateWorst& w) const {
    const char* axis[3] = {"x", "y", "z"};
    const char* angle[3] = {"roll", "pitch", "yaw"};
    for (int i = 0; i < 3; ++i) {
      w.pos.update(std::fabs(x[i] - ref.x[i]), t, "base ", axis[i]);
      w.lin_vel.update(std::fabs(xd[i] - ref.xd[i]), t, "base ", axis[i]);
      w.ang.update(std::fabs(wrap_angle(x[3 + i] - ref.x[3 + i])), t, "base ", angle[i]);
      w.rate.update(std::fabs(xd[3 + i] - ref.xd[3 + i]), t, "base ", angle[i]);
    }
    for (int side = 0; side < 2; ++side) {
      for (int j = 0; j < kJ; ++j) {
        const int i = v_index(side, j);
        w.joint.update(std::fabs(x[i] - ref.x[i]), t, side_name(side), kJointNames[full_joint[j]]);
        w.joint_rate.update(std::fabs(xd[i] - ref.xd[i]), t, side_name(side), kJointNames[full_joint[j]]);
      }
    }
  }

  // Planned versus executed at node k (executed state q, v and torques u, sole forces lambda).
  void compare_node(int k, const VecQ& q, const VecV& v, const VecU& u, const double* lambda, int num_feet) {
    const gaits::GaitNode& n = table.nodes[k];
    double x[kNv], xd[kNv];
    model_to_table(q, v, x, xd);
    const double t = n.t_s;
    compare_state(x, xd, n, t, plan);
    plan_com.update(std::fabs(total_com_z(q) - n.p_com_W_m[2]), t, "", "");
    if constexpr (kFull) {
      const int sj[4][2] = {{0, cassie::kShin}, {0, cassie::kHeelSpring}, {1, cassie::kShin}, {1, cassie::kHeelSpring}};
      for (int k2 = 0; k2 < 4; ++k2) {
        plan_spring.update(std::fabs(q(v_index(sj[k2][0], sj[k2][1]) + 1) - n.spring_rad[k2]), t,
                           side_name(sj[k2][0]), kJointNames[sj[k2][1]]);
      }
    }
    for (int m = 0; m < kMotors; ++m) {
      plan_torque.update(std::fabs(u(m) - n.u_Nm[m]), t, side_name(m / 5), cassie::kLegActuators[m % 5].name);
      if (k == 0) node0_torque.update(std::fabs(u(m) - n.u_Nm[m]), t, side_name(m / 5), cassie::kLegActuators[m % 5].name);
    }
    for (int f = 0; f < num_feet; ++f) {
      const double* planned = f == 0 ? n.f_left_W_N : n.f_right_W_N;
      for (int i = 0; i < 3; ++i) {
        const double df = std::fabs(lambda[f * dynamics::kFootContactRows + i] - planned[i]);
        plan_force.update(df, t, side_name(f), "foot");
        if (k == 0) node0_force.update(df, t, side_name(f), "foot");
      }
    }
  }

  // One classical RK4 step of length dt from (q, v) at time t, s1 the evaluation at its start; the
  // quaternion is integrated in R⁴ and renormalised.
  template <CassieDomain kDom, int kOut>
  GaitCheckStatus rk4_step(VecQ& q, VecV& v, double t, double dt, const Domain& dom,
                           const Sample<dynamics::cassie_domain_rows(kDom)>& s1) {
    constexpr int kNc = dynamics::cassie_domain_rows(kDom);
    Sample<kNc> s2, s3, s4;
    VecQ qd1, qd2, qd3, qd4, qs;
    VecV vs;
    configuration_rate(q, v, qd1);
    auto stage = [&](const VecQ& dq, const Sample<kNc>& prev, double step, Sample<kNc>& out, VecQ& qd_out) {
      qs = q + step * dq;
      normalize_quaternion(qs);
      vs = v + step * prev.vdot;
      const GaitCheckStatus ss = evaluate<kDom, kOut>(qs, vs, t + step, dom, out);
      configuration_rate(qs, vs, qd_out);
      return ss;
    };
    GaitCheckStatus st;
    if ((st = stage(qd1, s1, 0.5 * dt, s2, qd2)) != GaitCheckStatus::kOk ||
        (st = stage(qd2, s2, 0.5 * dt, s3, qd3)) != GaitCheckStatus::kOk ||
        (st = stage(qd3, s3, dt, s4, qd4)) != GaitCheckStatus::kOk) {
      return st;
    }
    q += (dt / 6.0) * (qd1 + 2.0 * qd2 + 2.0 * qd3 + qd4);
    v += (dt / 6.0) * (s1.vdot + 2.0 * s2.vdot + 2.0 * s3.vdot + s4.vdot);
    normalize_quaternion(q);
    return GaitCheckStatus::kOk;
  }

  // RK4 over one domain from dom.t0_s for `steps` steps of dt; checks at the start of every step
  // and at the end. Node k of the domain is compared at step k · steps_per_interval.
  // DS ends at the lift event (paper Sec. II-B: lift is state dependent): when the right sole's
  // normal force reaches zero before T_ds the robot lifts the foot there, the crossing is located
  // by bisection of the step that crossed (kLiftBisections halvings, ~1e-8 of a step) and DS ends
  // there; *t_end_s (if not null) is where the domain ended.
  template <CassieDomain kDom, int kOut>
  GaitCheckStatus integrate(VecQ& q, VecV& v, const Domain& dom, int steps, int first_node, int num_nodes,
                            double* t_end_s) {
    constexpr int kNc = dynamics::cassie_domain_rows(kDom);
    constexpr bool kLiftGuard = kDom == CassieDomain::kDoubleSupport;
    constexpr int kLiftRow = dynamics::kFootContactRows + 2;  // right f_z
    constexpr int kLiftBisections = 28;
    const int num_feet = kDom == CassieDomain::kDoubleSupport ? 2 : 1;
    const double dt = dom.duration_s / steps;
    const int per_node = (num_nodes > 1 && steps % (num_nodes - 1) == 0) ? steps / (num_nodes - 1) : 0;
    Sample<kNc> s1, s_prev;
    double e0[gaits::kSsOutputs] = {}, ed0[gaits::kSsOutputs] = {};  // output error at the domain's start
    VecQ q_prev = q;
    VecV v_prev = v;
    if (t_end_s != nullptr) *t_end_s = dom.t0_s;
    for (int n = 0; n <= steps; ++n) {
      double t = dom.t0_s + n * dt;
      GaitCheckStatus st = evaluate<kDom, kOut>(q, v, t, dom, s1);
      if (st != GaitCheckStatus::kOk) {
        report.failure_time_s = t;
        return st;
      }
      bool lifted = false;
      if (kLiftGuard && n > 0 && s1.lambda(kLiftRow) < 0.0 && s_prev.lambda(kLiftRow) >= 0.0) {
        // The force crossed zero during the last step: bisect its length h ∈ (0, dt]. Each trial
        // restarts from the step's start state and ends evaluated at t − dt + length_s (in s1).
        const double t_step = t - dt;
        auto step_from_start = [&](double length_s) {
          q = q_prev;
          v = v_prev;
          GaitCheckStatus r = rk4_step<kDom, kOut>(q, v, t_step, length_s, dom, s_prev);
          if (r == GaitCheckStatus::kOk) r = evaluate<kDom, kOut>(q, v, t_step + length_s, dom, s1);
          if (r != GaitCheckStatus::kOk) report.failure_time_s = t_step + length_s;
          return r;
        };
        double lo = 0.0, hi = dt;
        for (int b = 0; b < kLiftBisections; ++b) {
          const double mid = 0.5 * (lo + hi);
          if ((st = step_from_start(mid)) != GaitCheckStatus::kOk) return st;
          (s1.lambda(kLiftRow) < 0.0 ? hi : lo) = mid;
        }
        if ((st = step_from_start(lo)) != GaitCheckStatus::kOk) return st;
        t = t_step + lo;
        lifted = true;
      }
      check_contacts(s1.lambda.data(), num_feet, t);
      check_state(q, v, s1.u, t);
      check_tracking(s1, kOut, dom.single_support, t, dom.t0_s, e0, ed0);
      if (dom.single_support) {
        const double z = swing_height();
        if (per_node > 0 && n == steps - per_node) {
          last_interval_z = z;
          last_interval_s = per_node * dt;
        }
        // The landing interval is bounded by the touchdown height tolerance instead (config).
        (per_node > 0 && n > steps - per_node ? landing_min : swing_min).update(z, t, "right sole", "");
        swing_max.update(z, t, "right sole", "");
        double yaw_rad, pitch_rad;
        swing_sole_angles(yaw_rad, pitch_rad);
        swing_yaw.update(std::fabs(yaw_rad) - table.bounds.swing_yaw_max_rad, t, "right sole", "");
        swing_pitch.update(std::fabs(pitch_rad) - table.bounds.swing_pitch_max_rad, t, "right sole", "");
        const double phase = n / static_cast<double>(steps);
        for (int c = 0; c < 3; ++c) {
          const double centre = 0.25 * (c + 1);
          if (std::fabs(phase - centre) <= config.clearance_window + 1e-12) {
            // Best height within the window: the clearance must be reached around that phase.
            if (!clear_window[c].seen || z > clear_window[c].value) {
              clear_window[c].seen = true;
              clear_window[c].value = z;
              clear_window[c].t_s = t;
              clear_window[c].where = "right sole";
            }
          }
          if (std::fabs(phase - centre) < clear_exact_dist[c]) {
            clear_exact_dist[c] = std::fabs(phase - centre);
            clear_exact[c].seen = true;
            clear_exact[c].value = z;
            clear_exact[c].t_s = t;
            clear_exact[c].where = "right sole";
          }
        }
      } else if (n == steps || lifted) {
        lift_force_N = s1.lambda(kLiftRow);
      }
      if (!lifted && per_node > 0 && n % per_node == 0) {
        compare_node(first_node + n / per_node, q, v, s1.u, s1.lambda.data(), num_feet);
      }
      if (t_end_s != nullptr) *t_end_s = t;
      if (n == steps || lifted) break;
      ++report.steps;
      q_prev = q;
      v_prev = v;
      s_prev = s1;
      if ((st = rk4_step<kDom, kOut>(q, v, t, dt, dom, s1)) != GaitCheckStatus::kOk) {
        report.failure_time_s = t;
        return st;
      }
    }
    return GaitCheckStatus::kOk;
  }

  void add(const char* group, const char* name, const char* unit, const Worst& w, double bound, bool informational = false) {
    GaitCheckItem it;
    it.group = group;
    it.name = name;
    it.unit = unit;
    it.where = w.where;
    it.value = w.value;
    it.bound = bound;
    it.upper = w.upper;
    it.t_s = w.t_s;
    it.informational = informational;
    report.items.push_back(it);
  }
  void add_value(const char* group, const char* name, const char* unit, const char* where, double value, double bound,
                 bool upper, double t, bool informational = false) {
    Worst w(upper);
    w.update(value, t, where, "");
    add(group, name, unit, w, bound, informational);
  }

  void add_constraint_items() {
    add("info", "node 0 torque vs table", "N m", node0_torque, 0.0, true);
    add("info", "node 0 sole force vs table", "N", node0_force, 0.0, true);
    add("info", "plan output error at nodes", "m or rad", plan_residual, 0.0, true);
    const double tolN = config.contact_force_tol_N;
    add("constraint", "friction x", "N (|f_x| - mu f_z)", friction_x, tolN);
    add("constraint", "friction y", "N (|f_y| - mu f_z)", friction_y, tolN);
    add("constraint", "normal force", "N (f_z)", normal, -tolN);
    add("constraint", "zmp", "N m (|M_pitch| - l f_z)", zmp, tolN * table.bounds.half_sole_length_m);
    add("constraint", "torsion", "N m (|M_yaw| - a f_z)", torsion, tolN * table.bounds.torsion_arm_m);
    add("constraint", "torque limit", "N m (|u| - limit)", torque, 0.0);
    add("constraint", "torque-speed envelope", "N m (|u| - available at |w|)", envelope, 0.0);
    add("constraint", "joint limit", "rad (beyond range)", joint_limit, 0.0);
    add("constraint", "swing height min", "m", swing_min, -config.swing_ground_tol_m);
    add("constraint", "swing height min, last SS interval", "m", landing_min, -config.touchdown_height_tol_m);
    add("constraint", "swing height max", "m", swing_max, table.bounds.max_swing_height_m);
    add("constraint", "swing sole yaw", "rad (|yaw| - band)", swing_yaw, config.swing_angle_tol_rad);
    add("constraint", "swing sole pitch", "rad (|pitch| - band)", swing_pitch, config.swing_angle_tol_rad);
    const char* clear_names[3] = {"clearance 1/4 (window)", "clearance 1/2 (window)", "clearance 3/4 (window)"};
    const char* exact_names[3] = {"clearance 1/4 (exact phase)", "clearance 1/2 (exact phase)",
                                  "clearance 3/4 (exact phase)"};
    for (int c = 0; c < 3; ++c) {
      const double bound = c == 1 ? table.bounds.min_clearance_mid_m : table.bounds.min_clearance_quarter_m;
      add("constraint", clear_names[c], "m", clear_window[c], bound);
      add("info", exact_names[c], "m", clear_exact[c], bound, true);
    }
    add("constraint", "tracking DS", "m or rad", track_ds, config.tracking_tol);
    add("constraint", "tracking SS", "m or rad", track_ss, config.tracking_tol);
    add("info", "output error at DS start", "m or rad", start_err_ds, 0.0, true);
    add("info", "output error at SS start", "m or rad", start_err_ss, 0.0, true);
  }

  // The plan's own output error y^a(q_k) − B_α(t_k) at its nodes (the table's states, not the
  // executed ones). In continuous time it is zero: ÿ + k_d ẏ + k_p y = 0 from y = ẏ = 0 at each
  // domain's start keeps y ≡ 0. What is left is the collocation error of the trapezoidal rule,
  // which the closed loop cannot follow: it is the first thing to look at when the executed
  // motion leaves the plan (informational).
  // y^a(q_k) − B_α(t_k) at one node's own state, in the domain's outputs.
  template <CassieDomain kDom, int kOut>
  GaitCheckStatus node_output_residual(const gaits::GaitNode& n, const Domain& dom, const char* const* names) {
    VecQ q;
    VecV v;
    table_to_model(n.x, n.xd, q, v);
    Sample<dynamics::cassie_domain_rows(kDom)> s;
    const GaitCheckStatus st = evaluate<kDom, kOut>(q, v, n.t_s, dom, s);
    for (int o = 0; o < kOut && st == GaitCheckStatus::kOk; ++o) {
      plan_residual.update(std::fabs(s.y[o] - s.y_des[o]), n.t_s, names[o], "");
    }
    return st;
  }

  GaitCheckStatus plan_output_residual() {
    const Domain ds{false, gaits::kDsOutputs, table.alpha_ds, table.ds_duration_s, 0.0};
    const Domain ss{true, gaits::kSsOutputs, table.alpha_ss, table.ss_duration_s, table.ds_duration_s};
    for (int k = 0; k < table.num_ds_nodes + table.num_ss_nodes; ++k) {
      const gaits::GaitNode& n = table.nodes[k];
      const GaitCheckStatus st =
          k < table.num_ds_nodes
              ? node_output_residual<CassieDomain::kDoubleSupport, gaits::kDsOutputs>(n, ds, kDsOutputNames)
              : node_output_residual<CassieDomain::kSingleSupportLeft, gaits::kSsOutputs>(n, ss, kSsOutputNames);
      if (st != GaitCheckStatus::kOk) {
        report.failure_time_s = n.t_s;
        return st;
      }
    }
    return GaitCheckStatus::kOk;
  }

  static int steps_for(double duration, int intervals, double step) {
    const int per = std::max(1, static_cast<int>(std::ceil(duration / intervals / step - 1e-9)));
    return per * intervals;
  }

  void run() {
    report.table_name = table.name != nullptr ? table.name : "?";
    const int nds = table.num_ds_nodes, nss = table.num_ss_nodes;
    if (table.num_coordinates != kNv || nds < 2 || nss < 2 || nds + nss > gaits::kMaxGaitNodes ||
        !(table.ds_duration_s > 0.0) || !(table.ss_duration_s > 0.0) || !(config.step_s > 0.0)) {
      report.status = GaitCheckStatus::kBadTable;
      return;
    }
    if (!init()) {
      report.status = GaitCheckStatus::kModelFailed;
      return;
    }
    VecQ q;
    VecV v;
    table_to_model(table.nodes[0].x, table.nodes[0].xd, q, v);
    {
      dynamics::HolonomicConstraints<double, kNcDs, kNv> hc;
      dynamics::compute_kinematics(model, q, v, kin);
      if (dynamics::cassie_domain_constraints<double, kKind, CassieDomain::kDoubleSupport>(model, geometry, q, kin, hc) !=
          dynamics::ConstraintStatus::kOk) {
        report.status = GaitCheckStatus::kDynamicsFailed;
        return;
      }
      for (int r = 0; r < kNcDs; ++r) gamma_target[r] = r < kNcDs - 2 ? hc.gamma(r) : 0.0;
    }
    if ((report.status = plan_output_residual()) != GaitCheckStatus::kOk) return;
    const double T = table.ds_duration_s + table.ss_duration_s;  // the planned step
    const Domain ds{false, gaits::kDsOutputs, table.alpha_ds, table.ds_duration_s, 0.0};
    const int ds_steps = steps_for(table.ds_duration_s, nds - 1, config.step_s);
    const int ss_steps = steps_for(table.ss_duration_s, nss - 1, config.step_s);
    report.ds_step_s = table.ds_duration_s / ds_steps;
    report.ss_step_s = table.ss_duration_s / ss_steps;
    double t_lift = table.ds_duration_s;
    GaitCheckStatus st = integrate<CassieDomain::kDoubleSupport, gaits::kDsOutputs>(q, v, ds, ds_steps, 0, nds, &t_lift);
    // SS starts at the lift, its phase clock with it (the SS outputs run for T_ss from there).
    const double lift_early_s = table.ds_duration_s - t_lift;
    const Domain ss{true, gaits::kSsOutputs, table.alpha_ss, table.ss_duration_s, t_lift};
    if (st == GaitCheckStatus::kOk) {
      st = integrate<CassieDomain::kSingleSupportLeft, gaits::kSsOutputs>(q, v, ss, ss_steps, nds, nss, nullptr);
    }
    report.status = st;
    report.lift_time_s = t_lift;
    // The step's constraint margins up to where the integration stopped (all of it if it did not).
    add_constraint_items();
    add_value("constraint", "lift before plan", "s (T_ds - t_lift)", "right foot", lift_early_s, config.lift_early_tol_s,
              true, t_lift);
    // In the planned clock (SS runs lift_early_s ahead of it).
    const double shift = report.failure_time_s >= t_lift ? lift_early_s : 0.0;
    const double reached = st == GaitCheckStatus::kOk ? T : report.failure_time_s + shift;
    add_value("constraint", "integration reached", "s", "", reached, T, false, report.failure_time_s);
    if (st != GaitCheckStatus::kOk) return;

    // Touchdown: right sole height before the impact, then the inelastic impact into DS.
    dynamics::compute_kinematics(model, q, v, kin);
    const double touchdown_z = swing_height();
    const Eigen::Vector3d touchdown_v = swing_velocity();
    VecV v_plus;
    Eigen::Matrix<double, kNcDs, 1> impulse;
    if (dynamics::cassie_impact<double, kKind, CassieDomain::kDoubleSupport>(model, geometry, q, v, v_plus, impulse,
                                                                             impact_ws) !=
        dynamics::CassieDynamicsStatus::kOk) {
      report.status = GaitCheckStatus::kDynamicsFailed;
      report.failure_time_s = T;
      return;
    }
    double x[kNv], xd[kNv], px[kNv], pxd[kNv];
    model_to_table(q, v_plus, x, xd);
    relabel_coordinates(x, px, kNv);
    relabel_coordinates(xd, pxd, kNv);
    // Each step's frame advances (v_x T, v_y T) (table gauge: x = 0 at node 0); P negated y.
    px[0] -= table.vx_mps * T;
    px[1] += table.vy_mps * T;
    StateWorst per;
    compare_state(px, pxd, next.nodes[0], T, per);

    add_value("constraint", "impact normal impulse", "N s", "right foot", impulse(dynamics::kFootContactRows + 2), 0.0,
              false, T);
    add_value("info", "lift force (right f_z at lift)", "N", "right foot", lift_force_N, 0.0, true, t_lift, true);

    add_value("periodicity", "touchdown sole height", "m (|z|)", "right sole", std::fabs(touchdown_z),
              config.touchdown_height_tol_m, true, T);
    // Soft touchdown (gaits::kGaitTouchdownBounds, the bounds the NLP solves with), executed.
    const gaits::GaitTouchdownBounds& tb = gaits::kGaitTouchdownBounds;
    const double tol = config.touchdown_velocity_tol_mps;
    add_value("constraint", "touchdown velocity x", "m/s (|v_x|)", "right sole", std::fabs(touchdown_v(0)),
              tb.vxy_max_mps + tol, true, T);
    add_value("constraint", "touchdown velocity y", "m/s (|v_y|)", "right sole", std::fabs(touchdown_v(1)),
              tb.vxy_max_mps + tol, true, T);
    add_value("constraint", "touchdown velocity z (fastest)", "m/s (v_z)", "right sole", touchdown_v(2),
              tb.vz_lo_mps - tol, false, T);
    add_value("constraint", "touchdown velocity z (slowest)", "m/s (v_z)", "right sole", touchdown_v(2),
              tb.vz_hi_mps + tol, true, T);
    const double mean_rate = last_interval_s > 0.0 ? (touchdown_z - last_interval_z) / last_interval_s : 0.0;
    add_value("constraint", "touchdown mean rate, last SS interval (fastest)", "m/s", "right sole", mean_rate,
              tb.mean_rate_lo_mps - tol, false, T);
    add_value("constraint", "touchdown mean rate, last SS interval (rising)", "m/s", "right sole", mean_rate,
              tb.mean_rate_hi_mps + tol, true, T);
    add("periodicity", "periodic base position", "m", per.pos, config.periodic_pos_tol_m);
    add("periodicity", "periodic base angles", "rad", per.ang, config.periodic_angle_tol_rad);
    add("periodicity", "periodic joint angles", "rad", per.joint, config.periodic_angle_tol_rad);
    add("periodicity", "periodic base velocity", "m/s", per.lin_vel, config.periodic_lin_vel_tol_mps);
    add("periodicity", "periodic base rates", "rad/s", per.rate, config.periodic_rate_tol_radps);
    add("periodicity", "periodic joint rates", "rad/s", per.joint_rate, config.periodic_rate_tol_radps);

    add("plan", "plan base position", "m", plan.pos, config.plan_pos_tol_m);
    add("plan", "plan base angles", "rad", plan.ang, config.plan_angle_tol_rad);
    add("plan", "plan joint angles", "rad", plan.joint, config.plan_angle_tol_rad);
    add("plan", "plan base velocity", "m/s", plan.lin_vel, config.plan_lin_vel_tol_mps);
    add("plan", "plan base rates", "rad/s", plan.rate, config.plan_rate_tol_radps);
    add("plan", "plan joint rates", "rad/s", plan.joint_rate, config.plan_rate_tol_radps);
    add("plan", "plan COM height", "m", plan_com, config.plan_com_height_tol_m);
    if constexpr (kFull) add("plan", "plan spring deflection", "rad", plan_spring, config.plan_spring_tol_rad);
    add("info", "plan torque", "N m", plan_torque, 0.0, true);
    add("info", "plan sole force", "N", plan_force, 0.0, true);
  }
};

}  // namespace

// One table of model kKind (the dispatch in gait_checker.cpp has checked the model).
template <CassieModelKind kKind>
GaitCheckReport check_gait_of_model(const gaits::GaitTable& table, const GaitCheckConfig& config,
                                    const gaits::GaitTable* next) {
  auto c = std::make_unique<Checker<kKind>>(table, config, next != nullptr ? *next : table);
  c->run();
  return std::move(c->report);
}

}  // namespace host_sim
