// The estimator stage on simulated robot data: MuJoCo Cassie held by the pelvis, pressed onto its
// feet, its joints stiffened by a PD on the motors (the test's stand-in for a standing
// controller), so both legs carry load through their springs. Frames go through the same
// conversion the robot's do (cassie_out_t → SensorFrame).
#include <cmath>
#include <cstdio>
#include <memory>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "firmware/estimator_stage.hpp"
#include "hal/cassie_udp/frame_conversion.hpp"
#include "host_sim/model/cassie_mjcf.hpp"
#include "host_sim/sim/cassie_sim.hpp"

#include "CppUTest/TestHarness.h"

namespace {

struct StandingRun {
  double speed_error_max_m_s = 0.0;
  double height_drift_m = 0.0;   // change of (estimate − truth) between 1 s and the end
  double grf_z_sum_N = 0.0, true_z_sum_N = 0.0;
  fw::Estimate estimate;
};

StandingRun run_standing(double seconds) {
  host_sim::SimOptions options;
  options.hold_pelvis = true;
  std::string error;
  auto sim = host_sim::CassieSim::create(host_sim::cassie_simulation_mjcf(), options, &error);
  if (!sim) FAIL(error.c_str());
  const double down[3] = {0.0, 0.0, -2000.0};
  sim->push(down, 100.0);

  double target[10];
  for (int s = 0; s < 2; ++s) {
    for (int m = 0; m < cassie::kNumMotorsPerLeg; ++m) {
      target[5 * s + m] = cassie::initial_leg_angle(s == 0 ? cassie::LegSide::kLeft : cassie::LegSide::kRight,
                                                    cassie::kLegActuators[m].joint);
    }
  }
  const double kp[5] = {800, 800, 800, 800, 60}, kd[5] = {10, 10, 10, 10, 1};

  fw::estimator_reset();
  fw::ImuAccumulator imu;
  StandingRun run;
  cassie_udp::CassieOut out;
  cassie_udp::CassieUserIn command{};
  hal::SensorFrame frame;
  double offset_at_1s = 0.0;
  bool have_offset = false;
  const int ticks = static_cast<int>(seconds * 2000);
  for (int k = 0; k < ticks; ++k) {
    sim->step(command, out);
    cassie_udp::to_sensor_frame(out, frame);
    frame.sequence = static_cast<uint32_t>(k + 1);
    frame.receive_time_us = static_cast<uint32_t>(std::llround(sim->time_s() * 1e6));
    for (int i = 0; i < 10; ++i) {
      command.torque[i] = kp[i % 5] * (target[i] - frame.drive[i].position_rad) - kd[i % 5] * frame.drive[i].velocity_rad_s;
    }
    fw::imu_accumulate(imu, frame.imu);
    if (k % 4 != 0) continue;
    fw::estimator_run(frame, imu, run.estimate);
    if (sim->time_s() < 0.5 || !run.estimate.valid) continue;
    const host_sim::PelvisTruth truth = sim->pelvis_truth();
    double e2 = 0.0;
    for (int i = 0; i < 3; ++i) e2 += std::pow(run.estimate.v_WB_W_m_s[i] - truth.v_WB_W_m_s[i], 2);
    run.speed_error_max_m_s = std::fmax(run.speed_error_max_m_s, std::sqrt(e2));
    const double offset = run.estimate.p_WB_m[2] - truth.p_WB_m[2];
    if (sim->time_s() >= 1.0) {
      if (!have_offset) offset_at_1s = offset;
      have_offset = true;
      run.height_drift_m = offset - offset_at_1s;
    }
  }
  double f[2][3];
  sim->foot_contact_forces(f);
  run.true_z_sum_N = f[0][2] + f[1][2];
  // The GRF estimate is in the pelvis frame; the pelvis is level here (held), so z is vertical.
  run.grf_z_sum_N = run.estimate.grf_B_N[0][2] + run.estimate.grf_B_N[1][2];
  return run;
}

}  // namespace

TEST_GROUP(EstimatorStage){};

TEST(EstimatorStage, EstimatesContactsLoadAndAStillPelvisOnSimulatedStanding) {
  const StandingRun run = run_standing(3.0);
  std::printf("\n  standing: GRF z %.1f N (MuJoCo %.1f N), axial %.1f / %.1f N, max speed error %.4f m/s, "
              "height drift %.4f m\n",
              run.grf_z_sum_N, run.true_z_sum_N, run.estimate.axial_force_N[0], run.estimate.axial_force_N[1],
              run.speed_error_max_m_s, run.height_drift_m);
  CHECK(run.estimate.valid);
  CHECK(run.estimate.contact[0]);
  CHECK(run.estimate.contact[1]);
  CHECK(run.true_z_sum_N > 150.0);  // the set-up really loads the legs
  // Quasi-static GRF from joint torques vs MuJoCo's contact force: the accuracy of the GRF itself
  // is tested in tests/algorithms/cassie; here the estimator must carry it through.
  DOUBLES_EQUAL(run.true_z_sum_N, run.grf_z_sum_N, 0.25 * run.true_z_sum_N);
  CHECK(run.speed_error_max_m_s < 0.05);
  CHECK(std::fabs(run.height_drift_m) < 0.01);
  UNSIGNED_LONGS_EQUAL(0, fw::estimator_stats().divergences);
}
