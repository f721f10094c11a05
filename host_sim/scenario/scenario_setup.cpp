#include "host_sim/scenario/scenario_setup.hpp"

#include "algorithms/cassie/cassie_sensing.hpp"
#include "host_sim/model/cassie_mjcf.hpp"
#include "host_sim/scenario/model_mismatch.hpp"
#include "host_sim/scenario/terrain.hpp"

namespace host_sim {

bool scenario_sim_setup(const Scenario& scenario, ScenarioSimSetup* setup, std::string* error) {
  setup->mjcf = apply_terrain_to_mjcf(cassie_simulation_mjcf(), scenario.terrain, error);
  if (setup->mjcf.empty()) return false;
  setup->sim = SimOptions{};
  setup->sim.hold_pelvis = scenario.hold_pelvis;
  setup->sim.seed = scenario.seed;
  setup->sim.hold_mode = scenario.hold_slide ? HoldMode::kSlide : HoldMode::kSpring;
  setup->sim.hold_release_s = scenario.hold_release_s;
  setup->sim.actuation_delay_steps = scenario.mismatch.actuation_delay_steps;
  setup->sim.sensor_delay_steps = scenario.mismatch.sensor_delay_steps;
  if (scenario.imu_noise) {
    setup->sim.imu.gyro_noise_density_rad_s_sqrtHz = cassie::kGyroNoiseDensity_rad_s_sqrtHz;
    setup->sim.imu.accel_noise_density_m_s2_sqrtHz = cassie::kAccelNoiseDensity_m_s2_sqrtHz;
  }
  return true;
}

bool prepare_scenario_sim(const Scenario& scenario, CassieSim& sim, std::string* error) {
  if (!fill_terrain_heightfield(sim.model(), scenario.terrain, scenario.seed)) {
    if (error) *error = "scenario: the model has no rough-terrain heightfield";
    return false;
  }
  if (!apply_model_mismatch(sim.model(), sim.data(), scenario.mismatch)) {
    if (error) *error = "scenario: the model lacks the shin/heel-spring joints, achilles loops or pelvis";
    return false;
  }
  sim.reset();
  return true;
}

std::unique_ptr<CassieSim> create_scenario_sim(const Scenario& scenario, std::string* error) {
  ScenarioSimSetup setup;
  if (!scenario_sim_setup(scenario, &setup, error)) return nullptr;
  std::unique_ptr<CassieSim> sim = CassieSim::create(setup.mjcf, setup.sim, error);
  if (!sim || !prepare_scenario_sim(scenario, *sim, error)) return nullptr;
  return sim;
}

}  // namespace host_sim
