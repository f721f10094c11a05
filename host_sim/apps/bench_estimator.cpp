// `make bench`: one estimator tick (the 500 Hz task's work: both legs' front end + EKF propagate
// and update) on frames of the simulated robot standing, and the EKF with the drift-bound QP
// active on every update.
#include <cmath>
#include <memory>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "firmware/estimator_stage.hpp"
#include "hal/cassie_udp/frame_conversion.hpp"
#include "host_sim/bench/bench_harness.hpp"
#include "host_sim/model/cassie_mjcf.hpp"
#include "host_sim/sim/cassie_sim.hpp"

namespace {

constexpr int kFrames = 400;
hal::SensorFrame g_frames[kFrames];
int g_next = 0;
fw::Estimate g_estimate;

// Frames of the held robot pressed onto its feet with stiff joints (as tests/firmware/
// test_estimator_stage.cpp), every 4th 2 kHz frame.
bool record_frames() {
  host_sim::SimOptions options;
  options.hold_pelvis = true;
  std::string error;
  auto sim = host_sim::CassieSim::create(host_sim::cassie_simulation_mjcf(), options, &error);
  if (!sim) return false;
  const double down[3] = {0.0, 0.0, -2000.0};
  sim->push(down, 100.0);
  cassie_udp::CassieOut out;
  cassie_udp::CassieUserIn command{};
  hal::SensorFrame frame;
  for (int k = 0, recorded = 0; recorded < kFrames; ++k) {
    sim->step(command, out);
    cassie_udp::to_sensor_frame(out, frame);
    frame.receive_time_us = static_cast<uint32_t>(std::llround(sim->time_s() * 1e6));
    frame.source_tick = static_cast<uint32_t>(k + 1);
    for (int i = 0; i < 10; ++i) {
      const double target = cassie::initial_leg_angle(i < 5 ? cassie::LegSide::kLeft : cassie::LegSide::kRight,
                                                      cassie::kLegActuators[i % 5].joint);
      const double kp = i % 5 == 4 ? 60.0 : 800.0;
      command.torque[i] = kp * (target - frame.drive[i].position_rad) - 10.0 * frame.drive[i].velocity_rad_s;
    }
    if (k >= 2000 && k % 4 == 0) g_frames[recorded++] = frame;  // after 1 s of settling
  }
  return true;
}

void estimator_tick() {
  fw::ImuAccumulator imu;
  const hal::SensorFrame& frame = g_frames[g_next];
  g_next = (g_next + 1) % kFrames;
  if (g_next == 0) fw::estimator_reset();  // keep time monotonic across the replayed sequence
  fw::imu_accumulate(imu, frame.imu);
  fw::estimator_run(frame, imu, g_estimate);
  bench::keep(g_estimate.v_WB_W_m_s[0]);
}

const bench::Case kCases[] = {
    {"estimator.tick_standing", estimator_tick},
};

}  // namespace

int main(int argc, char** argv) {
  if (!record_frames()) return 1;
  for (int i = 0; i < kFrames; ++i) estimator_tick();  // converge before measuring
  return bench::run(argc, argv, kCases, 1);
}
