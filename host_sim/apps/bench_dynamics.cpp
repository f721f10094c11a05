// `make bench`: cost of Cassie's rigid-body dynamics (algorithms/dynamics/) — the mass matrix D(q)
// (CRBA), the bias h(q, q̇) (RNEA), the constrained forward dynamics of paper eq. eom in double
// support, and its forward-mode AD Jacobian ∂(q̈, λ)/∂(q, q̇, u) (AutoDiffScalar, fixed-size
// chunks), for the full (22-DOF) and the simple (18-DOF) model. Each case includes the kinematics
// pass it needs.
#include <Eigen/Core>

#include <random>

#include "algorithms/dynamics/cassie_dynamics.hpp"
#include "algorithms/dynamics/cassie_dynamics_jacobian.hpp"
#include "algorithms/dynamics/cassie_models.hpp"
#include "host_sim/bench/bench_harness.hpp"

namespace {

using dynamics::CassieDomain;
using dynamics::CassieModelKind;
constexpr CassieDomain kDs = CassieDomain::kDoubleSupport;
constexpr int kChunk = 28;  // 55 full-model inputs in two passes (see cassie_dynamics_jacobian.hpp)

template <CassieModelKind kKind>
struct Bench {
  static constexpr int kNq = dynamics::CassieModelTraits<kKind>::kNq;
  static constexpr int kNv = dynamics::CassieModelTraits<kKind>::kNv;
  static constexpr int kNb = dynamics::CassieModelTraits<kKind>::kBodies;
  static constexpr int kNc = dynamics::cassie_domain_rows(kDs);
  static constexpr int kNx = kNq + kNv + dynamics::kCassieNumMotors;
  dynamics::CassieModel<kKind> model;
  dynamics::CassieConstraintGeometry geometry = dynamics::make_cassie_constraint_geometry();
  Eigen::Matrix<double, kNq, 1> q;
  Eigen::Matrix<double, kNv, 1> v, h, qdd;
  Eigen::Matrix<double, dynamics::kCassieNumMotors, 1> u;
  Eigen::Matrix<double, kNv, kNv> D;
  Eigen::Matrix<double, kNc, 1> lambda;
  Eigen::Matrix<double, kNv, kNx> dqdd_dx;
  Eigen::Matrix<double, kNc, kNx> dlambda_dx;
  dynamics::TreeKinematics<double, kNb> kin;
  dynamics::CrbaWorkspace<double, kNb> crba;
  dynamics::RneaWorkspace<double, kNb> rnea;
  dynamics::CassieDynamicsWorkspace<double, kKind, kDs> ws;
  dynamics::CassieDynamicsJacobianWorkspace<kChunk, kKind, kDs> ad_ws;

  Bench() {
    if constexpr (kKind == CassieModelKind::kFull) {
      dynamics::make_cassie_full_model(model);
    } else {
      dynamics::make_cassie_simple_model(model);
    }
    // Initial pose of the table, pelvis upright at 1 m, random velocities and torques.
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> uni(-1.0, 1.0);
    q.setZero();
    q(2) = 1.0;
    q(3) = 1.0;
    for (int s = 0; s < 2; ++s) {
      const cassie::LegSide side = static_cast<cassie::LegSide>(s);
      for (int j = 0; j < dynamics::CassieModelTraits<kKind>::kJointsPerLeg; ++j) {
        const cassie::LegJoint full_joint =
            kKind == CassieModelKind::kFull ? static_cast<cassie::LegJoint>(j) : cassie::kSimpleToFull[j];
        q(dynamics::cassie_q_index<kKind>(side, j)) = cassie::initial_leg_angle(side, full_joint);
      }
    }
    for (int i = 0; i < kNv; ++i) v(i) = uni(rng);
    for (int i = 0; i < dynamics::kCassieNumMotors; ++i) u(i) = 20.0 * uni(rng);
  }
};

Bench<CassieModelKind::kFull>* g_full;
Bench<CassieModelKind::kSimple>* g_simple;

template <typename B>
void mass_matrix(B& b) {
  dynamics::compute_poses(b.model, b.q, b.kin);
  dynamics::mass_matrix(b.model, b.kin, b.D, b.crba);
  bench::keep(b.D(0, 0));
}
template <typename B>
void bias(B& b) {
  dynamics::compute_kinematics(b.model, b.q, b.v, b.kin);
  dynamics::bias_forces(b.model, b.kin, b.h, b.rnea);
  bench::keep(b.h(2));
}
template <CassieModelKind kKind>
void forward_dynamics(Bench<kKind>& b) {
  dynamics::cassie_forward_dynamics<double, kKind, kDs>(b.model, b.geometry, cassie::kSpringsMujoco, b.q, b.v, b.u,
                                                        b.qdd, b.lambda, b.ws);
  bench::keep(b.qdd(2));
}
template <CassieModelKind kKind>
void forward_dynamics_jacobian(Bench<kKind>& b) {
  dynamics::cassie_forward_dynamics_jacobian<kChunk, kKind, kDs>(b.model, b.geometry, cassie::kSpringsMujoco, b.q, b.v,
                                                                 b.u, b.qdd, b.lambda, b.dqdd_dx, b.dlambda_dx, b.ad_ws);
  bench::keep(b.dqdd_dx(2, 2));
}

const bench::Case kCases[] = {
    {"dynamics.full.mass_matrix", [] { mass_matrix(*g_full); }},
    {"dynamics.full.bias_h", [] { bias(*g_full); }},
    {"dynamics.full.forward_dynamics_ds", [] { forward_dynamics(*g_full); }},
    {"dynamics.full.forward_dynamics_ds_ad_jacobian", [] { forward_dynamics_jacobian(*g_full); }},
    {"dynamics.simple.mass_matrix", [] { mass_matrix(*g_simple); }},
    {"dynamics.simple.bias_h", [] { bias(*g_simple); }},
    {"dynamics.simple.forward_dynamics_ds", [] { forward_dynamics(*g_simple); }},
    {"dynamics.simple.forward_dynamics_ds_ad_jacobian", [] { forward_dynamics_jacobian(*g_simple); }},
};

}  // namespace

int main(int argc, char** argv) {
  // Host program: the (large) AD workspaces live on the heap, outside the timed calls.
  g_full = new Bench<CassieModelKind::kFull>();
  g_simple = new Bench<CassieModelKind::kSimple>();
  const int rc = bench::run(argc, argv, kCases, static_cast<int>(sizeof kCases / sizeof kCases[0]));
  delete g_simple;
  delete g_full;
  return rc;
}
