#pragma once
// Builds the simulator a scenario describes: the MJCF with its terrain, the simulator options
// (hold, IMU noise, seed), then, on the compiled model, the heightfield and the model mismatch.
//
//   ScenarioSimSetup setup;  scenario_sim_setup(scenario, &setup, &error);
//   auto sim = CassieSim::create(setup.mjcf, setup.sim, &error);   // or the host backend
//   prepare_scenario_sim(scenario, *sim, &error);                  // heightfield, mismatch, reset
#include <memory>
#include <string>

#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/cassie_sim.hpp"

namespace host_sim {

struct ScenarioSimSetup {
  std::string mjcf;
  SimOptions sim;
};

bool scenario_sim_setup(const Scenario& scenario, ScenarioSimSetup* setup, std::string* error);

// Heightfield data and model mismatch on the compiled model, then CassieSim::reset().
bool prepare_scenario_sim(const Scenario& scenario, CassieSim& sim, std::string* error);

// Both of the above and CassieSim::create.
std::unique_ptr<CassieSim> create_scenario_sim(const Scenario& scenario, std::string* error);

}  // namespace host_sim
