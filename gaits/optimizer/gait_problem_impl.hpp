#pragma once
// The GaitProblem template's definitions (host-only), included by gait_problem_full.cpp and
// gait_problem_simple.cpp, which instantiate one model each: two translation units that compile in
// parallel (both models' AD blocks, with their Hessian tapes, in one file were the longest compile
// of `make test`: its sanitized object finished 2 min 20 s after every other).
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <type_traits>

#include "gaits/optimizer/gait_functors.hpp"
#include "gaits/optimizer/gait_problem.hpp"

namespace gaits::opt {

namespace {  // internal to each instantiating file
constexpr double kInf = 2e19;  // IPOPT's default "infinity" threshold is 1e19

// Typical magnitudes (the inverse is IPOPT's user scaling, nlp_blocks.hpp): node accelerations
// ~10 m/s² or rad/s², motor torques ~50 N·m, contact and loop forces ~100 N (a third of the weight),
// impact impulses ~10 N·s; residuals of the equations of motion ~100 N, of ḧ = 0 ~10 m/s², of the
// impact ~10 N·s (the output rows are in metres or radians already).
constexpr double kAccelerationScale = 10.0;
constexpr double kTorqueScale = 50.0;
constexpr double kForceScale = 100.0;
constexpr double kImpulseScale = 10.0;
constexpr int kStanceToeMotor = 4;  // left toe (motor order: hip roll, hip yaw, hip pitch, knee, toe)

template <class F>
std::unique_ptr<Block> ad(F f, std::vector<int> vars, std::vector<int> rows, int nonlinear) {
  return std::make_unique<AdBlock<F>>(std::move(f), std::move(vars), std::move(rows), nonlinear);
}
std::vector<int> range(int first, int n) {
  std::vector<int> r(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) r[static_cast<size_t>(i)] = first + i;
  return r;
}
std::vector<int> cat(std::initializer_list<std::vector<int>> parts) {
  std::vector<int> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

// Per-leg joint of the model (model's own index) → the parameter table's sim-model body.
template <CassieModelKind kKind>
cassie::LegBody table_body(int j) {
  if constexpr (kKind == CassieModelKind::kFull) {
    return cassie::kJointBody[j];
  } else {
    return cassie::kJointBody[cassie::kSimpleToFull[j]];
  }
}
template <CassieModelKind kKind>
cassie::LegJoint full_joint(int j) {
  if constexpr (kKind == CassieModelKind::kFull) {
    return static_cast<cassie::LegJoint>(j);
  } else {
    return cassie::kSimpleToFull[j];
  }
}
}  // namespace

template <CassieModelKind kKind>
GaitProblem<kKind>::GaitProblem(const GaitSettings& settings) : settings_(settings) {
  build();
}

template <CassieModelKind kKind>
void GaitProblem<kKind>::standing_guess(std::vector<double>& xs) const {
  xs.assign(kNv, 0.0);
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < GM::kJointsPerLeg; ++j) {
      xs[static_cast<size_t>(GM::leg_index(s, j))] =
          cassie::initial_leg_angle(static_cast<cassie::LegSide>(s), full_joint<kKind>(j));
    }
  }
  Eigen::Matrix<double, GM::kNq, 1> q;
  nlp_to_model<double, GM::kNq, kNv>(xs.data(), nullptr, nullptr, q, nullptr, nullptr);
  dynamics::TreeKinematics<double, GM::kBodies> kin;
  dynamics::compute_poses(gm_.model, q, kin);
  const Eigen::Vector3d p = dynamics::point_position_W(kin, GM::foot_body(0), gm_.geometry.sole_mid_foot_m[0]);
  xs[2] = cassie::kSoleAxisHeightInContact_m - p(2);  // the capsule's lowest point on the ground
}

// The leaf-spring joints' NLP coordinates (shin, heel spring; left leg first). Empty for the
// simple model, whose springs are welded.
template <CassieModelKind kKind>
std::vector<int> spring_coordinates() {
  using GM = GaitModel<kKind>;
  if constexpr (kKind == CassieModelKind::kFull) {
    static_assert(GM::leg_index(1, cassie::kShin) == dynamics::cassie_v_index<kKind>(cassie::LegSide::kRight, cassie::kShin));
    return {GM::leg_index(0, cassie::kShin), GM::leg_index(0, cassie::kHeelSpring), GM::leg_index(1, cassie::kShin),
            GM::leg_index(1, cassie::kHeelSpring)};
  }
  return {};
}

// Static (u, λ) at pose x for domain kDomain (initial guess): the minimum-norm solution of
//     B u + J_vᵀ λ + S τ_s = G(q) − F_s(q),
// where τ_s is the extra torque the leaf springs (S: their columns) must carry. The springs are
// unactuated, so without τ_s the only way to hold their joints at x is through the contact and
// loop forces on a millimetre lever: on the full model that guess had ±3.3e4 N of lateral foot
// force and ±3.2e4 N·m of hip roll torque (IPOPT then crawled for 40 iterations at step 1e-4, and
// whether it reached the optimum at 110 iterations or another at 800 was a matter of rounding).
// The springs carry τ_s by deflecting: *spring_deflection_rad (per spring_coordinates()) is the
// change of the spring angles that makes F_s supply it, δ = −τ_s / k.
template <CassieModelKind kKind, CassieDomain kDomain>
void static_guess(const GaitModel<kKind>& gm, const std::vector<double>& x, double* u, double* lambda,
                  std::vector<double>* spring_deflection_rad) {
  using GM = GaitModel<kKind>;
  constexpr int nv = GM::kNv, nq = GM::kNq, nc = dynamics::cassie_domain_rows(kDomain), nm = 10;
  constexpr int ns = kKind == CassieModelKind::kFull ? 4 : 0;
  const std::vector<int> springs = spring_coordinates<kKind>();
  Eigen::Matrix<double, nq, 1> q;
  nlp_to_model<double, nq, nv>(x.data(), nullptr, nullptr, q, nullptr, nullptr);
  const Eigen::Matrix<double, nv, 1> zero = Eigen::Matrix<double, nv, 1>::Zero();
  dynamics::TreeKinematics<double, GM::kBodies> kin;
  dynamics::compute_kinematics(gm.model, q, zero, kin);
  dynamics::RneaWorkspace<double, GM::kBodies> ws;
  Eigen::Matrix<double, nv, 1> g;
  dynamics::inverse_dynamics(gm.model, kin, zero, g, ws);
  g -= dynamics::cassie_spring_forces<double, kKind>(gm.springs, q, zero);
  dynamics::HolonomicConstraints<double, nc, nv> hc;
  dynamics::cassie_domain_constraints<double, kKind, kDomain>(gm.model, gm.geometry, q, kin, hc);
  Eigen::Matrix<double, nv, nm + nc + ns> A = Eigen::Matrix<double, nv, nm + nc + ns>::Zero();
  A.template leftCols<nm>() = dynamics::cassie_actuation_matrix<kKind>();
  A.template middleCols<nc>(nm) = hc.J.transpose();
  for (int i = 0; i < ns; ++i) A(springs[static_cast<size_t>(i)], nm + nc + i) = 1.0;
  // Torques weighted 1, forces weighted 1e-2 (forces are ~100× larger for the same "effort").
  Eigen::Matrix<double, nm + nc + ns, 1> w = Eigen::Matrix<double, nm + nc + ns, 1>::Ones();
  w.template segment<nc>(nm).setConstant(1e2);
  const Eigen::Matrix<double, nv, nv> AWAt = A * w.asDiagonal() * A.transpose() +
                                             1e-9 * Eigen::Matrix<double, nv, nv>::Identity();
  const Eigen::Matrix<double, nv, 1> y = AWAt.ldlt().solve(g);
  const Eigen::Matrix<double, nm + nc + ns, 1> sol = w.asDiagonal() * (A.transpose() * y);
  for (int i = 0; i < nm; ++i) u[i] = sol(i);
  for (int i = 0; i < nc; ++i) lambda[i] = sol(nm + i);
  spring_deflection_rad->assign(static_cast<size_t>(ns), 0.0);
  for (int i = 0; i < ns; ++i) {
    const double k = i % 2 == 0 ? gm.springs.shin_stiffness_Nm_per_rad : gm.springs.heel_stiffness_Nm_per_rad;
    (*spring_deflection_rad)[static_cast<size_t>(i)] = -sol(nm + nc + i) / k;
  }
}

template <CassieModelKind kKind>
void GaitProblem<kKind>::build() {
  const GaitSettings& st = settings_;
  BlockNlp& n = nlp_;
  constexpr int nv = kNv;
  constexpr int nc_ds = dynamics::cassie_domain_rows(CassieDomain::kDoubleSupport);
  constexpr int nc_ss = dynamics::cassie_domain_rows(CassieDomain::kSingleSupportLeft);
  constexpr int nm = dynamics::kCassieNumMotors;
  if (!st.joint_damping) std::fill(std::begin(gm_.damping_Nms_per_rad), std::end(gm_.damping_Nms_per_rad), 0.0);
  std::vector<double> x_stand;
  standing_guess(x_stand);
  const double weight_N = cassie::kTotalMass_kg * cassie::kGravity_m_s2;

  // Joint position, velocity and torque bounds from the parameter table.
  std::vector<double> x_lo(nv), x_hi(nv), xd_max(nv);
  x_lo[0] = x_lo[1] = -0.5;
  x_hi[0] = x_hi[1] = 0.5;
  x_lo[2] = st.pelvis_z_lo_m;
  x_hi[2] = st.pelvis_z_hi_m;
  x_lo[3] = -st.roll_max_rad;
  x_hi[3] = st.roll_max_rad;
  x_lo[4] = st.pitch_lo_rad;
  x_hi[4] = st.pitch_hi_rad;
  x_lo[5] = -st.yaw_max_rad;
  x_hi[5] = st.yaw_max_rad;
  for (int i = 0; i < 3; ++i) xd_max[i] = st.max_base_speed_mps;
  for (int i = 3; i < 6; ++i) xd_max[i] = st.max_base_rate_radps;
  for (int s = 0; s < 2; ++s) {
    const cassie::LegTable table = cassie::leg_table(static_cast<cassie::LegSide>(s));
    for (int j = 0; j < GM::kJointsPerLeg; ++j) {
      const int i = GM::leg_index(s, j);
      const cassie::BodyParams& b = table.body[table_body<kKind>(j)];
      x_lo[i] = b.limited ? b.range_lo_rad : -0.3;  // heel spring: unlimited in the table
      x_hi[i] = b.limited ? b.range_hi_rad : 0.3;
      xd_max[i] = st.max_passive_rate_radps;
      for (const cassie::ActuatorParams& act : cassie::kLegActuators) {
        // The no-load speed; with the torque–speed envelope it is implied (u = 0 at ω_0), and a
        // bound on top would be a dependent active row there.
        if (act.joint == full_joint<kKind>(j) && !st.torque_speed_envelope) {
          xd_max[i] = cassie::joint_speed_zero_torque_rad_s(act);
        }
      }
      if (full_joint<kKind>(j) == cassie::kHipYaw) {
        x_lo[i] = -st.hip_yaw_max_rad;
        x_hi[i] = st.hip_yaw_max_rad;
      }
    }
  }
  std::vector<double> u_max(nm);
  for (int m = 0; m < nm; ++m) u_max[m] = cassie::joint_torque_limit_Nm(cassie::kLegActuators[m % 5]);

  auto add_node = [&](int nc) {
    NodeVars v;
    v.x = n.add_vars(nv, 0, 0, 0);
    v.xd = n.add_vars(nv, 0, 0, 0);
    v.xdd = n.add_vars(nv, -st.max_acceleration, st.max_acceleration, 0.0, 1.0 / kAccelerationScale);
    v.u = n.add_vars(nm, 0, 0, 0, 1.0 / kTorqueScale);
    v.lambda = n.add_vars(nc, -kInf, kInf, 0.0, 1.0 / kForceScale);
    v.num_lambda = nc;
    for (int i = 0; i < nv; ++i) {
      n.x_lo[v.x + i] = x_lo[i];
      n.x_hi[v.x + i] = x_hi[i];
      n.x0[v.x + i] = x_stand[i];
      n.x_lo[v.xd + i] = -xd_max[i];
      n.x_hi[v.xd + i] = xd_max[i];
    }
    for (int i = 0; i < 3; ++i) n.objective_weight[v.xd + i] = 2.0;
    for (int i = 3; i < 6; ++i) n.objective_weight[v.xd + i] = 2.0 * st.base_rate_weight;
    for (int m = 0; m < nm; ++m) {
      n.x_lo[v.u + m] = -u_max[m];
      n.x_hi[v.u + m] = u_max[m];
      n.objective_weight[v.u + m] = 2.0 * st.torque_weight;
    }
    return v;
  };
  // −B u rows of the equations of motion.
  auto actuation = [&](const NodeVars& v, int dyn_row) {
    std::vector<double> a(static_cast<size_t>(nv * nm), 0.0);
    for (int m = 0; m < nm; ++m) a[static_cast<size_t>(dynamics::cassie_motor_v_index<kKind>(m) * nm + m)] = -1.0;
    n.add_block(std::make_unique<LinearBlock>(range(v.u, nm), range(dyn_row, nv), std::move(a)));
  };
  // Friction pyramid, ZMP and torsion rows of one stance foot (λ rows f..f+4), all ≤ 0.
  const double half_sole = half_sole_length_m();
  auto friction = [&](const NodeVars& v, int foot_row, double mu, const std::string& where, double zmp_scale = 1.0) {
    const int r = n.add_rows(8, -kInf, 0.0, "friction " + where, 1.0 / kForceScale);
    const double arm = zmp_scale * half_sole;
    // columns: fx fy fz Mpitch Myaw
    std::vector<double> a = {1, 0, -mu, 0, 0,  -1, 0, -mu, 0, 0,  0, 1, -mu, 0, 0,  0, -1, -mu, 0, 0,
                             0, 0, -arm, 1, 0,  0, 0, -arm, -1, 0,
                             0, 0, -st.torsion_arm_m, 0, 1,  0, 0, -st.torsion_arm_m, 0, -1};
    n.add_block(std::make_unique<LinearBlock>(range(v.lambda + foot_row, 5), range(r, 8), std::move(a)));
  };
  // The motors' torque–speed envelope |u_m| ≤ τ_stall (1 − |ω_m| / ω_0) (cassie_parameters.hpp,
  // the simulator's motor model), ω_m the motor joint's rate: four linear rows ±u ± (τ_stall/ω_0) ω
  // ≤ τ_stall per motor, so the corner at ω = 0 needs no |·|.
  auto torque_speed = [&](const NodeVars& v, const std::string& where) {
    if (!st.torque_speed_envelope) return;
    const int r = n.add_rows(4 * nm, -kInf, 0.0, "torque-speed " + where, 1.0 / kTorqueScale);
    for (int m = 0; m < nm; ++m) {
      const cassie::ActuatorParams& act = cassie::kLegActuators[m % 5];
      const double stall = cassie::joint_stall_torque_Nm(act), slope = stall / cassie::joint_no_load_speed_rad_s(act);
      const int w = v.xd + dynamics::cassie_motor_v_index<kKind>(m);
      for (int c = 0; c < 4; ++c) {
        n.g_hi[r + 4 * m + c] = stall;
        const double su = c < 2 ? 1.0 : -1.0, sw = c % 2 == 0 ? 1.0 : -1.0;
        n.add_block(std::make_unique<LinearBlock>(std::vector<int>{v.u + m, w}, std::vector<int>{r + 4 * m + c},
                                                  std::vector<double>{su, sw * slope}));
      }
    }
  };
  auto outputs_alpha = [&](int row, int n_out, int alpha, int t_var, int mode, double s) {
    for (int o = 0; o < n_out; ++o) {
      AlphaFunctor f{mode, s, st.kp, st.kd};
      n.add_block(ad(f, cat({{t_var}, range(alpha + o * kBezierCoefficients, kBezierCoefficients)}), {row + o}, 1));
    }
  };
  auto collocation = [&](const NodeVars& a, const NodeVars& b, int t_var, int intervals, const std::string& where) {
    const int r = n.add_rows(2 * nv, 0.0, 0.0, "collocation " + where);
    const double inv_2n = 0.5 / intervals;
    for (int i = 0; i < nv; ++i) {
      n.add_block(ad(CollocationFunctor{inv_2n}, {t_var, a.x + i, b.x + i, a.xd + i, b.xd + i}, {r + i}, 1));
      n.add_block(ad(CollocationFunctor{inv_2n}, {t_var, a.xd + i, b.xd + i, a.xdd + i, b.xdd + i}, {r + nv + i}, 1));
    }
  };

  // The output tube at a node after the first (GaitSettings::output_tube): |y|, |ẏ| bounded.
  auto output_tube = [&](const NodeVars& v, auto functor, int n_out, int alpha, int t_var, double s,
                         const std::string& where, double scale) {
    if (!(st.output_tube > 0.0)) return;
    const int r = n.add_rows(2 * n_out, -scale * st.output_tube, scale * st.output_tube, where);
    for (int o = 0; o < n_out; ++o) {
      n.g_lo[r + n_out + o] = -scale * st.output_rate_tube;
      n.g_hi[r + n_out + o] = scale * st.output_rate_tube;
    }
    n.add_block(ad(functor, cat({range(v.x, nv), range(v.xd, nv)}), range(r, 2 * n_out), 2 * nv));
    outputs_alpha(r, n_out, alpha, t_var, 1, s);
    outputs_alpha(r + n_out, n_out, alpha, t_var, 2, s);
  };

  // The rows every node has in either domain, in this order: the equations of motion with the
  // domain's holonomic constraints (C1; −B u linear), the closed-loop output dynamics
  // ÿ = −K_p y − K_d ẏ against the Bézier outputs (C2) and the stance (left) foot's friction (C3).
  auto node_rows = [&](const NodeVars& v, auto dynamics, auto output_dynamics, int nc, int n_out, int alpha,
                       int t_var, double s, const std::string& dom, const std::string& k_label) {
    const int dyn = n.add_rows(nv + nc, 0.0, 0.0, dom + " dynamics " + k_label, 1.0 / kForceScale);
    for (int c = 0; c < nc; ++c) n.row_scale[static_cast<size_t>(dyn + nv + c)] = 1.0 / kAccelerationScale;
    n.add_block(ad(dynamics, cat({range(v.x, nv), range(v.xd, nv), range(v.xdd, nv), range(v.lambda, nc)}),
                   range(dyn, nv + nc), 2 * nv));
    actuation(v, dyn);
    const int out = n.add_rows(n_out, 0.0, 0.0, dom + " outputs " + k_label);
    n.add_block(ad(output_dynamics, cat({range(v.x, nv), range(v.xd, nv), range(v.xdd, nv)}),
                   range(out, n_out), 2 * nv));
    outputs_alpha(out, n_out, alpha, t_var, 0, s);
    friction(v, 0, st.friction_mu, dom + " " + k_label + " left");
    torque_speed(v, dom + " " + k_label);
  };
  // What ties a node to the domain's start or to the node before it: at k = 0, y = ẏ = 0 exactly
  // (the HZD condition where the domain begins); after it, collocation from node k − 1 and the
  // output tube.
  auto node_links = [&](const std::vector<NodeVars>& nodes, int k, int intervals, auto output_start, int n_out,
                        int alpha, int t_var, const std::string& dom, const std::string& k_label) {
    const NodeVars& v = nodes[static_cast<size_t>(k)];
    if (k == 0) {
      const int ys = n.add_rows(2 * n_out, 0.0, 0.0, dom + " y0");
      n.add_block(ad(output_start, cat({range(v.x, nv), range(v.xd, nv)}), range(ys, 2 * n_out), 2 * nv));
      outputs_alpha(ys, n_out, alpha, t_var, 1, 0.0);
      outputs_alpha(ys + n_out, n_out, alpha, t_var, 2, 0.0);
      return;
    }
    collocation(nodes[static_cast<size_t>(k - 1)], v, t_var, intervals, dom + " " + k_label);
    // The landing (last SS node): GaitSettings::output_tube_landing_scale.
    const bool landing = n_out == kSsOutputs && k == intervals;
    output_tube(v, output_start, n_out, alpha, t_var, static_cast<double>(k) / intervals, dom + " tube " + k_label,
                landing ? st.output_tube_landing_scale : 1.0);
  };

  // One step's variables and every row but its closure (impact, relabelling), in that order:
  // variables first, so that a step's variables are one contiguous block (StepVars).
  auto build_step = [&](StepVars& S) {
    S.first_var = n.num_vars;
    S.first_row = n.num_rows;
    for (int k = 0; k <= st.ds_intervals; ++k) {
      NodeVars v = add_node(nc_ds);
      n.x_lo[v.lambda + 2] = n.x_lo[v.lambda + 7] = 0.0;
      n.x0[v.lambda + 2] = n.x0[v.lambda + 7] = 0.5 * weight_N;
      S.ds_nodes.push_back(v);
    }
    for (int k = 0; k <= st.ss_intervals; ++k) {
      NodeVars v = add_node(nc_ss);
      n.x_lo[v.lambda + 2] = 0.0;
      // Stance (left) toe unpowered in SS (gait-design-facts: seed authors' bound): the flat foot
      // takes the ankle moment, and 9 motors for 9 outputs make the output controller square.
      n.x_lo[v.u + kStanceToeMotor] = n.x_hi[v.u + kStanceToeMotor] = 0.0;
      n.x0[v.lambda + 2] = weight_N;
      if (st.swing_spring_max_accel_radps2 > 0.0) {
        for (int j = 0; j < GM::kJointsPerLeg; ++j) {
          const int joint = full_joint<kKind>(j);
          if (joint != cassie::kShin && joint != cassie::kHeelSpring) continue;
          const int i = GM::leg_index(1, j);
          n.x_lo[v.xdd + i] = -st.swing_spring_max_accel_radps2;
          n.x_hi[v.xdd + i] = st.swing_spring_max_accel_radps2;
        }
      }
      S.ss_nodes.push_back(v);
    }
    // Each domain's static guess, its springs deflected under the domain's load: one solve per
    // domain (every node starts at the same pose), copied to its nodes.
    auto static_start = [&](const std::vector<NodeVars>& nodes, auto domain) {
      const NodeVars& first = nodes.front();
      std::vector<double> deflection;
      static_guess<kKind, decltype(domain)::value>(gm_, x_stand, &n.x0[static_cast<size_t>(first.u)],
                                                   &n.x0[static_cast<size_t>(first.lambda)], &deflection);
      const std::vector<int> springs = spring_coordinates<kKind>();
      for (const NodeVars& v : nodes) {
        if (&v != &first) {
          std::copy_n(n.x0.begin() + first.u, nm, n.x0.begin() + v.u);
          std::copy_n(n.x0.begin() + first.lambda, first.num_lambda, n.x0.begin() + v.lambda);
        }
        for (size_t i = 0; i < springs.size(); ++i) n.x0[static_cast<size_t>(v.x + springs[i])] += deflection[i];
      }
    };
    static_start(S.ds_nodes, std::integral_constant<CassieDomain, CassieDomain::kDoubleSupport>{});
    static_start(S.ss_nodes, std::integral_constant<CassieDomain, CassieDomain::kSingleSupportLeft>{});
    n.x_lo[S.ds_nodes[0].x + 0] = n.x_hi[S.ds_nodes[0].x + 0] = 0.0;  // gauge: base x = 0 at DS start
    // Bounds are said once. SS starts where DS ends (the lift rows: x and ẋ equal), so its first
    // node's x, ẋ bounds would repeat the DS end's, a dependent pair whenever one is active
    // (measured: the pelvis pitch, `gait-opt --rank --ds 2 --ss 2 --vx 0.1`). Likewise the first
    // DS node's pose is the last SS node's relabelled (close_step): where the relabelling maps a
    // coordinate's bounds onto themselves they are left to the last node (measured: the pelvis pitch
    // at v_x 0.6). Base x (the gauge) and y (shifted by the lateral advance) keep theirs, as does a
    // coordinate the relabelling skips.
    for (int i = 0; i < nv; ++i) {
      n.x_lo[S.ss_nodes[0].x + i] = n.x_lo[S.ss_nodes[0].xd + i] = -kInf;
      n.x_hi[S.ss_nodes[0].x + i] = n.x_hi[S.ss_nodes[0].xd + i] = kInf;
    }
    {
      const Relabel<kKind> P;
      for (int i = 2; i < nv; ++i) {
        const int j = P.source[i];
        const double lo = P.sign[i] > 0.0 ? x_lo[j] : -x_hi[j], hi = P.sign[i] > 0.0 ? x_hi[j] : -x_lo[j];
        if (i == kRelabelSkipped || lo != x_lo[i] || hi != x_hi[i]) continue;
        n.x_lo[S.ds_nodes[0].x + i] = -kInf;
        n.x_hi[S.ds_nodes[0].x + i] = kInf;
      }
    }

    S.alpha_ds = n.add_vars(kDsOutputs * kBezierCoefficients, -kInf, kInf, 0.0);
    S.alpha_ss = n.add_vars(kSsOutputs * kBezierCoefficients, -kInf, kInf, 0.0);
    // T_ds starts a quarter into its range. From the standing guess the full model has two optima
    // with T_ds at either bound (cost 24.87 at 0.03 s; 29.63 at 0.08 s, whose table fails gait-check
    // between nodes), and the initial T_ds picks the basin (measured, `gait-opt --model full`:
    // 0.035–0.05 s → 24.87, 0.06–0.07 s → 29.63; from the midpoint, 0.055 s, rounding decided).
    S.t_ds = n.add_vars(1, st.ds_duration_lo_s, st.ds_duration_hi_s,
                        st.ds_duration_lo_s + 0.25 * (st.ds_duration_hi_s - st.ds_duration_lo_s));
    S.t_ss = n.add_vars(1, st.ss_duration_s, st.ss_duration_s, st.ss_duration_s);
    S.impulse = n.add_vars(nc_ds, -kInf, kInf, 0.0, 1.0 / kImpulseScale);
    n.x_lo[S.impulse + 2] = n.x_lo[S.impulse + 7] = 0.0;

    // Constant Bézier guesses: the outputs at the standing pose.
    {
      std::vector<double> zero(nv, 0.0);
      double y[kSsOutputs], yd[kSsOutputs], ydd[kSsOutputs];
      gait_outputs<double, kKind, false>(gm_, x_stand.data(), zero.data(), zero.data(), y, yd, ydd);
      for (int o = 0; o < kDsOutputs; ++o)
        for (int c = 0; c < kBezierCoefficients; ++c) n.x0[S.alpha_ds + o * kBezierCoefficients + c] = y[o];
      gait_outputs<double, kKind, true>(gm_, x_stand.data(), zero.data(), zero.data(), y, yd, ydd);
      for (int o = 0; o < kSsOutputs; ++o)
        for (int c = 0; c < kBezierCoefficients; ++c) n.x0[S.alpha_ss + o * kBezierCoefficients + c] = y[o];
    }

    S.num_vars = n.num_vars - S.first_var;
    // Double support.
    for (int k = 0; k <= st.ds_intervals; ++k) {
      const NodeVars& v = S.ds_nodes[k];
      const double s = static_cast<double>(k) / st.ds_intervals;
      const std::string k_label = "k" + std::to_string(k);
      node_rows(v, DynamicsFunctor<kKind, CassieDomain::kDoubleSupport>{&gm_},
                OutputDynamicsFunctor<kKind, false>{&gm_, st.kp, st.kd}, nc_ds, kDsOutputs, S.alpha_ds, S.t_ds, s, "ds",
                k_label);
      n.x_lo[v.lambda + 7] = std::max(n.x_lo[v.lambda + 7], st.lift_unload_N * (1.0 - s));
      if (k < st.ds_intervals) {
        friction(v, 5, st.lift_friction_mu, "ds " + k_label + " right", st.lift_zmp_scale);
      } else {
        // Lift (DS end): the trailing (right) sole's whole wrench is zero, not only its f_z, and it
        // has no friction rows. With f_z = 0 its friction, ZMP and torsion rows would say the same
        // (|f_x| ≤ μ·0, ...), but as four pairs of opposite active inequalities with dependent
        // gradients: LICQ failed at every optimum (`gait-opt --rank`), and IPOPT's last iterations
        // crawled on the multipliers' freedom. The left sole starts with the whole weight.
        for (int c = 5; c < 10; ++c) n.x_lo[v.lambda + c] = n.x_hi[v.lambda + c] = n.x0[v.lambda + c] = 0.0;
        n.x0[v.lambda + 2] = weight_N;
      }
      if (k == 0) {
        const int r = n.add_rows(DoubleSupportStartFunctor<kKind>::kM, 0.0, 0.0, "ds start");
        // Lateral foot placement (the two-step orbit): the opening step (its lateral command v_y > 0
        // points from the trailing to the leading foot) lands its foot the lateral step offset
        // D = v_y (T_A + T_B) wider than the closing step, w_A = w_B + D (periodicity implies it: each
        // foot moves D per pair). With one band [lo, hi] on both widths, D ≤ hi − lo = 0.12 m, i.e.
        // |v_y| ≤ 0.14 m/s: at v_y 0.2 both widths sat on their bounds (0.30, 0.18; `gait-opt
        // --model simple --vy 0.2`) and the pelvis swayed instead. So the closing step keeps the
        // band, and the opening step's upper bound moves out by the largest offset the durations
        // allow, 2 v_y (T_ss + T_ds,hi); its own rows are then never active (a second active band
        // would be the closing one's, shifted: a dependent row).
        n.g_lo[r + DoubleSupportStartFunctor<kKind>::kM - 1] = st.step_width_lo_m;
        n.g_hi[r + DoubleSupportStartFunctor<kKind>::kM - 1] =
            st.step_width_hi_m + 2.0 * std::max(0.0, S.vy_mps) * (st.ss_duration_s + st.ds_duration_hi_s);
        n.add_block(ad(DoubleSupportStartFunctor<kKind>{&gm_}, cat({range(v.x, nv), range(v.xd, nv)}),
                       range(r, DoubleSupportStartFunctor<kKind>::kM), 2 * nv));
      }
      node_links(S.ds_nodes, k, st.ds_intervals, OutputStartFunctor<kKind, false>{&gm_}, kDsOutputs, S.alpha_ds, S.t_ds, "ds",
                 k_label);
    }
    // Lift: identity map, DS end = SS start.
    for (int part = 0; part < 2; ++part) {
      const int r = n.add_rows(nv, 0.0, 0.0, "lift");
      std::vector<double> a(static_cast<size_t>(nv * 2 * nv), 0.0);
      for (int i = 0; i < nv; ++i) {
        a[static_cast<size_t>(i * 2 * nv + i)] = -1.0;
        a[static_cast<size_t>(i * 2 * nv + nv + i)] = 1.0;
      }
      const int from = part == 0 ? S.ds_nodes.back().x : S.ds_nodes.back().xd;
      const int to = part == 0 ? S.ss_nodes.front().x : S.ss_nodes.front().xd;
      n.add_block(std::make_unique<LinearBlock>(cat({range(from, nv), range(to, nv)}), range(r, nv), std::move(a)));
    }
    // Single support (left stance).
    for (int k = 0; k <= st.ss_intervals; ++k) {
      const NodeVars& v = S.ss_nodes[k];
      const double s = static_cast<double>(k) / st.ss_intervals;
      const std::string k_label = "k" + std::to_string(k);
      node_rows(v, DynamicsFunctor<kKind, CassieDomain::kSingleSupportLeft>{&gm_},
                OutputDynamicsFunctor<kKind, true>{&gm_, st.kp, st.kd}, nc_ss, kSsOutputs, S.alpha_ss, S.t_ss, s, "ss",
                k_label);
      const int sw = n.add_rows(3, 0.0, st.max_swing_height_m - st.swing_height_node_margin_m, "swing " + k_label);
      n.g_lo[sw + 1] = -st.swing_yaw_max_rad;
      n.g_hi[sw + 1] = st.swing_yaw_max_rad;
      n.g_lo[sw + 2] = -std::sin(st.swing_pitch_max_rad);
      n.g_hi[sw + 2] = std::sin(st.swing_pitch_max_rad);
      const int N = st.ss_intervals;
      if (2 * k == N) n.g_lo[sw] = st.min_clearance_mid_m;
      // Quarter and three-quarter phases: the nearest nodes (N = 10: nodes 3 and 8 — N/4 = 2.5 is
      // not a node, and an exact test would silently drop the bound; found by gait-check).
      if (k == (N + 2) / 4 || k == (3 * N + 2) / 4) n.g_lo[sw] = st.min_clearance_quarter_m;
      // At the last node the sole lands: its height is 0 through the next DS's start row (relabelled),
      // and the bound z ≥ 0 active on top of it would be a dependent row. (At the first node it is
      // not: the DS before holds the sole on the ground only up to the collocation's drift, and
      // without the bound the optimum let it sink, cost 12.2391 instead of 12.2464.)
      if (k == N) n.g_lo[sw] = -kInf;
      n.add_block(ad(SwingFootFunctor<kKind>{&gm_}, range(v.x, nv), range(sw, 3), nv));
      if (k == N && st.touchdown_bounds) {
        // Soft touchdown (GaitSettings::touchdown_bounds): the sole's velocity at the last node and
        // its mean height rate over the last interval (h = T_ss / N, T_ss fixed).
        const double vxy = st.touchdown_vxy_max_mps - st.touchdown_node_margin_mps;
        const int tv = n.add_rows(3, -vxy, vxy, "touchdown velocity");
        n.g_lo[tv + 2] = st.touchdown_vz_lo_mps + st.touchdown_node_margin_mps;
        n.g_hi[tv + 2] = st.touchdown_vz_hi_mps - st.touchdown_node_margin_mps;
        n.add_block(ad(SwingFootVelocityFunctor<kKind>{&gm_}, cat({range(v.x, nv), range(v.xd, nv)}), range(tv, 3),
                       2 * nv));
        const int tr = n.add_rows(1, st.touchdown_mean_rate_lo_mps, st.touchdown_mean_rate_hi_mps, "touchdown mean rate");
        n.add_block(ad(SwingFootMeanRateFunctor<kKind>{&gm_, N / st.ss_duration_s},
                       cat({range(S.ss_nodes[static_cast<size_t>(k - 1)].x, nv), range(v.x, nv)}), {tr}, 2 * nv));
      }
      node_links(S.ss_nodes, k, st.ss_intervals, OutputStartFunctor<kKind, true>{&gm_}, kSsOutputs, S.alpha_ss, S.t_ss, "ss",
                 k_label);
    }
    if (st.impact_friction) {
      // The impact impulse (per sole: x, y, z, pitch, yaw, in the SS frame: left the stance sole,
      // right the landing one) inside the same friction pyramid, ZMP and torsion bounds as a contact
      // force (GaitSettings::impact_friction).
      NodeVars impulse{};
      impulse.lambda = S.impulse;
      friction(impulse, 0, st.friction_mu, "impact left");
      friction(impulse, 5, st.friction_mu, "impact right");
    }
    S.num_rows = n.num_rows - S.first_row;
  };
  // The closure of step e into step b (b = e for the one-step orbit): the impact of e's right sole,
  // then the relabelling with e's frame advance, x_b0 = P (x_e,end − [v_x T_e, v_y,e T_e, 0 …]):
  // base x advances v_x T_e (the gauge x_b0 = 0 stays), base y advances e's own lateral command
  // (P negates it: b0_y = −e_end,y + v_y,e T_e); v_x = v_y = 0 steps in place.
  auto close_step = [&](StepVars& E, const StepVars& B, const std::string& label) {
    const NodeVars& e = E.ss_nodes.back();
    const NodeVars& b = B.ds_nodes.front();
    const int r = n.add_rows(nv, 0.0, 0.0, "impact" + label, 1.0 / kImpulseScale);
    E.close_first_row = r;
    n.add_block(ad(ImpactFunctor<kKind>{&gm_, Relabel<kKind>()},
                   cat({range(e.x, nv), range(e.xd, nv), range(b.xd, nv), range(E.impulse, nc_ds)}), range(r, nv),
                   nv));
    // One row per coordinate of b's first node, but for the simple model not the right tarsus's. Its
    // loop closure Γ_s = θ_k + θ_t − c is linear in q, so the trapezoidal collocation with Γ̈_s = 0
    // keeps each leg's Γ_s exactly constant along a step: the left loop row at DS start sets
    // Γ_L = 0, and the relabelling of the knees and tarsi says Γ_R = Γ_L twice (left of b from right
    // of e, right of b from left of e), one dependent row (`gait-opt --rank`). Without the right
    // tarsus's row, Γ_R of b is the Γ_L of the step after it, 0, and the tarsus follows.
    const Relabel<kKind> P;
    constexpr int skipped = kRelabelSkipped, n_rows = kRelabelRows;
    static_assert(skipped < 0 || skipped > 1, "rows 0 and 1 (base x, y: the frame advance) are never skipped");
    const int rr = n.add_rows(n_rows, 0.0, 0.0, "relabel" + label);
    const int cols = 2 * nv + 2;
    std::vector<double> a(static_cast<size_t>(n_rows * cols), 0.0);
    for (int i = 0, row = 0; i < nv; ++i) {
      if (i == skipped) continue;
      a[static_cast<size_t>(row * cols + i)] = 1.0;
      a[static_cast<size_t>(row * cols + nv + P.source[i])] = -P.sign[i];
      ++row;
    }
    a[static_cast<size_t>(2 * nv)] = st.vx_mps;  // row 0 (base x), columns T_ds, T_ss of e
    a[static_cast<size_t>(2 * nv + 1)] = st.vx_mps;
    a[static_cast<size_t>(cols + 2 * nv)] = -E.vy_mps;  // row 1 (base y); zero (no entry) at v_y = 0
    a[static_cast<size_t>(cols + 2 * nv + 1)] = -E.vy_mps;
    n.add_block(std::make_unique<LinearBlock>(cat({range(b.x, nv), range(e.x, nv), {E.t_ds, E.t_ss}}),
                                              range(rr, n_rows), std::move(a)));
    E.close_num_rows = n.num_rows - E.close_first_row;
  };

  steps.assign(st.vy_mps != 0.0 ? 2 : 1, StepVars{});
  for (size_t i = 0; i < steps.size(); ++i) {
    steps[i].vy_mps = i == 0 ? st.vy_mps : -st.vy_mps;
    build_step(steps[i]);
  }
  if (steps.size() == 1) {
    close_step(steps[0], steps[0], "");
  } else {
    close_step(steps[0], steps[1], " A->B");
    close_step(steps[1], steps[0], " B->A");
    // The pair's lateral gauge (header comment): y_A0 − y_B0 = 0.
    const int g = n.add_rows(1, 0.0, 0.0, "pair gauge");
    n.add_block(std::make_unique<LinearBlock>(
        std::vector<int>{steps[0].ds_nodes.front().x + 1, steps[1].ds_nodes.front().x + 1}, std::vector<int>{g},
        std::vector<double>{1.0, -1.0}));
  }
  n.finalize();
}

template <CassieModelKind kKind>
void GaitProblem<kKind>::extract(const std::vector<double>& z, GaitSolution& out, int step) const {
  constexpr int nv = kNv;
  const StepVars& S = steps[static_cast<size_t>(step)];
  out.model = kKind == CassieModelKind::kFull ? "full" : "simple";
  out.settings = settings_;
  out.settings.vy_mps = S.vy_mps;  // step B is step A of the command −v_y
  out.vx_mps = settings_.vx_mps;
  out.vy_mps = S.vy_mps;
  out.nv = nv;
  out.ds_nodes = static_cast<int>(S.ds_nodes.size());
  out.ss_nodes = static_cast<int>(S.ss_nodes.size());
  out.ds_duration_s = z[static_cast<size_t>(S.t_ds)];
  out.ss_duration_s = z[static_cast<size_t>(S.t_ss)];
  out.alpha_ds.assign(z.begin() + S.alpha_ds, z.begin() + S.alpha_ds + kDsOutputs * kBezierCoefficients);
  out.alpha_ss.assign(z.begin() + S.alpha_ss, z.begin() + S.alpha_ss + kSsOutputs * kBezierCoefficients);
  out.impact_impulse.assign(z.begin() + S.impulse, z.begin() + S.impulse + 12);
  out.x.clear();
  out.xd.clear();
  out.u.clear();
  out.grf.clear();
  out.com.clear();
  out.springs.clear();
  out.z.assign(z.begin() + S.first_var, z.begin() + S.first_var + S.num_vars);
  auto node = [&](const NodeVars& v, bool ds) {
    for (int i = 0; i < nv; ++i) out.x.push_back(z[static_cast<size_t>(v.x + i)]);
    for (int i = 0; i < nv; ++i) out.xd.push_back(z[static_cast<size_t>(v.xd + i)]);
    for (int m = 0; m < 10; ++m) out.u.push_back(z[static_cast<size_t>(v.u + m)]);
    for (int i = 0; i < 3; ++i) out.grf.push_back(z[static_cast<size_t>(v.lambda + i)]);
    for (int i = 0; i < 3; ++i) out.grf.push_back(ds ? z[static_cast<size_t>(v.lambda + 5 + i)] : 0.0);
    Eigen::Matrix<double, GM::kNq, 1> q;
    nlp_to_model<double, GM::kNq, nv>(&z[static_cast<size_t>(v.x)], nullptr, nullptr, q, nullptr, nullptr);
    dynamics::TreeKinematics<double, GM::kBodies> kin;
    dynamics::compute_poses(gm_.model, q, kin);
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    double m = 0;
    for (int b = 0; b < gm_.model.num_bodies; ++b) {
      const auto& in = gm_.model.bodies[static_cast<size_t>(b)].inertia;
      c += in.mass_kg * kin.p_WB[static_cast<size_t>(b)] + kin.R_WB[static_cast<size_t>(b)] * in.h;
      m += in.mass_kg;
    }
    c /= m;
    for (int i = 0; i < 3; ++i) out.com.push_back(c(i));
    for (int s = 0; s < 2; ++s) {
      if constexpr (kKind == CassieModelKind::kFull) {
        out.springs.push_back(z[static_cast<size_t>(v.x + GM::leg_index(s, cassie::kShin))]);
        out.springs.push_back(z[static_cast<size_t>(v.x + GM::leg_index(s, cassie::kHeelSpring))]);
      } else {
        out.springs.push_back(0.0);
        out.springs.push_back(0.0);
      }
    }
  };
  for (const NodeVars& v : S.ds_nodes) node(v, true);
  for (const NodeVars& v : S.ss_nodes) node(v, false);
  {
    double f[DoubleSupportStartFunctor<kKind>::kM];
    std::vector<double> xxd(out.x.begin(), out.x.begin() + nv);
    xxd.insert(xxd.end(), out.xd.begin(), out.xd.begin() + nv);
    DoubleSupportStartFunctor<kKind>{&gm_}(xxd.data(), f);
    out.step_width_m = f[DoubleSupportStartFunctor<kKind>::kM - 1];
  }
}

// Same model and size: the solution's step variables as they are. A simple-model solution seeding the full
// model: both NLPs lay out their variables in the same order (per node x, ẋ, ẍ, u, λ; then α_ds,
// α_ss, T_ds, T_ss, impulse) and their domains have the same constraint rows, so everything maps one
// to one except the coordinates, where the simple model's joints go to their full-model joints
// (cassie::kSimpleToFull) and the springs (shin, heel) start undeflected. The loop multipliers mean
// different rods (Γ_s vs Γ_f) but have the same size and sign.
template <CassieModelKind kKind>
void GaitProblem<kKind>::warm_start(const GaitSolution& s, int step) {
  const StepVars& S = steps[static_cast<size_t>(step)];
  if (s.z.size() == static_cast<size_t>(S.num_vars) && s.nv == kNv) {
    std::copy(s.z.begin(), s.z.end(), nlp_.x0.begin() + S.first_var);
    return;
  }
  if constexpr (kKind == CassieModelKind::kFull) {
    constexpr int nvs = CassieModelTraits<CassieModelKind::kSimple>::kNv;
    constexpr int js = CassieModelTraits<CassieModelKind::kSimple>::kJointsPerLeg;
    if (s.model != "simple" || s.nv != nvs || s.ds_nodes != static_cast<int>(S.ds_nodes.size()) ||
        s.ss_nodes != static_cast<int>(S.ss_nodes.size())) {
      return;
    }
    size_t src = 0;
    auto node = [&](const NodeVars& v) {
      for (int layer = 0; layer < 3; ++layer) {
        const int dst = v.x + layer * kNv;
        for (int i = 0; i < kNv; ++i) nlp_.x0[static_cast<size_t>(dst + i)] = 0.0;
        for (int i = 0; i < 6; ++i) nlp_.x0[static_cast<size_t>(dst + i)] = s.z[src + static_cast<size_t>(i)];
        for (int side = 0; side < 2; ++side) {
          for (int j = 0; j < js; ++j) {
            nlp_.x0[static_cast<size_t>(dst + GM::leg_index(side, cassie::kSimpleToFull[j]))] =
                s.z[src + static_cast<size_t>(6 + side * js + j)];
          }
        }
        src += nvs;
      }
      for (int i = 0; i < dynamics::kCassieNumMotors + v.num_lambda; ++i) {
        nlp_.x0[static_cast<size_t>(v.u + i)] = s.z[src++];
      }
    };
    for (const NodeVars& v : S.ds_nodes) node(v);
    for (const NodeVars& v : S.ss_nodes) node(v);
    const size_t end = static_cast<size_t>(S.first_var + S.num_vars);
    for (size_t i = static_cast<size_t>(S.alpha_ds); i < end; ++i) nlp_.x0[i] = s.z[src++];
  }
}

template <CassieModelKind kKind>
void GaitProblem<kKind>::extract_multipliers(const SolveResult& r, GaitSolution& out, int step) const {
  const StepVars& S = steps[static_cast<size_t>(step)];
  if (r.bound_lo_mult.size() != static_cast<size_t>(nlp_.num_vars) ||
      r.row_mult.size() != static_cast<size_t>(nlp_.num_rows)) {
    return;
  }
  auto slice = [](const std::vector<double>& v, int first, int count) {
    return std::vector<double>(v.begin() + first, v.begin() + first + count);
  };
  out.bound_lo_mult = slice(r.bound_lo_mult, S.first_var, S.num_vars);
  out.bound_hi_mult = slice(r.bound_hi_mult, S.first_var, S.num_vars);
  out.row_mult = slice(r.row_mult, S.first_row, S.num_rows);
  out.close_row_mult = slice(r.row_mult, S.close_first_row, S.close_num_rows);
}

// A step's variables and rows depend on the model and grid only (the speeds enter bounds and
// coefficients), and so do a closure's; the pair's one extra row is its gauge.
template <CassieModelKind kKind>
bool GaitProblem<kKind>::warm_start_multipliers(const std::vector<const GaitSolution*>& warm, SolveResult& out) const {
  if (warm.size() < steps.size()) return false;
  for (size_t i = 0; i < steps.size(); ++i) {
    const GaitSolution* s = warm[i];
    const StepVars& S = steps[i];
    if (s == nullptr || s->nv != kNv || s->bound_lo_mult.size() != static_cast<size_t>(S.num_vars) ||
        s->bound_hi_mult.size() != static_cast<size_t>(S.num_vars) ||
        s->row_mult.size() != static_cast<size_t>(S.num_rows) ||
        s->close_row_mult.size() != static_cast<size_t>(S.close_num_rows)) {
      return false;
    }
  }
  out.bound_lo_mult.assign(static_cast<size_t>(nlp_.num_vars), 0.0);
  out.bound_hi_mult.assign(static_cast<size_t>(nlp_.num_vars), 0.0);
  out.row_mult.assign(static_cast<size_t>(nlp_.num_rows), 0.0);
  for (size_t i = 0; i < steps.size(); ++i) {
    const GaitSolution& s = *warm[i];
    const StepVars& S = steps[i];
    std::copy(s.bound_lo_mult.begin(), s.bound_lo_mult.end(), out.bound_lo_mult.begin() + S.first_var);
    std::copy(s.bound_hi_mult.begin(), s.bound_hi_mult.end(), out.bound_hi_mult.begin() + S.first_var);
    std::copy(s.row_mult.begin(), s.row_mult.end(), out.row_mult.begin() + S.first_row);
    std::copy(s.close_row_mult.begin(), s.close_row_mult.end(), out.row_mult.begin() + S.close_first_row);
  }
  out.z = nlp_.x0;
  return true;
}

}  // namespace gaits::opt
