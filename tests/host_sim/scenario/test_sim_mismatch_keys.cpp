// The simulator-mismatch keys of the scenario format (scenario.hpp, docs/simulation.md): parsed
// into the scenario, carried into the simulator options, and rejected outside their physical range.
#include <string>

#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/scenario_setup.hpp"

#include "CppUTest/TestHarness.h"

namespace {

bool parses(const std::string& text, host_sim::Scenario* scenario = nullptr, std::string* error = nullptr) {
  host_sim::Scenario local;
  std::string local_error;
  return host_sim::parse_scenario(text, "t.scn", scenario != nullptr ? scenario : &local,
                                  error != nullptr ? error : &local_error);
}

}  // namespace

TEST_GROUP(SimMismatchKeys){};

TEST(SimMismatchKeys, ParsesEveryKeyAndCarriesTheTimeOnesIntoTheSimulatorOptions) {
  host_sim::Scenario s;
  std::string error;
  CHECK_TEXT(parses("hold_pelvis on\nhold_mode slide\nhold_release 1.5\njoint_damping_scale 0.5\n"
                    "armature_scale 1.5\nachilles_stiffness_scale 0.5\ncontact_solref 0.01 0.9\n"
                    "contact_solimp 0.7 0.9 0.001 0.4 3\ncontact_cone elliptic\ncontact_solver cg\n"
                    "actuation_delay_ms 1\nsensor_delay_steps 1\n",
                    &s, &error),
             error.c_str());
  CHECK(s.hold_slide);
  DOUBLES_EQUAL(1.5, s.hold_release_s, 0.0);
  DOUBLES_EQUAL(0.5, s.mismatch.damping_scale, 0.0);
  DOUBLES_EQUAL(1.5, s.mismatch.armature_scale, 0.0);
  DOUBLES_EQUAL(0.5, s.mismatch.achilles_stiffness_scale, 0.0);
  DOUBLES_EQUAL(0.01, s.mismatch.contact_solref[0], 0.0);
  DOUBLES_EQUAL(0.9, s.mismatch.contact_solref[1], 0.0);
  DOUBLES_EQUAL(3.0, s.mismatch.contact_solimp[4], 0.0);
  LONGS_EQUAL(1, s.mismatch.contact_cone);
  LONGS_EQUAL(1, s.mismatch.contact_solver);
  LONGS_EQUAL(2, s.mismatch.actuation_delay_steps);
  LONGS_EQUAL(1, s.mismatch.sensor_delay_steps);
  host_sim::ScenarioSimSetup setup;
  CHECK(host_sim::scenario_sim_setup(s, &setup, &error));
  CHECK(setup.sim.hold_mode == host_sim::HoldMode::kSlide);
  DOUBLES_EQUAL(1.5, setup.sim.hold_release_s, 0.0);
  LONGS_EQUAL(2, setup.sim.actuation_delay_steps);
  LONGS_EQUAL(1, setup.sim.sensor_delay_steps);
  // solimp's optional mid and power default to MuJoCo's.
  host_sim::Scenario t;
  CHECK(parses("contact_solimp 0.9 0.95 0.001\n", &t));
  DOUBLES_EQUAL(0.5, t.mismatch.contact_solimp[3], 0.0);
  DOUBLES_EQUAL(2.0, t.mismatch.contact_solimp[4], 0.0);
}

TEST(SimMismatchKeys, DefaultsAreTheSimulatorsOwn) {
  host_sim::Scenario s;
  CHECK(parses("", &s));
  LONGS_EQUAL(cassie::kMotorTorqueDelaySamples, s.mismatch.actuation_delay_steps);
  LONGS_EQUAL(0, s.mismatch.sensor_delay_steps);
  CHECK(!s.hold_slide);
  CHECK(s.hold_release_s < 0.0);
  CHECK(s.mismatch.contact_cone < 0 && s.mismatch.contact_solver < 0 && s.mismatch.contact_solref[0] < 0.0);
}

TEST(SimMismatchKeys, RejectsValuesOutsideTheirPhysicalRange) {
  const char* bad[] = {
      "hold_mode rigid",
      "hold_release -1",
      "joint_damping_scale -0.1",
      "joint_damping_scale 6",
      "armature_scale -1",
      "achilles_stiffness_scale 0",
      "achilles_stiffness_scale 30",      // timeconst below MuJoCo's 2-timestep limit
      "contact_solref 0.0005 1",          // likewise
      "contact_solref 0.02 0",
      "contact_solimp 0.95 0.9 0.001",    // dmin > dmax
      "contact_solimp 0.9 1.0 0.001",
      "contact_solimp 0.9 0.95 0",
      "contact_solimp 0.9 0.95 0.001 0.5 0.5",
      "contact_cone round",
      "contact_solver gauss",
      "actuation_delay_ms 1.2",           // not a whole number of 0.5 ms steps
      "actuation_delay_ms 11",
      "actuation_delay_ms -0.5",
      "sensor_delay_steps 11",
      "sensor_delay_steps 1.5",
      "contact_solref 0.02",
      "sensor_delay_steps",
  };
  for (const char* line : bad) {
    std::string error;
    CHECK_TEXT(!parses(line, nullptr, &error), line);
    CHECK_TEXT(error.find("t.scn:1:") == 0, (std::string(line) + " -> " + error).c_str());
  }
}
