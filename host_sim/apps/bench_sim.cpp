// `make bench`: one 0.5 ms step of the host simulator with robot-like sensing (drive models,
// encoders, IMU noise) — 500 / (µs per step) is the real-time factor on one core.
#include <memory>

#include "host_sim/bench/bench_harness.hpp"
#include "host_sim/model/cassie_mjcf.hpp"
#include "host_sim/sim/cassie_sim.hpp"

namespace {

std::unique_ptr<host_sim::CassieSim> g_sim;
cassie_udp::CassieOut g_out;
const cassie_udp::CassieUserIn g_command{};
int g_steps = 0;

void sim_step_held() {
  if (++g_steps % 20000 == 0) g_sim->reset();  // stay in the same regime however long it runs
  g_sim->step(g_command, g_out);
  bench::keep(g_out.left_leg.knee_drive.position);
}

const bench::Case kCases[] = {
    {"sim.step_with_sensing_held_pelvis", sim_step_held},
};

}  // namespace

int main(int argc, char** argv) {
  host_sim::SimOptions options;
  options.hold_pelvis = true;
  options.imu.gyro_noise_density_rad_s_sqrtHz = 6.1e-5;
  options.imu.accel_noise_density_m_s2_sqrtHz = 1.4e-3;
  std::string error;
  g_sim = host_sim::CassieSim::create(host_sim::cassie_simulation_mjcf(), options, &error);
  if (!g_sim) return 1;
  return bench::run(argc, argv, kCases, 1);
}
