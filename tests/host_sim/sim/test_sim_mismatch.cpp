// Simulator mismatch (docs/simulation.md, "Simulator mismatch"): each option really changes the
// simulation — the delay lines shift what is applied and reported by whole steps, the model scales
// land in the compiled mjModel, the slide hold holds and lets go.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "host_sim/model/cassie_mjcf.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/scenario_setup.hpp"
#include "host_sim/sim/cassie_sim.hpp"

#include "CppUTest/TestHarness.h"

namespace {

std::unique_ptr<host_sim::CassieSim> make_sim(const host_sim::SimOptions& options) {
  std::string error;
  auto sim = host_sim::CassieSim::create(host_sim::cassie_simulation_mjcf(), options, &error);
  CHECK_TEXT(sim != nullptr, error.c_str());
  return sim;
}

std::unique_ptr<host_sim::CassieSim> make_scenario_sim(const std::string& text) {
  host_sim::Scenario scenario;
  std::string error;
  CHECK_TEXT(host_sim::parse_scenario(text, "test", &scenario, &error), error.c_str());
  auto sim = host_sim::create_scenario_sim(scenario, &error);
  CHECK_TEXT(sim != nullptr, error.c_str());
  return sim;
}

// The step at which a one-step 20 N·m knee command shows up as measured (= applied) torque.
int torque_arrival_step(int delay_steps) {
  host_sim::SimOptions options;
  options.hold_pelvis = true;
  options.actuation_delay_steps = delay_steps;
  auto sim = make_sim(options);
  cassie_udp::CassieOut out;
  int arrival = -1;
  for (int k = 0; k < 30; ++k) {
    cassie_udp::CassieUserIn command{};
    if (k == 0) command.torque[3] = 20.0;  // left knee
    sim->step(command, out);
    const double measured = out.left_leg.knee_drive.torque;
    if (std::fabs(measured - 20.0) < 1e-9) {
      CHECK(arrival < 0);  // exactly once
      arrival = k;
    } else {
      DOUBLES_EQUAL(0.0, measured, 1e-9);
    }
  }
  return arrival;
}

}  // namespace

TEST_GROUP(SimMismatch){};

TEST(SimMismatch, ActuationDelayShiftsTheAppliedTorqueByItsSteps) {
  LONGS_EQUAL(0, torque_arrival_step(0));
  LONGS_EQUAL(2, torque_arrival_step(2));  // 1 ms
  LONGS_EQUAL(6, torque_arrival_step(6));  // 3 ms, Agility's simulator (the default)
  LONGS_EQUAL(6, torque_arrival_step(host_sim::SimOptions{}.actuation_delay_steps));
  // From a scenario key.
  auto sim = make_scenario_sim("actuation_delay_ms 1.5\nhold_pelvis on\n");
  LONGS_EQUAL(3, sim->options().actuation_delay_steps);
}

TEST(SimMismatch, SensorDelayReportsTheFrameOfNStepsBefore) {
  host_sim::SimOptions plain_options, late_options;
  plain_options.hold_pelvis = late_options.hold_pelvis = true;
  late_options.sensor_delay_steps = 1;
  auto plain = make_sim(plain_options);
  auto late = make_sim(late_options);
  cassie_udp::CassieOut previous, out_plain, out_late;
  for (int k = 0; k < 200; ++k) {
    cassie_udp::CassieUserIn command{};
    command.torque[2] = 30.0 * std::sin(0.05 * k);  // move something
    plain->step(command, out_plain);
    late->step(command, out_late);
    if (k > 0) {
      for (int i = 0; i < 3; ++i) {
        DOUBLES_EQUAL(previous.pelvis.vector_nav.linear_acceleration[i],
                      out_late.pelvis.vector_nav.linear_acceleration[i], 0.0);
      }
      DOUBLES_EQUAL(previous.left_leg.hip_pitch_drive.position, out_late.left_leg.hip_pitch_drive.position, 0.0);
      DOUBLES_EQUAL(previous.left_leg.hip_pitch_drive.torque, out_late.left_leg.hip_pitch_drive.torque, 0.0);
    }
    previous = out_plain;
  }
  // The motion is real: the delayed and the fresh frame differ.
  CHECK(out_late.left_leg.hip_pitch_drive.position != out_plain.left_leg.hip_pitch_drive.position);
}

TEST(SimMismatch, ModelScalesLandInTheCompiledModel) {
  auto base = make_scenario_sim("");
  auto varied = make_scenario_sim(
      "joint_damping_scale 1.5\narmature_scale 0.5\nachilles_stiffness_scale 4\n"
      "contact_solref 0.02 0.7\ncontact_solimp 0.8 0.95 0.002\ncontact_cone elliptic\ncontact_solver newton\n");
  const mjModel* m0 = base->model();
  const mjModel* m1 = varied->model();
  const int pelvis = mj_name2id(m0, mjOBJ_BODY, "cassie-pelvis");
  int scaled = 0;
  for (int v = 0; v < m0->nv; ++v) {
    if (m0->dof_bodyid[v] == pelvis) {
      DOUBLES_EQUAL(m0->dof_damping[v], m1->dof_damping[v], 0.0);
      DOUBLES_EQUAL(m0->dof_armature[v], m1->dof_armature[v], 0.0);
      continue;
    }
    DOUBLES_EQUAL(1.5 * m0->dof_damping[v], m1->dof_damping[v], 1e-12);
    DOUBLES_EQUAL(0.5 * m0->dof_armature[v], m1->dof_armature[v], 1e-12);
    if (m0->dof_damping[v] > 0.0) ++scaled;
  }
  CHECK(scaled >= 10);  // at least the motor joints carry damping
  for (const char* name : {"left-achilles-rod-eq", "right-achilles-rod-eq"}) {
    const int e = mj_name2id(m0, mjOBJ_EQUALITY, name);
    CHECK(e >= 0);
    DOUBLES_EQUAL(0.5 * m0->eq_solref[mjNREF * e], m1->eq_solref[mjNREF * e], 1e-15);  // stiffness × 4
    DOUBLES_EQUAL(m0->eq_solref[mjNREF * e + 1], m1->eq_solref[mjNREF * e + 1], 0.0);
  }
  for (int g = 0; g < m1->ngeom; ++g) {
    DOUBLES_EQUAL(0.02, m1->geom_solref[mjNREF * g], 0.0);
    DOUBLES_EQUAL(0.7, m1->geom_solref[mjNREF * g + 1], 0.0);
    DOUBLES_EQUAL(0.8, m1->geom_solimp[mjNIMP * g], 0.0);
    DOUBLES_EQUAL(0.002, m1->geom_solimp[mjNIMP * g + 2], 0.0);
  }
  LONGS_EQUAL(mjCONE_ELLIPTIC, m1->opt.cone);
  LONGS_EQUAL(mjSOL_NEWTON, m1->opt.solver);
  CHECK(m0->opt.cone != mjCONE_ELLIPTIC);
  CHECK(m0->opt.solver != mjSOL_NEWTON);
}

// A softer contact lets the collapsing robot (zero torque, unheld) sink deeper into the floor:
// the key acts on the physics, not only on the numbers.
TEST(SimMismatch, SofterContactSinksDeeper) {
  auto deepest = [](const std::string& extra) {
    auto sim = make_scenario_sim(extra);
    cassie_udp::CassieOut out;
    double deepest_m = 0.0;
    for (int k = 0; k < 2000; ++k) {
      sim->step(cassie_udp::CassieUserIn{}, out);
      for (int c = 0; c < sim->data()->ncon; ++c) deepest_m = std::fmin(deepest_m, sim->data()->contact[c].dist);
    }
    return -deepest_m;
  };
  const double model = deepest("");
  const double soft = deepest("contact_solref 0.05 1\n");
  std::printf("\n  deepest contact penetration in 1 s of collapse: model contact %.4f m, solref 0.05 s %.4f m\n",
              model, soft);
  CHECK(soft > 2.0 * model);
}

// Slide hold (cassiesim -h on cassie.xml's base joints) holds the pelvis against a push, then lets
// go at hold_release; the spring hold does the same through an external force.
TEST(SimMismatch, SlideHoldHoldsAndReleases) {
  for (const char* mode : {"slide", "spring"}) {
    auto sim = make_scenario_sim(std::string("hold_pelvis on\nhold_mode ") + mode + "\nhold_release 0.3\n");
    const double z0 = sim->pelvis_truth().p_WB_m[2];
    const int slide_z = mj_name2id(sim->model(), mjOBJ_JOINT, "pelvis-z");
    cassie_udp::CassieOut out;
    double z_held_min = z0;
    for (int k = 0; k < 580; ++k) {  // 0.29 s, zero torque: the legs give way, the hold carries
      sim->step(cassie_udp::CassieUserIn{}, out);
      z_held_min = std::fmin(z_held_min, sim->pelvis_truth().p_WB_m[2]);
    }
    CHECK(sim->holding());
    if (std::string(mode) == "slide") DOUBLES_EQUAL(1e5, sim->model()->jnt_stiffness[slide_z], 0.0);
    for (int k = 0; k < 1420; ++k) sim->step(cassie_udp::CassieUserIn{}, out);  // to 1.0 s, released
    const double z_end = sim->pelvis_truth().p_WB_m[2];
    std::printf("\n  %s hold: pelvis z %.3f m, lowest while held %.3f m, 0.7 s after release %.3f m\n", mode, z0,
                z_held_min, z_end);
    CHECK(z0 - z_held_min < 0.02);
    CHECK(z0 - z_end > 0.1);
    CHECK(!sim->holding());
    DOUBLES_EQUAL(0.0, sim->model()->jnt_stiffness[slide_z], 0.0);
  }
}
