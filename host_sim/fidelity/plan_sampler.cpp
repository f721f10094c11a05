#include "host_sim/fidelity/plan_sampler.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "algorithms/dynamics/cassie_models.hpp"
#include "algorithms/dynamics/tree_kinematics.hpp"
#include "host_sim/gait_check/gait_checker.hpp"

namespace host_sim {

namespace {

using dynamics::CassieModelKind;
using dynamics::CassieModelTraits;

constexpr double kAverageComOffsetZ_m = -0.125;  // p̄_com = p_WB + R_WB [0, 0, −0.125]ᵀ (gait_table.hpp)

template <CassieModelKind kKind>
const dynamics::CassieModel<kKind>& cassie_model() {
  static const dynamics::CassieModel<kKind> model = [] {
    dynamics::CassieModel<kKind> m;
    if constexpr (kKind == CassieModelKind::kFull) {
      dynamics::make_cassie_full_model(m);
    } else {
      dynamics::make_cassie_simple_model(m);
    }
    return m;
  }();
  return model;
}

// p̄_com_z − foot origin z per leg from the model configuration q.
template <CassieModelKind kKind>
bool com_bar_above_feet(const Eigen::Matrix<double, CassieModelTraits<kKind>::kNq, 1>& q, double out_m[2]) {
  const dynamics::CassieModel<kKind>& model = cassie_model<kKind>();
  dynamics::TreeKinematics<double, CassieModelTraits<kKind>::kBodies> kin;
  if (dynamics::compute_poses(model, q, kin) != dynamics::KinematicsStatus::kOk) return false;
  const Eigen::Vector3d com_bar = kin.p_WB[0] + kin.R_WB[0] * Eigen::Vector3d(0.0, 0.0, kAverageComOffsetZ_m);
  for (int side = 0; side < 2; ++side) {
    const int foot = dynamics::cassie_body<kKind>(static_cast<cassie::LegSide>(side), CassieModelTraits<kKind>::kFoot);
    out_m[side] = com_bar(2) - kin.p_WB[foot](2);
  }
  return true;
}

template <CassieModelKind kKind>
bool fill_model_quantities(PlanPoint* p) {
  using Traits = CassieModelTraits<kKind>;
  Eigen::Matrix<double, Traits::kNq, 1> q;
  double quat[4];
  euler_zyx_to_quaternion(p->x[3], p->x[4], p->x[5], quat);
  for (int i = 0; i < 3; ++i) q(i) = p->x[i];
  for (int i = 0; i < 4; ++i) q(3 + i) = quat[i];
  for (int i = 6; i < Traits::kNv; ++i) q(i + 1) = p->x[i];
  if (!com_bar_above_feet<kKind>(q, p->com_bar_above_foot_m)) return false;
  p->pelvis_z_m = p->x[2];
  for (int side = 0; side < 2; ++side) {
    const int base = 6 + side * Traits::kJointsPerLeg;
    p->knee_rad[side] = p->x[base + Traits::kKnee];
    p->knee_rate_rad_s[side] = p->xd[base + Traits::kKnee];
    p->hip_pitch_rad[side] = p->x[base + Traits::kHipPitch];
    p->hip_pitch_rate_rad_s[side] = p->xd[base + Traits::kHipPitch];
    if constexpr (kKind == CassieModelKind::kFull) {
      p->shin_rad[side] = p->x[base + Traits::kShin];
      p->heel_rad[side] = p->x[base + Traits::kHeelSpring];
    } else {
      p->shin_rad[side] = 0.0;  // the simple model's springs are rigid: it plans no deflection
      p->heel_rad[side] = 0.0;
    }
  }
  return true;
}

}  // namespace

void plan_domain_nodes(const gaits::GaitTable& table, PlanDomain domain, int* first, int* last) {
  if (domain == PlanDomain::kDoubleSupport) {
    *first = 0;
    *last = table.num_ds_nodes - 1;
  } else {
    *first = table.num_ds_nodes;
    *last = table.num_ds_nodes + table.num_ss_nodes - 1;
  }
}

double plan_time_s(const gaits::GaitTable& table, PlanDomain domain, double phase) {
  if (!std::isfinite(phase)) return std::nan("");
  int first = 0, last = 0;
  plan_domain_nodes(table, domain, &first, &last);
  if (first < 0 || last < first || last >= gaits::kMaxGaitNodes) return std::nan("");
  const double s = std::clamp(phase, 0.0, 1.0);
  const double t0 = table.nodes[first].t_s, t1 = table.nodes[last].t_s;
  return s >= 1.0 ? t1 : t0 + s * (t1 - t0);
}

bool sample_plan(const gaits::GaitTable& table, PlanDomain domain, double t_s, PlanPoint* out) {
  int first = 0, last = 0;
  plan_domain_nodes(table, domain, &first, &last);
  const bool full = table.model == gaits::GaitModel::kFull;
  const int n = table.num_coordinates;
  if (first < 0 || last < first || last >= gaits::kMaxGaitNodes || !std::isfinite(t_s)) return false;
  if (!(full ? n == cassie::kFullNv : (table.model == gaits::GaitModel::kSimple && n == cassie::kSimpleNv))) {
    return false;
  }
  *out = PlanPoint{};
  out->num_coordinates = n;
  const double t = std::clamp(t_s, table.nodes[first].t_s, table.nodes[last].t_s);
  out->t_s = t;
  // The segment [k, k+1] holding t; a node time itself is reached at u = 0 (or u = 1 at the last).
  int k = first;
  while (k + 1 < last && table.nodes[k + 1].t_s <= t) ++k;
  const gaits::GaitNode& a = table.nodes[k];
  if (k == last) {
    for (int i = 0; i < n; ++i) {
      out->x[i] = a.x[i];
      out->xd[i] = a.xd[i];
    }
  } else {
    const gaits::GaitNode& b = table.nodes[k + 1];
    const double h = b.t_s - a.t_s;
    const double u = h > 0.0 ? (t - a.t_s) / h : 0.0;
    const double u2 = u * u, u3 = u2 * u;
    const double h00 = 2.0 * u3 - 3.0 * u2 + 1.0, h10 = u3 - 2.0 * u2 + u, h01 = -2.0 * u3 + 3.0 * u2,
                 h11 = u3 - u2;
    // d/dt of the basis: (d/du) / h.
    const double d00 = 6.0 * u2 - 6.0 * u, d10 = 3.0 * u2 - 4.0 * u + 1.0, d01 = -6.0 * u2 + 6.0 * u,
                 d11 = 3.0 * u2 - 2.0 * u;
    for (int i = 0; i < n; ++i) {
      out->x[i] = h00 * a.x[i] + h10 * h * a.xd[i] + h01 * b.x[i] + h11 * h * b.xd[i];
      out->xd[i] = h > 0.0 ? (d00 * a.x[i] + d01 * b.x[i]) / h + d10 * a.xd[i] + d11 * b.xd[i] : a.xd[i];
    }
  }
  return full ? fill_model_quantities<CassieModelKind::kFull>(out)
              : fill_model_quantities<CassieModelKind::kSimple>(out);
}

bool full_model_com_bar_above_feet(const double q[23], double out_m[2]) {
  Eigen::Matrix<double, cassie::kFullNq, 1> qv;
  for (int i = 0; i < cassie::kFullNq; ++i) qv(i) = q[i];
  return com_bar_above_feet<CassieModelKind::kFull>(qv, out_m);
}

}  // namespace host_sim
