// Terrain and model mismatch, checked on the compiled model with MuJoCo itself: ray casts for
// surface heights, the floor's world normal against gravity, MuJoCo's own contact parameters,
// mj_getTotalmass and the passive spring force.
#include <cmath>
#include <memory>
#include <string>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "hal/cassie_udp/cassie_out.hpp"
#include "host_sim/model/cassie_mjcf.hpp"
#include "host_sim/scenario/scenario_setup.hpp"
#include "host_sim/scenario/terrain.hpp"
#include "host_sim/sim/cassie_sim.hpp"

#include "CppUTest/TestHarness.h"

namespace {

constexpr double kPi = 3.14159265358979323846;

std::unique_ptr<host_sim::CassieSim> make(const std::string& text) {
  host_sim::Scenario s;
  std::string error;
  CHECK_TEXT(host_sim::parse_scenario(text, "t.scn", &s, &error), error.c_str());
  auto sim = host_sim::create_scenario_sim(s, &error);
  CHECK_TEXT(sim != nullptr, error.c_str());
  return sim;
}

// Height of the ground at (x, y): the nearest hit of a ray from 2 m straight down against the
// world's geoms only (MuJoCo's ray functions per geom, so robot geoms above never get in the way).
double ground_height(host_sim::CassieSim& sim, double x, double y) {
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  mj_forward(m, d);
  const mjtNum start[3] = {x, y, 2.0};
  const mjtNum down[3] = {0.0, 0.0, -1.0};
  mjtNum nearest = -1.0;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != 0) continue;
    const mjtNum hit = m->geom_type[g] == mjGEOM_HFIELD
                           ? mj_rayHfield(m, d, g, start, down)
                           : mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m->geom_size + 3 * g, start, down,
                                         m->geom_type[g]);
    if (hit >= 0.0 && (nearest < 0.0 || hit < nearest)) nearest = hit;
  }
  CHECK_TEXT(nearest >= 0.0, "the ray must hit the ground");
  return 2.0 - nearest;
}

int contacts_with_ground(const host_sim::CassieSim& sim) {
  int n = 0;
  for (int c = 0; c < sim.data()->ncon; ++c) {
    const mjContact& con = sim.data()->contact[c];
    if (sim.model()->geom_bodyid[con.geom1] == 0 || sim.model()->geom_bodyid[con.geom2] == 0) ++n;
  }
  return n;
}

void settle(host_sim::CassieSim& sim, double seconds) {
  cassie_udp::CassieOut out;
  const cassie_udp::CassieUserIn zero{};
  for (int i = 0; i < static_cast<int>(seconds / 0.0005); ++i) sim.step(zero, out);
}

}  // namespace

TEST_GROUP(ScenarioTerrain){};

TEST(ScenarioTerrain, FlatTerrainAndVisualAssetsLeaveTheDynamicsUnchanged) {
  std::string error;
  auto plain = host_sim::CassieSim::create(host_sim::cassie_simulation_mjcf(), {}, &error);
  CHECK_TEXT(plain != nullptr, error.c_str());
  auto scenario = make("terrain flat\n");
  LONGS_EQUAL(plain->model()->nq, scenario->model()->nq);
  LONGS_EQUAL(plain->model()->ngeom, scenario->model()->ngeom);
  settle(*plain, 0.25);
  settle(*scenario, 0.25);
  for (int i = 0; i < plain->model()->nq; ++i) DOUBLES_EQUAL(plain->data()->qpos[i], scenario->data()->qpos[i], 0.0);
}

TEST(ScenarioTerrain, SlopeTiltsTheFloorNormalAwayFromGravityByTheAngle) {
  auto sim = make("terrain slope 10\n");
  mj_forward(sim->model(), sim->data());
  const int floor = mj_name2id(sim->model(), mjOBJ_GEOM, "floor");
  const mjtNum* R = sim->data()->geom_xmat + 9 * floor;
  const double normal[3] = {R[2], R[5], R[8]};  // the plane's z axis in world coordinates
  double up[3];
  const double g = mju_norm3(sim->model()->opt.gravity);
  for (int i = 0; i < 3; ++i) up[i] = -sim->model()->opt.gravity[i] / g;
  DOUBLES_EQUAL(10.0 * kPi / 180.0, std::acos(mju_dot3(normal, up)), 1e-12);
  // Uphill towards +x, through the origin.
  DOUBLES_EQUAL(0.0, ground_height(*sim, 0.0, 0.3), 1e-9);
  DOUBLES_EQUAL(std::tan(10.0 * kPi / 180.0), ground_height(*sim, 1.0, 0.3), 1e-9);
  DOUBLES_EQUAL(-std::tan(10.0 * kPi / 180.0), ground_height(*sim, -1.0, 0.3), 1e-9);
}

TEST(ScenarioTerrain, StepIsABoxOfTheHeightBeyondItsEdge) {
  auto sim = make("terrain step 0.12 0.4\n");
  CHECK(mj_name2id(sim->model(), mjOBJ_GEOM, host_sim::kStepTerrainName) >= 0);
  DOUBLES_EQUAL(0.0, ground_height(*sim, 0.39, 0.5), 1e-9);
  DOUBLES_EQUAL(0.12, ground_height(*sim, 0.41, 0.5), 1e-9);
  DOUBLES_EQUAL(0.12, ground_height(*sim, 3.0, -2.0), 1e-9);
}

TEST(ScenarioTerrain, RoughHeightfieldSamplesTheTerrainFunctionFromTheSeed) {
  auto sim = make("seed 5\nterrain rough 0.05\n");
  const mjModel* m = sim->model();
  const int hfield = mj_name2id(m, mjOBJ_HFIELD, host_sim::kRoughTerrainName);
  CHECK(hfield >= 0);
  LONGS_EQUAL(host_sim::kRoughSamples, m->hfield_nrow[hfield]);
  // At lattice points MuJoCo's surface is the stored sample: compare with the terrain function.
  // The rays pass just beside each lattice point, off the cell diagonal (a ray exactly along a
  // triangle edge can slip between MuJoCo's two triangles); the slope is < 1, so the surface
  // there differs from the sample by < 1e-6 m.
  const double cell = 2.0 * host_sim::kRoughHalfSize_m / (host_sim::kRoughSamples - 1);
  double highest = 0.0;
  for (int k = 0; k < 40; ++k) {
    const double x = cell * (7 * k % 61 - 30);
    const double y = cell * (11 * k % 53 - 26);
    const double expected = host_sim::rough_terrain_height_m(x, y, 0.05, 5);
    DOUBLES_EQUAL(expected, ground_height(*sim, x + 3e-7, y + 1e-7), 1e-6);
    highest = std::fmax(highest, expected);
  }
  CHECK(highest > 0.02);
  // Flat where the robot starts, within [0, amplitude] everywhere, and the seed matters.
  DOUBLES_EQUAL(0.0, ground_height(*sim, 0.1, 0.2), 1e-9);
  const float* data = m->hfield_data + m->hfield_adr[hfield];
  for (int i = 0; i < m->hfield_nrow[hfield] * m->hfield_ncol[hfield]; ++i) CHECK(data[i] >= 0.0f && data[i] <= 1.0f);
  CHECK(host_sim::rough_terrain_height_m(1.3, 0.7, 1.0, 5) != host_sim::rough_terrain_height_m(1.3, 0.7, 1.0, 6));
}

TEST(ScenarioTerrain, LowFrictionFloorSetsTheFrictionOfEveryFootContact) {
  auto sim = make("floor_friction 0.1\n");
  settle(*sim, 0.05);
  CHECK(contacts_with_ground(*sim) > 0);
  for (int c = 0; c < sim->data()->ncon; ++c) DOUBLES_EQUAL(0.1, sim->data()->contact[c].friction[0], 1e-12);
  auto normal = make("\n");
  settle(*normal, 0.05);
  CHECK(contacts_with_ground(*normal) > 0);
  for (int c = 0; c < normal->data()->ncon; ++c) DOUBLES_EQUAL(1.0, normal->data()->contact[c].friction[0], 1e-12);
}

TEST_GROUP(ScenarioModelMismatch){};

TEST(ScenarioModelMismatch, MassScaleScalesTheTotalMassAndEveryInertia) {
  auto nominal = make("\n");
  auto heavy = make("mismatch mass 1.2\n");
  DOUBLES_EQUAL(1.2 * mj_getTotalmass(nominal->model()), mj_getTotalmass(heavy->model()), 1e-12);
  DOUBLES_EQUAL(1.2 * 33.312, mj_getTotalmass(heavy->model()), 1e-9);  // cassie-mjcf: 33.312 kg
  // mj_setConst refreshed the derived constants.
  DOUBLES_EQUAL(mj_getTotalmass(heavy->model()), heavy->model()->body_subtreemass[0], 1e-12);
  const int pelvis = mj_name2id(heavy->model(), mjOBJ_BODY, "cassie-pelvis");
  for (int k = 0; k < 3; ++k) {
    DOUBLES_EQUAL(1.2 * nominal->model()->body_inertia[3 * pelvis + k], heavy->model()->body_inertia[3 * pelvis + k], 1e-15);
    DOUBLES_EQUAL(nominal->model()->body_ipos[3 * pelvis + k], heavy->model()->body_ipos[3 * pelvis + k], 0.0);
  }
  // The simulator starts from the initial pose again.
  DOUBLES_EQUAL(1.01, heavy->pelvis_truth().p_WB_m[2], 1e-9);
}

TEST(ScenarioModelMismatch, SpringScaleScalesThePassiveSpringTorque) {
  auto soft = make("mismatch spring 0.8\n");
  mjModel* m = soft->model();
  mjData* d = soft->data();
  const int shin = mj_name2id(m, mjOBJ_JOINT, "left-shin");
  const int heel = mj_name2id(m, mjOBJ_JOINT, "right-heel-spring");
  mju_zero(d->qvel, m->nv);
  d->qpos[m->jnt_qposadr[shin]] = 0.01;
  d->qpos[m->jnt_qposadr[heel]] = -0.02;
  mj_forward(m, d);
  // springref 0: τ = −k (q − 0), k from the parameter table × 0.8.
  DOUBLES_EQUAL(-0.8 * cassie::kSpringsMujoco.shin_stiffness_Nm_per_rad * 0.01, d->qfrc_passive[m->jnt_dofadr[shin]], 1e-9);
  DOUBLES_EQUAL(0.8 * cassie::kSpringsMujoco.heel_stiffness_Nm_per_rad * 0.02, d->qfrc_passive[m->jnt_dofadr[heel]], 1e-9);
}

TEST(ScenarioModelMismatch, FrictionScaleScalesTheContactFriction) {
  auto slippery = make("mismatch friction 0.5\n");
  settle(*slippery, 0.05);
  CHECK(contacts_with_ground(*slippery) > 0);
  for (int c = 0; c < slippery->data()->ncon; ++c) {
    DOUBLES_EQUAL(0.5, slippery->data()->contact[c].friction[0], 1e-12);
    DOUBLES_EQUAL(0.5 * 0.005, slippery->data()->contact[c].friction[2], 1e-12);  // torsional
  }
}
