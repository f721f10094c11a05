// Generated MJCF: all three models compile in MuJoCo 2.2.2 with total mass 33.312 kg; the
// simulation model reproduces the facts file's compiled sizes, body poses (quaternions), connect
// data, actuators and the whole-robot COM at the initial pose; the reduced models' joint order is
// the firmware's q layout.
#include <cmath>
#include <string>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "tests/algorithms/cassie/cassie_mujoco_models.hpp"

#include "CppUTest/TestHarness.h"

using namespace cassie;
using cassie_test::Model;

TEST_GROUP(CassieMjcf){};

TEST(CassieMjcf, AllModelsLoadWithTotalMass33312Grams) {
  for (Model which : {Model::kSimulation, Model::kFullReduced, Model::kSimpleReduced}) {
    const mjModel* m = cassie_test::model(which);
    CHECK(m != nullptr);
    DOUBLES_EQUAL(33.312, mj_getTotalmass(const_cast<mjModel*>(m)), 0.01);
    DOUBLES_EQUAL(33.312, mj_getTotalmass(const_cast<mjModel*>(m)), 1e-9);
  }
}

TEST(CassieMjcf, SimulationModelSizesMatchFacts) {
  const mjModel* m = cassie_test::model(Model::kSimulation);
  CHECK_EQUAL(35, m->nq);
  CHECK_EQUAL(32, m->nv);
  CHECK_EQUAL(10, m->nu);
  CHECK_EQUAL(26, m->nbody);
  CHECK_EQUAL(26, m->njnt);
  CHECK_EQUAL(4, m->neq);
  CHECK_EQUAL(20, m->nsensor);
  CHECK_EQUAL(29, m->nsensordata);
  DOUBLES_EQUAL(0.0005, m->opt.timestep, 0.0);
  CHECK_EQUAL(mjSOL_PGS, m->opt.solver);
  CHECK_EQUAL(50, m->opt.iterations);
}

TEST(CassieMjcf, SimulationModelBodyQuaternionsMatchFactsCompiledTable) {
  // facts "Compiled bodies" quat column (6 digits), a few representative rows incl. right leg.
  struct Row {
    const char* body;
    double q[4];
  };
  const Row rows[] = {{"left-hip-pitch", {-0.5, -0.5, -0.5, 0.5}},
                      {"left-achilles-rod", {0.946514, -0.014507, 0.042981, -0.319458}},
                      {"left-heel-spring", {0.209355, 0.010861, -0.037556, 0.977058}},
                      {"right-achilles-rod", {0.946514, 0.014507, -0.042981, -0.319458}},
                      {"right-heel-spring", {0.209355, -0.010861, 0.037556, 0.977058}},
                      {"right-tarsus", {0.874620, 0, 0, 0.484810}}};
  const mjModel* m = cassie_test::model(Model::kSimulation);
  for (const Row& r : rows) {
    const int b = mj_name2id(m, mjOBJ_BODY, r.body);
    CHECK(b >= 0);
    const double sign = m->body_quat[4 * b] * r.q[0] >= 0 ? 1.0 : -1.0;
    for (int k = 0; k < 4; ++k) DOUBLES_EQUAL(r.q[k], sign * m->body_quat[4 * b + k], 1e-6);
  }
}

TEST(CassieMjcf, SimulationModelConnectDataMatchesFacts) {
  // facts "Closed kinematic loops": eq 0..3 = left plantar, left achilles, right plantar, right achilles.
  const double expected[4][6] = {{0.35012, 0, 0, 0.055120, 0.006000, 0.014840},
                                 {0.5012, 0, 0, 0.119434, -0.008663, -0.001568},
                                 {0.35012, 0, 0, 0.055120, 0.006000, -0.014840},
                                 {0.5012, 0, 0, 0.119434, -0.008663, 0.001568}};
  const mjModel* m = cassie_test::model(Model::kSimulation);
  for (int e = 0; e < 4; ++e) {
    CHECK_EQUAL(mjEQ_CONNECT, m->eq_type[e]);
    for (int k = 0; k < 6; ++k) DOUBLES_EQUAL(expected[e][k], m->eq_data[mjNEQDATA * e + k], 1e-6);
    DOUBLES_EQUAL(0.005, m->eq_solref[mjNREF * e], 0.0);
  }
}

TEST(CassieMjcf, SimulationModelComAtInitialPoseMatchesFacts) {
  const mjModel* m = cassie_test::model(Model::kSimulation);
  mjData* d = mj_makeData(m);
  for (LegSide side : {LegSide::kLeft, LegSide::kRight}) {
    const SimLegConfiguration c = initial_configuration(side);
    const double values[] = {c.hip_roll_rad, c.hip_yaw_rad, c.hip_pitch_rad, c.knee_rad, c.shin_rad, c.tarsus_rad,
                             c.heel_spring_rad, c.foot_crank_rad, c.plantar_rod_rad, c.foot_rad};
    const char* names[] = {"hip-roll", "hip-yaw", "hip-pitch", "knee", "shin", "tarsus", "heel-spring",
                           "foot-crank", "plantar-rod", "foot"};
    for (int k = 0; k < 10; ++k) {
      d->qpos[m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, cassie_test::leg_name(side, names[k]).c_str())]] = values[k];
    }
    const int a = m->jnt_qposadr[mj_name2id(m, mjOBJ_JOINT, cassie_test::leg_name(side, "achilles-rod").c_str())];
    d->qpos[a] = c.achilles.w;
    d->qpos[a + 1] = c.achilles.x;
    d->qpos[a + 2] = c.achilles.y;
    d->qpos[a + 3] = c.achilles.z;
  }
  mj_kinematics(m, d);
  mj_comPos(m, d);
  // facts: whole-robot COM (−0.0175, 0.0001, 0.8815), foot origins (−0.020, ±0.1348, 0.0607)
  DOUBLES_EQUAL(-0.0175, d->subtree_com[3], 5e-5);
  DOUBLES_EQUAL(0.0001, d->subtree_com[4], 5e-5);
  DOUBLES_EQUAL(0.8815, d->subtree_com[5], 5e-5);
  const int foot = mj_name2id(m, mjOBJ_BODY, "right-foot");
  DOUBLES_EQUAL(-0.020, d->xpos[3 * foot], 5e-4);
  DOUBLES_EQUAL(-0.1348, d->xpos[3 * foot + 1], 5e-4);
  DOUBLES_EQUAL(0.0607, d->xpos[3 * foot + 2], 5e-4);
  mj_deleteData(d);
}

TEST(CassieMjcf, SimulationModelActuatorsMatchFacts) {
  const mjModel* m = cassie_test::model(Model::kSimulation);
  const double gear[5] = {25, 25, 16, 16, 50};
  const double ctrl[5] = {4.5, 4.5, 12.2, 12.2, 0.9};
  for (int i = 0; i < 10; ++i) {
    DOUBLES_EQUAL(gear[i % 5], m->actuator_gear[6 * i], 0.0);
    DOUBLES_EQUAL(ctrl[i % 5], m->actuator_ctrlrange[2 * i + 1], 0.0);
    DOUBLES_EQUAL(-ctrl[i % 5], m->actuator_ctrlrange[2 * i], 0.0);
  }
  CHECK_EQUAL(0, std::string(mj_id2name(m, mjOBJ_ACTUATOR, 4)).compare("left-foot"));
  CHECK_EQUAL(0, std::string(mj_id2name(m, mjOBJ_ACTUATOR, 5)).compare("right-hip-roll"));
}

TEST(CassieMjcf, ReducedModelJointOrderIsFirmwareLayout) {
  const mjModel* full = cassie_test::model(Model::kFullReduced);
  CHECK_EQUAL(kFullNq, full->nq);
  CHECK_EQUAL(kFullNv, full->nv);
  for (LegSide s : {LegSide::kLeft, LegSide::kRight}) {
    for (int j = 0; j < kNumLegJoints; ++j) {
      CHECK_EQUAL(q_index(s, static_cast<LegJoint>(j)), cassie_test::joint_qpos(full, s, static_cast<LegJoint>(j)));
      CHECK_EQUAL(v_index(s, static_cast<LegJoint>(j)), cassie_test::joint_dof(full, s, static_cast<LegJoint>(j)));
    }
  }
  const mjModel* simple = cassie_test::model(Model::kSimpleReduced);
  CHECK_EQUAL(kSimpleNq, simple->nq);
  CHECK_EQUAL(kSimpleNv, simple->nv);
  for (LegSide s : {LegSide::kLeft, LegSide::kRight}) {
    for (int j = 0; j < kNumSimpleLegJoints; ++j) {
      const int adr = cassie_test::joint_qpos(simple, s, kSimpleToFull[j]);
      CHECK_EQUAL(kSimpleQLegStart[static_cast<int>(s)] + j, adr);
    }
  }
  CHECK_EQUAL(0, full->neq);
  CHECK_EQUAL(0, simple->neq);
}

TEST(CassieMjcf, SpringConfigurationReachesTheModel) {
  host_sim::CassieMjcfOptions o;
  o.springs = kSpringsReherHardware;
  char error[1000] = "";
  mjModel* m = host_sim::load_mjcf_string(host_sim::cassie_simulation_mjcf(o), error, sizeof error);
  CHECK(m != nullptr);
  DOUBLES_EQUAL(2300.0, m->jnt_stiffness[mj_name2id(m, mjOBJ_JOINT, "left-shin")], 0.0);
  DOUBLES_EQUAL(2000.0, m->jnt_stiffness[mj_name2id(m, mjOBJ_JOINT, "right-heel-spring")], 0.0);
  mj_deleteModel(m);
}

TEST(CassieMjcf, LoaderReportsInvalidXml) {
  char error[1000] = "";
  mjModel* m = host_sim::load_mjcf_string("<mujoco><worldbody><body></mujoco>", error, sizeof error);
  CHECK(m == nullptr);
  CHECK(error[0] != '\0');
}
