// The NLP's equations of motion against MuJoCo's inverse dynamics of the generated SIMULATION
// model (host_sim/model/cassie_mjcf.hpp: 32 DOF, the achilles and plantar rods as bodies closed by
// `connect` equalities, every joint's damping, the leaf springs), at the stored nodes of the baked
// full-model gaits (issue 19, deliverable 3).
//
// A table stores each node's x, ẋ and torques u, not ẍ and the constraint forces λ; given u, the
// NLP's own equations of motion (the firmware's model, the leaf springs and the parameter table's
// damping, cassie::reduced_joint_damping_Nms_per_rad, with the domain's holonomic rows) determine
// them uniquely (the constrained forward dynamics), and they are the NLP's up to its
// constraint violation (1e-8).
//
// The NLP's coordinates are the reduced model's 22 (full model). Each reduced configuration q is
// mapped onto the simulation model's configuration Φ(q): the reduced joints as they are, the
// achilles rod's ball turned (shortest arc from where it is) until the rod points at its anchor on
// the heel spring, and the foot crank and plantar rod turned until the plantar rod's end meets its
// anchor on the foot (Newton on the crank angle) — both with MuJoCo's own kinematics and the
// compiled equality anchors. Along the node's motion x(t) = x + t ẋ + ½ t² ẍ, MuJoCo's qvel and qacc
// are the central differences of Φ(q(t)) (mj_differentiatePos: the ball joints' body-frame rates),
// and mj_inverse with the constraints off gives the generalized force the simulation model needs,
// f = M qacc + c − passive (springs and damping of all 32 joints, the crank's included). Its
// projection on the reduced coordinates, Gᵀ f with G = ∂Φ/∂q (the virtual work of each reduced
// velocity; the plantar loop's force does none because Φ keeps it closed), is what the reduced
// model's B u + J_cᵀ λ must supply (the achilles rod's force is the Γ_f row's λ: Φ's rod points at
// the anchor, so only its length, i.e. Γ_f, is not held). The residual Gᵀ f − B u − J_cᵀ λ per
// joint is the NLP's dynamics error on the simulator's model: the damping and the lumping of the
// rods and the crank into their parents (reduced_model_tree.hpp).
#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "algorithms/dynamics/cassie_constraints.hpp"
#include "algorithms/dynamics/cassie_dynamics.hpp"
#include "algorithms/dynamics/cassie_models.hpp"
#include "algorithms/dynamics/inverse_dynamics.hpp"
#include "algorithms/dynamics/mass_matrix.hpp"
#include "algorithms/dynamics/tree_kinematics.hpp"
#include "gaits/gait_library.hpp"
#include "gaits/gait_tables.hpp"
#include "host_sim/gait_check/gait_checker.hpp"
#include "host_sim/model/cassie_mjcf.hpp"

#include "CppUTest/TestHarness.h"
#include "CppUTest/MemoryLeakWarningPlugin.h"

namespace {

using dynamics::CassieDomain;
using dynamics::CassieModelKind;
using Traits = dynamics::CassieModelTraits<CassieModelKind::kFull>;
constexpr int kNv = Traits::kNv, kNq = Traits::kNq, kB = Traits::kBodies;
using VecQ = Eigen::Matrix<double, kNq, 1>;
using VecV = Eigen::Matrix<double, kNv, 1>;

// The simulation model and the map Φ from reduced to simulation configurations.
class SimModel {
 public:
  SimModel() {
    char error[1000] = "";
    MemoryLeakWarningPlugin::saveAndDisableNewDeleteOverloads();
    m_ = host_sim::load_mjcf_string(host_sim::cassie_simulation_mjcf(), error, sizeof error);
    if (m_ != nullptr) d_ = mj_makeData(m_);
    MemoryLeakWarningPlugin::restoreNewDeleteOverloads();
    if (m_ == nullptr) return;
    m_->opt.disableflags |= mjDSBL_CONSTRAINT;  // inverse dynamics without the loops' and contacts' forces
    for (int s = 0; s < 2; ++s) {
      const std::string pre = s == 0 ? "left-" : "right-";
      Leg& l = leg_[s];
      l.qpos = m_->jnt_qposadr[mj_name2id(m_, mjOBJ_JOINT, (pre + "hip-roll").c_str())];
      l.rod = mj_name2id(m_, mjOBJ_BODY, (pre + "achilles-rod").c_str());
      l.heel = mj_name2id(m_, mjOBJ_BODY, (pre + "heel-spring").c_str());
      l.plantar = mj_name2id(m_, mjOBJ_BODY, (pre + "plantar-rod").c_str());
      l.foot = mj_name2id(m_, mjOBJ_BODY, (pre + "foot").c_str());
      l.crank_joint = mj_name2id(m_, mjOBJ_JOINT, (pre + "foot-crank").c_str());
      const int eq_a = mj_name2id(m_, mjOBJ_EQUALITY, (pre + "achilles-rod-eq").c_str());
      const int eq_p = mj_name2id(m_, mjOBJ_EQUALITY, (pre + "plantar-rod-eq").c_str());
      for (int i = 0; i < 3; ++i) {
        l.heel_anchor[i] = m_->eq_data[eq_a * mjNEQDATA + 3 + i];
        l.foot_anchor[i] = m_->eq_data[eq_p * mjNEQDATA + 3 + i];
      }
      l.plantar_length = m_->eq_data[eq_p * mjNEQDATA + 0];
      ok_ = ok_ && l.rod >= 0 && l.heel >= 0 && l.plantar >= 0 && l.foot >= 0 && l.crank_joint >= 0 && eq_a >= 0 &&
            eq_p >= 0;
    }
  }
  ~SimModel() {
    if (d_ != nullptr) mj_deleteData(d_);
    if (m_ != nullptr) mj_deleteModel(m_);
  }
  bool ok() const { return ok_ && m_ != nullptr; }
  // qpos address of a side's foot-crank joint.
  int crank_qpos(int side) const { return m_->jnt_qposadr[leg_[side].crank_joint]; }
  int nq() const { return m_->nq; }
  int nv() const { return m_->nv; }

  // Φ(q) into qpos (which holds the previous map's result, or anything on the first call: the
  // rods start where they are).
  void map(const VecQ& q, std::vector<double>& qpos) {
    if (qpos.size() != static_cast<size_t>(m_->nq)) {
      qpos.assign(m_->qpos0, m_->qpos0 + m_->nq);
    }
    for (int i = 0; i < 7; ++i) qpos[static_cast<size_t>(i)] = q(i);
    for (int s = 0; s < 2; ++s) {
      const int a = leg_[s].qpos, b = 7 + s * 8;  // sim qpos of the leg; reduced q of the leg
      const int to[8] = {a + 0, a + 1, a + 2, a + 7, a + 8, a + 9, a + 10, a + 13};
      for (int j = 0; j < 8; ++j) qpos[static_cast<size_t>(to[j])] = q(b + j);
    }
    for (int it = 0; it < 30; ++it) {
      for (int i = 0; i < m_->nq; ++i) d_->qpos[i] = qpos[static_cast<size_t>(i)];
      mj_kinematics(m_, d_);
      double worst = 0.0;
      for (int s = 0; s < 2; ++s) worst = std::fmax(worst, close_loops(leg_[s], qpos));
      if (worst < 1e-14) break;
    }
  }

  // f = M qacc + c − passive (constraints off) at (qpos, qvel, qacc).
  void inverse(const std::vector<double>& qpos, const std::vector<double>& qvel, const std::vector<double>& qacc,
               std::vector<double>& f) {
    for (int i = 0; i < m_->nq; ++i) d_->qpos[i] = qpos[static_cast<size_t>(i)];
    for (int i = 0; i < m_->nv; ++i) {
      d_->qvel[i] = qvel[static_cast<size_t>(i)];
      d_->qacc[i] = qacc[static_cast<size_t>(i)];
    }
    mj_inverse(m_, d_);
    f.assign(d_->qfrc_inverse, d_->qfrc_inverse + m_->nv);
  }

  // (qpos2 − qpos1) / dt in velocity coordinates.
  void difference(const std::vector<double>& qpos1, const std::vector<double>& qpos2, double dt,
                  std::vector<double>& qvel) const {
    qvel.assign(static_cast<size_t>(m_->nv), 0.0);
    mj_differentiatePos(m_, qvel.data(), dt, qpos1.data(), qpos2.data());
  }

 private:
  struct Leg {
    int qpos = 0, rod = -1, heel = -1, plantar = -1, foot = -1, crank_joint = -1;
    double heel_anchor[3] = {}, foot_anchor[3] = {};
    double plantar_length = 0.0;
  };
  static void mat_vec(const double* R, const double* v, double* out) {  // out = R v (R row-major 3×3)
    for (int i = 0; i < 3; ++i) out[i] = R[3 * i] * v[0] + R[3 * i + 1] * v[1] + R[3 * i + 2] * v[2];
  }
  static void mat_t_vec(const double* R, const double* v, double* out) {  // out = Rᵀ v
    for (int i = 0; i < 3; ++i) out[i] = R[i] * v[0] + R[3 + i] * v[1] + R[6 + i] * v[2];
  }
  // World position of a point given in body b's frame (from the last mj_kinematics).
  void point(int b, const double* r, double* out) const {
    mat_vec(d_->xmat + 9 * b, r, out);
    for (int i = 0; i < 3; ++i) out[i] += d_->xpos[3 * b + i];
  }
  // One correction of both loops of a leg from the current kinematics; returns the largest error.
  double close_loops(const Leg& l, std::vector<double>& qpos) const {
    // Achilles rod: its x axis (rod frame) onto the direction of the heel-spring anchor.
    double p[3], dw[3], dl[3];
    point(l.heel, l.heel_anchor, p);
    for (int i = 0; i < 3; ++i) dw[i] = p[i] - d_->xpos[3 * l.rod + i];
    mat_t_vec(d_->xmat + 9 * l.rod, dw, dl);
    const double n = std::sqrt(dl[0] * dl[0] + dl[1] * dl[1] + dl[2] * dl[2]);
    for (double& c : dl) c /= n;
    // Shortest arc e_x → dl: (1 + dl_x, e_x × dl) normalised.
    double r[4] = {1.0 + dl[0], 0.0, -dl[2], dl[1]};
    const double rn = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
    for (double& c : r) c /= rn;
    const int qa = l.qpos + 3;
    double qb[4] = {qpos[static_cast<size_t>(qa)], qpos[static_cast<size_t>(qa + 1)], qpos[static_cast<size_t>(qa + 2)],
                    qpos[static_cast<size_t>(qa + 3)]};
    double out[4];
    mju_mulQuat(out, qb, r);
    mju_normalize4(out);
    for (int i = 0; i < 4; ++i) qpos[static_cast<size_t>(qa + i)] = out[i];
    const double err_a = std::sqrt(dl[1] * dl[1] + dl[2] * dl[2]);
    // Plantar loop: Newton on the crank angle for |anchor − rod hinge| = length, then the rod
    // turned about its hinge axis (z) onto the anchor.
    double fp[3], e[3];
    point(l.foot, l.foot_anchor, fp);
    const double* hinge = d_->xpos + 3 * l.plantar;
    for (int i = 0; i < 3; ++i) e[i] = fp[i] - hinge[i];
    const double dist = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    const double g = dist - l.plantar_length;
    const double* ax = d_->xaxis + 3 * l.crank_joint;
    const double* an = d_->xanchor + 3 * l.crank_joint;
    const double rr[3] = {hinge[0] - an[0], hinge[1] - an[1], hinge[2] - an[2]};
    const double dh[3] = {ax[1] * rr[2] - ax[2] * rr[1], ax[2] * rr[0] - ax[0] * rr[2], ax[0] * rr[1] - ax[1] * rr[0]};
    const double dg = -(e[0] * dh[0] + e[1] * dh[1] + e[2] * dh[2]) / dist;
    const int qc = m_->jnt_qposadr[l.crank_joint];
    qpos[static_cast<size_t>(qc)] -= g / dg;
    double el[3];
    mat_t_vec(d_->xmat + 9 * l.plantar, e, el);
    qpos[static_cast<size_t>(qc + 1)] += std::atan2(el[1], el[0]);
    return std::fmax(err_a, std::fmax(std::fabs(g), std::fabs(std::atan2(el[1], el[0]))));
  }

  mjModel* m_ = nullptr;
  mjData* d_ = nullptr;
  Leg leg_[2];
  bool ok_ = true;
};

// Reduced configuration displaced along reduced velocity coordinate j by ε (the base's angular
// coordinates are body-frame rates: the quaternion turns by ε about body axis j − 3).
VecQ displaced(const VecQ& q, int j, double eps) {
  VecQ out = q;
  if (j < 3) {
    out(j) += eps;
  } else if (j < 6) {
    double w[3] = {0.0, 0.0, 0.0};
    w[j - 3] = eps;
    double quat[4] = {q(3), q(4), q(5), q(6)};
    mju_quatIntegrate(quat, w, 1.0);
    for (int i = 0; i < 4; ++i) out(3 + i) = quat[i];
  } else {
    out(j + 1) += eps;
  }
  return out;
}

struct Residual {
  double worst_joint_Nm = 0.0;
  std::string where;
  int nodes = 0;
};

// With `zero_acceleration` both sides are taken at the node's (q, v) with zero reduced
// acceleration: the residual of the forces that do not scale with the accelerations (gravity,
// velocity terms, springs, damping), i.e. without the inertia of the lumped rods and crank.

// (q, v) of the model from a table node's (x, ẋ) (gaits/gait_table.hpp: ZYX Euler angles and rates).
void node_state(const gaits::GaitNode& n, VecQ& q, VecV& v) {
  double quat[4];
  host_sim::euler_zyx_to_quaternion(n.x[3], n.x[4], n.x[5], quat);
  for (int i = 0; i < 3; ++i) q(i) = n.x[i];
  for (int i = 0; i < 4; ++i) q(3 + i) = quat[i];
  for (int i = 6; i < kNv; ++i) q(i + 1) = n.x[i];
  const double cr = std::cos(n.x[3]), sr = std::sin(n.x[3]), cp = std::cos(n.x[4]), sp = std::sin(n.x[4]);
  for (int i = 0; i < 3; ++i) v(i) = n.xd[i];
  v(3) = n.xd[3] - sp * n.xd[5];
  v(4) = cr * n.xd[4] + sr * cp * n.xd[5];
  v(5) = -sr * n.xd[4] + cr * cp * n.xd[5];
  for (int i = 6; i < kNv; ++i) v(i) = n.xd[i];
}

// The configuration reached from q along (v, a) after t: second order in t, the base orientation
// turned in its body frame by t ω + ½ t² ω̇ (so its first and second derivatives at 0 are ω, ω̇).
VecQ along(const VecQ& q, const VecV& v, const VecV& a, double t) {
  VecQ out = q;
  for (int i = 0; i < 3; ++i) out(i) = q(i) + t * v(i) + 0.5 * t * t * a(i);
  double w[3], quat[4] = {q(3), q(4), q(5), q(6)};
  for (int i = 0; i < 3; ++i) w[i] = t * v(3 + i) + 0.5 * t * t * a(3 + i);
  mju_quatIntegrate(quat, w, 1.0);
  for (int i = 0; i < 4; ++i) out(3 + i) = quat[i];
  for (int i = 6; i < kNv; ++i) out(i + 1) = q(i + 1) + t * v(i) + 0.5 * t * t * a(i);
  return out;
}

// Constrained forward dynamics of domain kDom with the table's torques u:
//   D a + h = B u + F_s − b ∘ v + J_cᵀ λ,   J_c a + J̇_c v = 0
// (b: the joint damping if `damping`, else 0); returns B u + J_cᵀ λ in `supplied`.
template <CassieDomain kDom>
void forward(const dynamics::CassieModel<CassieModelKind::kFull>& model, const dynamics::CassieConstraintGeometry& geometry,
             const VecQ& q, const VecV& v, const double* u, bool damping, VecV& a, VecV& supplied, VecV& Da) {
  constexpr int nc = dynamics::cassie_domain_rows(kDom);
  dynamics::TreeKinematics<double, kB> kin;
  dynamics::compute_kinematics(model, q, v, kin);
  dynamics::CrbaWorkspace<double, kB> crba;
  dynamics::RneaWorkspace<double, kB> rnea;
  Eigen::Matrix<double, kNv, kNv> D;
  VecV h;
  dynamics::mass_matrix(model, kin, D, crba);
  dynamics::bias_forces(model, kin, h, rnea);
  dynamics::HolonomicConstraints<double, nc, kNv> hc;
  dynamics::cassie_domain_constraints<double, CassieModelKind::kFull, kDom>(model, geometry, q, kin, hc);
  VecV bu = VecV::Zero();
  for (int m = 0; m < 10; ++m) bu(dynamics::cassie_motor_v_index<CassieModelKind::kFull>(m)) += u[m];
  VecV rhs = bu + dynamics::cassie_spring_forces<double, CassieModelKind::kFull>(cassie::kSpringsMujoco, q, v) - h;
  if (damping) {
    for (int s = 0; s < 2; ++s) {
      for (int j = 0; j < Traits::kJointsPerLeg; ++j) {
        const int i = 6 + s * Traits::kJointsPerLeg + j;
        rhs(i) -= cassie::reduced_joint_damping_Nms_per_rad(static_cast<cassie::LegJoint>(j)) * v(i);
      }
    }
  }
  Eigen::Matrix<double, kNv + nc, kNv + nc> K = Eigen::Matrix<double, kNv + nc, kNv + nc>::Zero();
  K.template topLeftCorner<kNv, kNv>() = D;
  K.template topRightCorner<kNv, nc>() = -hc.J.transpose();
  K.template bottomLeftCorner<nc, kNv>() = hc.J;
  Eigen::Matrix<double, kNv + nc, 1> b;
  b.template head<kNv>() = rhs;
  b.template tail<nc>() = -hc.Jdot_v;
  const Eigen::Matrix<double, kNv + nc, 1> sol = K.fullPivLu().solve(b);
  a = sol.template head<kNv>();
  supplied = bu + hc.J.transpose() * sol.template tail<nc>();
  Da = D * a;
}

// The residual Gᵀ f − B u − J_cᵀ λ at every node of a full-model table.
Residual residual_at_nodes(const gaits::GaitTable& table, SimModel& sim, bool damping, bool zero_acceleration) {
  dynamics::CassieModel<CassieModelKind::kFull> model;
  dynamics::make_cassie_full_model(model);
  const dynamics::CassieConstraintGeometry geometry = dynamics::make_cassie_constraint_geometry();
  Residual res;
  std::vector<double> qpos0, qpos_m, qpos_p, qvel, v1, v2, qacc, f, col, qa, qb;
  for (int k = 0; k < table.num_ds_nodes + table.num_ss_nodes; ++k) {
    const gaits::GaitNode& n = table.nodes[k];
    const bool ds = k < table.num_ds_nodes;
    VecQ q;
    VecV v, a, supplied, Da;
    node_state(n, q, v);
    if (ds) {
      forward<CassieDomain::kDoubleSupport>(model, geometry, q, v, n.u_Nm, damping, a, supplied, Da);
    } else {
      forward<CassieDomain::kSingleSupportLeft>(model, geometry, q, v, n.u_Nm, damping, a, supplied, Da);
    }
    if (zero_acceleration) {
      supplied -= Da;
      a.setZero();
    }
    const double h = 1e-3;
    sim.map(q, qpos0);
    qpos_m = qpos0;
    qpos_p = qpos0;
    sim.map(along(q, v, a, -h), qpos_m);
    sim.map(along(q, v, a, h), qpos_p);
    sim.difference(qpos_m, qpos_p, 2.0 * h, qvel);
    sim.difference(qpos_m, qpos0, h, v1);
    sim.difference(qpos0, qpos_p, h, v2);
    qacc.resize(v1.size());
    for (size_t i = 0; i < v1.size(); ++i) qacc[i] = (v2[i] - v1[i]) / h;
    sim.inverse(qpos0, qvel, qacc, f);
    const double eps = 1e-6;
    for (int j = 6; j < kNv; ++j) {
      qa = qpos0;
      qb = qpos0;
      sim.map(displaced(q, j, -eps), qa);
      sim.map(displaced(q, j, eps), qb);
      sim.difference(qa, qb, 2.0 * eps, col);
      double proj = 0.0;
      for (size_t i = 0; i < col.size(); ++i) proj += col[i] * f[i];
      const double r = std::fabs(proj - supplied(j));
      if (r > res.worst_joint_Nm) {
        res.worst_joint_Nm = r;
        res.where = std::string(table.name) + " node " + std::to_string(k) + " coordinate " + std::to_string(j);
      }
    }
    ++res.nodes;
  }
  return res;
}

}  // namespace

TEST_GROUP(GaitMujocoResidual){};

// Every baked full-model gait. Measured on kGaitSteppingFull (2026-12-18): the residual of the
// forces that do not scale with the accelerations (gravity, velocity terms, springs, damping) is
// 0.35 N·m at worst, and 5.9 N·m with the damping left out of the NLP's side (so the check can
// fail); the whole residual is 1.2 N·m (the trailing leg's hip pitch in late DS, where it
// accelerates hardest): the inertia of the rods and the crank, which the reduced model lumps
// into their parents at a fixed pose (reduced_model_tree.hpp), not a missing passive force.
TEST(GaitMujocoResidual, TheNlpsDynamicsMatchTheSimulationModelsInverseDynamicsAtTheStoredNodes) {
  SimModel sim;
  CHECK_TEXT(sim.ok(), "simulation model");
  std::vector<const gaits::GaitTable*> tables = {&gaits::kGaitSteppingFull};
  for (int i = 0; i < gaits::kGaitLibraryPlans.num_tables; ++i) {
    if (gaits::kGaitLibraryPlans.tables[i]->model == gaits::GaitModel::kFull) {
      tables.push_back(gaits::kGaitLibraryPlans.tables[i]);
    }
  }
  double worst = 0.0, worst_static = 0.0, worst_undamped = 0.0;
  std::string where, where_static;
  for (const gaits::GaitTable* t : tables) {
    const Residual r = residual_at_nodes(*t, sim, true, false);
    if (r.worst_joint_Nm > worst) {
      worst = r.worst_joint_Nm;
      where = r.where;
    }
    const Residual r0 = residual_at_nodes(*t, sim, true, true);
    if (r0.worst_joint_Nm > worst_static) {
      worst_static = r0.worst_joint_Nm;
      where_static = r0.where;
    }
    worst_undamped = std::fmax(worst_undamped, residual_at_nodes(*t, sim, false, true).worst_joint_Nm);
  }
  std::printf("\n  %zu full-model tables: worst joint residual %.3g N m (%s); without the accelerations' part "
              "%.3g N m (%s); that with the damping left out %.3g N m\n",
              tables.size(), worst, where.c_str(), worst_static, where_static.c_str(), worst_undamped);
  CHECK_TEXT(worst_static < 1.0, where_static.c_str());
  CHECK(worst_undamped > 1.0);
  CHECK_TEXT(worst < 1.5, where.c_str());
}

// cassie::kFootCrankRateRatio (the crank's damping reflected on the foot) against the simulation
// model's plantar loop as MuJoCo closes it: dθ_crank/dθ_foot by central differences of the map Φ,
// at the initial configuration's foot angle (−1.5968 rad) and over −2.0 … −1.2 rad, both legs.
TEST(GaitMujocoResidual, TheFootCrankRateRatioIsThePlantarLoopsOwn) {
  SimModel sim;
  CHECK_TEXT(sim.ok(), "simulation model");
  VecQ q = VecQ::Zero();
  q(2) = 1.0;
  q(3) = 1.0;
  for (int s = 0; s < 2; ++s) {
    for (int j = 0; j < Traits::kJointsPerLeg; ++j) {
      q(7 + s * Traits::kJointsPerLeg + j) = cassie::initial_leg_angle(static_cast<cassie::LegSide>(s),
                                                                       static_cast<cassie::LegJoint>(j));
    }
  }
  // Continuation from the initial foot angle outward, each closure warm from the last (Newton
  // from afar may find the loop's other branch).
  std::vector<double> warm;
  sim.map(q, warm);
  auto ratio = [&](int side, double foot_rad) {
    const double eps = 1e-6;
    const int foot = side == 0 ? 7 + cassie::kFoot : 7 + Traits::kJointsPerLeg + cassie::kFoot;
    VecQ qa = q, qb = q;
    qa.data()[foot] = foot_rad - eps;
    qb.data()[foot] = foot_rad + eps;
    std::vector<double> a = warm, b = warm;
    sim.map(qa, a);
    sim.map(qb, b);
    warm = a;
    const size_t c = static_cast<size_t>(sim.crank_qpos(side));
    return (b[c] - a[c]) / (2.0 * eps);
  };
  for (int side = 0; side < 2; ++side) {
    for (const double step : {-0.05, 0.05}) {
      sim.map(q, warm);
      for (double f = -1.5968; f >= -2.0 - 1e-9 && f <= -1.2 + 1e-9; f += step) {
        const double r = std::fabs(ratio(side, f));
        if (f == -1.5968) DOUBLES_EQUAL(cassie::kFootCrankRateRatio, r, 2e-4);
        CHECK_TEXT(r > cassie::kFootCrankRateRatio - 2e-4 && r < 1.0100, std::to_string(r).c_str());
      }
    }
  }
}
