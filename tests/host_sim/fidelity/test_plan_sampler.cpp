// The plan at any instant of a baked gait (host_sim/fidelity/plan_sampler.hpp): the stored nodes
// reproduced at their own times, the Hermite interpolation exact on a cubic, the heights against
// MuJoCo's kinematics of the same configuration, and the simulator's leg truth against MuJoCo's.
#include <cmath>
#include <string>

#include <mujoco/mujoco.h>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "gaits/gait_library.hpp"
#include "gaits/gait_tables.hpp"
#include "host_sim/fidelity/leg_truth.hpp"
#include "host_sim/fidelity/plan_sampler.hpp"
#include "host_sim/gait_check/gait_checker.hpp"
#include "host_sim/scenario/scenario_setup.hpp"
#include "tests/algorithms/cassie/cassie_mujoco_models.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using host_sim::PlanDomain;
using host_sim::PlanPoint;

// Every table the fidelity numbers can read: both stepping gaits and every library plan.
template <typename F>
void for_each_baked_table(F&& f) {
  f(gaits::kGaitSteppingFull);
  f(gaits::kGaitSteppingSimple);
  for (const gaits::GaitLibraryPlans* plans : {&gaits::kGaitLibraryFullPlans, &gaits::kGaitLibrarySimplePlans}) {
    for (int i = 0; i < plans->num_tables; ++i) f(*plans->tables[i]);
  }
}

PlanDomain domain_of(const gaits::GaitTable& t, int k) {
  return k < t.num_ds_nodes ? PlanDomain::kDoubleSupport : PlanDomain::kSingleSupport;
}

// p̄_com z − foot origin z of each leg from MuJoCo's own kinematics of the reduced model (whose
// qpos is the firmware's q layout: cassie_mjcf.hpp) or the simulation model (by joint name).
void mujoco_com_bar_above_feet(const mjModel* m, mjData* d, double out[2]) {
  mj_kinematics(m, d);
  const int pelvis = mj_name2id(m, mjOBJ_BODY, "cassie-pelvis");
  for (int side = 0; side < 2; ++side) {
    const int foot = mj_name2id(m, mjOBJ_BODY, side == 0 ? "left-foot" : "right-foot");
    // p̄_com z = p_WB z + (R_WB [0, 0, −0.125])_z = p_z − 0.125 R_22.
    out[side] = d->xpos[3 * pelvis + 2] - 0.125 * d->xmat[9 * pelvis + 8] - d->xpos[3 * foot + 2];
  }
}

}  // namespace

TEST_GROUP(PlanSampler){};

TEST(PlanSampler, EveryStoredNodeIsReproducedAtItsOwnTimeAndPhase) {
  int tables = 0;
  for_each_baked_table([&](const gaits::GaitTable& t) {
    ++tables;
    const bool full = t.model == gaits::GaitModel::kFull;
    for (int k = 0; k < t.num_ds_nodes + t.num_ss_nodes; ++k) {
      const gaits::GaitNode& node = t.nodes[k];
      const PlanDomain domain = domain_of(t, k);
      int first = 0, last = 0;
      host_sim::plan_domain_nodes(t, domain, &first, &last);
      const double s = (node.t_s - t.nodes[first].t_s) / (t.nodes[last].t_s - t.nodes[first].t_s);
      DOUBLES_EQUAL(node.t_s, host_sim::plan_time_s(t, domain, s), 1e-15);
      PlanPoint p;
      CHECK_TEXT(host_sim::sample_plan(t, domain, node.t_s, &p), t.name);
      CHECK_EQUAL(t.num_coordinates, p.num_coordinates);
      for (int i = 0; i < t.num_coordinates; ++i) {
        DOUBLES_EQUAL(node.x[i], p.x[i], 0.0);
        DOUBLES_EQUAL(node.xd[i], p.xd[i], 0.0);
      }
      DOUBLES_EQUAL(node.x[2], p.pelvis_z_m, 0.0);
      // The table's own spring record (shin L, heel L, shin R, heel R); the simple model plans none.
      for (int side = 0; side < 2; ++side) {
        DOUBLES_EQUAL(full ? node.spring_rad[2 * side] : 0.0, p.shin_rad[side], 1e-12);
        DOUBLES_EQUAL(full ? node.spring_rad[2 * side + 1] : 0.0, p.heel_rad[side], 1e-12);
        const int per_leg = full ? static_cast<int>(cassie::kNumLegJoints) : static_cast<int>(cassie::kNumSimpleLegJoints);
        const int knee = full ? static_cast<int>(cassie::kKnee) : static_cast<int>(cassie::kSimpleKnee);
        const int hip = full ? static_cast<int>(cassie::kHipPitch) : static_cast<int>(cassie::kSimpleHipPitch);
        const int base = 6 + side * per_leg;
        DOUBLES_EQUAL(node.x[base + knee], p.knee_rad[side], 0.0);
        DOUBLES_EQUAL(node.xd[base + hip], p.hip_pitch_rate_rad_s[side], 0.0);
      }
    }
    // Phases outside [0, 1] are clamped to the domain's ends; a non-finite phase has no time.
    DOUBLES_EQUAL(t.nodes[t.num_ds_nodes + t.num_ss_nodes - 1].t_s, host_sim::plan_time_s(t, PlanDomain::kSingleSupport, 1.3), 0.0);
    DOUBLES_EQUAL(t.nodes[0].t_s, host_sim::plan_time_s(t, PlanDomain::kDoubleSupport, -0.2), 0.0);
    CHECK(std::isnan(host_sim::plan_time_s(t, PlanDomain::kDoubleSupport, std::nan(""))));
  });
  CHECK(tables >= 4);
}

// A table whose coordinates are cubics in t with their exact rates at the nodes: the Hermite cubic
// is then the cubic itself between the nodes, value and rate (closed form).
TEST(PlanSampler, HermiteInterpolationIsExactOnACubicBetweenNodes) {
  static gaits::GaitTable t = gaits::kGaitSteppingFull;
  auto cubic = [](int i, double x) { return 0.01 * (i + 1) * (1.0 - 2.0 * x + 3.0 * x * x - 4.0 * x * x * x); };
  auto rate = [](int i, double x) { return 0.01 * (i + 1) * (-2.0 + 6.0 * x - 12.0 * x * x); };
  const int nodes = t.num_ds_nodes + t.num_ss_nodes;
  const gaits::GaitNode base = t.nodes[0];
  for (int k = 0; k < nodes; ++k) {
    for (int i = 6; i < t.num_coordinates; ++i) {  // the legs; the pelvis pose stays the node's
      t.nodes[k].x[i] = base.x[i] + cubic(i, t.nodes[k].t_s);
      t.nodes[k].xd[i] = rate(i, t.nodes[k].t_s);
    }
  }
  for (int k = 0; k + 1 < nodes; ++k) {
    if (k == t.num_ds_nodes - 1) continue;  // the DS/SS boundary is not a segment of either domain
    const double tm = 0.3 * t.nodes[k].t_s + 0.7 * t.nodes[k + 1].t_s;
    PlanPoint p;
    CHECK(host_sim::sample_plan(t, domain_of(t, k), tm, &p));
    for (int i = 6; i < t.num_coordinates; ++i) {
      DOUBLES_EQUAL(base.x[i] + cubic(i, tm), p.x[i], 1e-13);
      DOUBLES_EQUAL(rate(i, tm), p.xd[i], 1e-10);
    }
  }
}

TEST(PlanSampler, HeightsAboveTheFeetMatchMuJoCoOnTheReducedModels) {
  for_each_baked_table([&](const gaits::GaitTable& t) {
    const bool full = t.model == gaits::GaitModel::kFull;
    const mjModel* m = cassie_test::model(full ? cassie_test::Model::kFullReduced : cassie_test::Model::kSimpleReduced);
    mjData* d = cassie_test::scratch_data(full ? cassie_test::Model::kFullReduced : cassie_test::Model::kSimpleReduced);
    CHECK(m != nullptr && d != nullptr);
    CHECK_EQUAL(t.num_coordinates + 1, m->nq);
    for (int k = 0; k < t.num_ds_nodes + t.num_ss_nodes; k += 4) {
      // A point between nodes too: the interpolated configuration is what is compared.
      const double tk = k + 1 < t.num_ds_nodes + t.num_ss_nodes && k + 1 != t.num_ds_nodes
                            ? 0.5 * (t.nodes[k].t_s + t.nodes[k + 1].t_s)
                            : t.nodes[k].t_s;
      PlanPoint p;
      CHECK(host_sim::sample_plan(t, domain_of(t, k), tk, &p));
      double quat[4];
      host_sim::euler_zyx_to_quaternion(p.x[3], p.x[4], p.x[5], quat);
      for (int i = 0; i < 3; ++i) d->qpos[i] = p.x[i];
      for (int i = 0; i < 4; ++i) d->qpos[3 + i] = quat[i];
      for (int i = 6; i < t.num_coordinates; ++i) d->qpos[i + 1] = p.x[i];
      double ref[2];
      mujoco_com_bar_above_feet(m, d, ref);
      for (int side = 0; side < 2; ++side) DOUBLES_EQUAL(ref[side], p.com_bar_above_foot_m[side], 1e-9);
    }
  });
}

TEST(PlanSampler, LegTruthMatchesMuJoCoOnTheSimulationModel) {
  host_sim::Scenario scenario;
  scenario.hold_pelvis = true;
  std::string error;
  auto sim = host_sim::create_scenario_sim(scenario, &error);
  CHECK_TEXT(sim != nullptr, error.c_str());
  cassie_udp::CassieOut out;
  cassie_udp::CassieUserIn command{};
  for (int i = 0; i < 10; ++i) command.torque[i] = (i % 5 == 3) ? -20.0 : 0.0;  // bend the knees: springs load
  for (int i = 0; i < 1000; ++i) sim->step(command, out);
  host_sim::LegTruth legs;
  CHECK(host_sim::leg_truth(*sim, &legs));
  mjData* d = mj_copyData(nullptr, sim->model(), sim->data());
  double ref[2];
  mujoco_com_bar_above_feet(sim->model(), d, ref);
  for (int side = 0; side < 2; ++side) {
    const std::string pre = side == 0 ? "left-" : "right-";
    const int shin = mj_name2id(sim->model(), mjOBJ_JOINT, (pre + "shin").c_str());
    const int heel = mj_name2id(sim->model(), mjOBJ_JOINT, (pre + "heel-spring").c_str());
    DOUBLES_EQUAL(d->qpos[sim->model()->jnt_qposadr[shin]], legs.shin_rad[side], 0.0);
    DOUBLES_EQUAL(d->qpos[sim->model()->jnt_qposadr[heel]], legs.heel_rad[side], 0.0);
    CHECK(std::fabs(legs.shin_rad[side]) > 1e-4);  // the comparison is not of zeros
    DOUBLES_EQUAL(ref[side], legs.com_bar_above_foot_m[side], 1e-9);
  }
  mj_deleteData(d);
}
