// The estimator stage on simulated robot data: MuJoCo Cassie held by the pelvis, pressed onto its
// feet, its joints stiffened by a PD on the motors (the test's stand-in for a standing
// controller), so both legs carry load through their springs. Frames go through the same
// conversion the robot's do (cassie_out_t → SensorFrame).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <memory>
#include <vector>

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
    frame.source_tick = static_cast<uint32_t>(k + 1);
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

namespace {

// Frames of the held, pressed-down robot of run_standing, pushed sideways and fore-aft from 0.5 s
// so that the pelvis moves and tilts (the spring hold lets it), with the simulator's truth.
struct Recording {
  std::vector<hal::SensorFrame> frames;
  std::vector<host_sim::PelvisTruth> truth;  // state each frame describes
};

const Recording& moving_recording() {
  static Recording rec;
  if (!rec.frames.empty()) return rec;
  host_sim::SimOptions options;
  options.hold_pelvis = true;
  std::string error;
  auto sim = host_sim::CassieSim::create(host_sim::cassie_simulation_mjcf(), options, &error);
  if (!sim) FAIL(error.c_str());
  double target[10];
  for (int i = 0; i < 10; ++i) {
    target[i] = cassie::initial_leg_angle(i < 5 ? cassie::LegSide::kLeft : cassie::LegSide::kRight,
                                          cassie::kLegActuators[i % 5].joint);
  }
  cassie_udp::CassieOut out;
  cassie_udp::CassieUserIn command{};
  hal::SensorFrame frame;
  const int ticks = 4000;  // 2 s
  for (int k = 0; k < ticks; ++k) {
    const double t = k * 5e-4;
    // −2000 N down throughout; from 0.5 s a 3 Hz lateral / 2 Hz fore-aft shove of ±3 kN
    // (≈ ±3 cm of the 1e5 N/m hold) that also rocks the pelvis through the legs.
    const double f[3] = {t < 0.5 ? 0.0 : 3000.0 * std::sin(2 * M_PI * 2.0 * t),
                         t < 0.5 ? 0.0 : 3000.0 * std::sin(2 * M_PI * 3.0 * t), -2000.0};
    sim->push(f, 1e-3);
    rec.truth.push_back(sim->pelvis_truth());
    sim->step(command, out);
    cassie_udp::to_sensor_frame(out, frame);
    frame.sequence = static_cast<uint32_t>(k + 1);
    frame.source_tick = static_cast<uint32_t>(k + 1);
    for (int i = 0; i < 10; ++i) {
      const double kp = i % 5 == 4 ? 60.0 : 800.0;
      command.torque[i] = kp * (target[i] - frame.drive[i].position_rad) - 10.0 * frame.drive[i].velocity_rad_s;
    }
    rec.frames.push_back(frame);
  }
  return rec;
}

struct ReplayResult {
  std::vector<fw::Estimate> estimates;  // one per estimator run (every 4th tick)
  double velocity_rms_m_s = 0.0;        // against the truth, from 0.5 s
  uint32_t runs = 0;
};

// Runs the estimator as the firmware does (accumulate every accepted frame, run every 4th tick on
// the newest), with the frames' arrival times `time_us(k)` and frames for which `lost(k)` is true
// withheld.
template <typename TimeFn, typename LostFn>
ReplayResult replay(const Recording& rec, TimeFn time_us, LostFn lost, bool tick_from_arrival = false) {
  fw::estimator_reset();
  fw::ImuAccumulator imu;
  ReplayResult r;
  hal::SensorFrame latest;
  size_t latest_k = 0;
  bool have = false;
  double e2 = 0.0;
  int n = 0;
  for (size_t k = 0; k < rec.frames.size(); ++k) {
    if (!lost(k)) {
      latest = rec.frames[k];
      latest_k = k;
      latest.receive_time_us = time_us(k);
      // The old clock, for comparison: Δt from the arrival times.
      if (tick_from_arrival) latest.source_tick = static_cast<uint32_t>(std::llround(latest.receive_time_us / 500.0));
      fw::imu_accumulate(imu, latest.imu);
      have = true;
    }
    if (k % 4 != 0 || !have) continue;
    fw::Estimate e;
    if (fw::estimator_run(latest, imu, e) != fw::EstimatorResult::kOk) continue;
    r.estimates.push_back(e);
    ++r.runs;
    const host_sim::PelvisTruth& t = rec.truth[latest_k];
    if (k < 1000) continue;
    for (int i = 0; i < 3; ++i) e2 += std::pow(e.v_WB_W_m_s[i] - t.v_WB_W_m_s[i], 2);
    ++n;
  }
  r.velocity_rms_m_s = std::sqrt(e2 / std::max(n, 1));
  return r;
}

bool never_lost(size_t) { return false; }

}  // namespace

// The estimator's time step comes from the frames' source ticks: the same frames arriving at a
// third, at the nominal and at 3.7 times real-time speed, with ±200 µs jitter, give bit-identical
// estimates (with the old receive-time Δt they differed by the speed ratio in every integration).
TEST(EstimatorStage, SameFramesAtDifferentWallClockRatesGiveTheSameEstimate) {
  const Recording& rec = moving_recording();
  const ReplayResult nominal = replay(rec, [](size_t k) { return static_cast<uint32_t>(500 * k); }, never_lost);
  const ReplayResult slow = replay(rec, [](size_t k) { return static_cast<uint32_t>(1500 * k); }, never_lost);
  const ReplayResult fast = replay(
      rec, [](size_t k) { return static_cast<uint32_t>(135 * k + (k * 7919) % 400); }, never_lost);
  // What the receive clock gave: the same frames at 2 x real time, Δt from their arrival.
  const ReplayResult old_clock = replay(
      rec, [](size_t k) { return static_cast<uint32_t>(250 * k); }, never_lost, true);
  std::printf("\n  moving held pelvis: velocity RMS error %.4f m/s over %u runs (timed by arrival at 2 x real "
              "time: %.4f m/s)\n",
              nominal.velocity_rms_m_s, nominal.runs, old_clock.velocity_rms_m_s);
  CHECK(old_clock.velocity_rms_m_s > nominal.velocity_rms_m_s);
  CHECK(nominal.runs > 900);
  LONGS_EQUAL(nominal.estimates.size(), slow.estimates.size());
  LONGS_EQUAL(nominal.estimates.size(), fast.estimates.size());
  for (size_t i = 0; i < nominal.estimates.size(); ++i) {
    for (int j = 0; j < 3; ++j) {
      DOUBLES_EQUAL(nominal.estimates[i].v_WB_W_m_s[j], slow.estimates[i].v_WB_W_m_s[j], 0.0);
      DOUBLES_EQUAL(nominal.estimates[i].v_WB_W_m_s[j], fast.estimates[i].v_WB_W_m_s[j], 0.0);
      DOUBLES_EQUAL(nominal.estimates[i].p_WB_m[j], fast.estimates[i].p_WB_m[j], 0.0);
    }
    for (int j = 0; j < 4; ++j) DOUBLES_EQUAL(nominal.estimates[i].q_WB_wxyz[j], fast.estimates[i].q_WB_wxyz[j], 0.0);
  }
  // The moving case really moves (so that a Δt error would show), and is tracked.
  double speed_max = 0.0;
  for (const host_sim::PelvisTruth& t : rec.truth) speed_max = std::fmax(speed_max, std::fabs(t.v_WB_W_m_s[1]));
  CHECK(speed_max > 0.2);
  CHECK(nominal.velocity_rms_m_s < 0.05);
}

// Lost frames: the gap is propagated over by its tick count. One frame in 7 and a burst of 15 lost
// frames: every lost tick is counted once, and the estimate stays as good as with every frame.
TEST(EstimatorStage, LostFramesAreBridgedByTheirTickCount) {
  const Recording& rec = moving_recording();
  const auto lost = [](size_t k) { return k % 7 == 3 || (k >= 2000 && k < 2015); };
  size_t lost_total = 0;
  size_t last_used = 0;
  for (size_t k = 0; k < rec.frames.size(); ++k) {
    if (k % 4 == 0 && !lost(k)) last_used = k;
  }
  for (size_t k = 1; k <= last_used; ++k) lost_total += lost(k) ? 1 : 0;
  const uint32_t lost_before = fw::estimator_stats().lost_frame_ticks;
  const uint32_t restarts_before = fw::estimator_stats().gap_restarts;
  const ReplayResult all = replay(rec, [](size_t k) { return static_cast<uint32_t>(500 * k); }, never_lost);
  const uint32_t lost_after_full = fw::estimator_stats().lost_frame_ticks;
  const ReplayResult gappy = replay(rec, [](size_t k) { return static_cast<uint32_t>(500 * k); }, lost);
  std::printf("\n  lost frames: %zu of %zu, velocity RMS error %.4f m/s (all frames %.4f m/s)\n", lost_total,
              rec.frames.size(), gappy.velocity_rms_m_s, all.velocity_rms_m_s);
  LONGS_EQUAL(lost_before, lost_after_full);  // nothing lost, nothing counted
  LONGS_EQUAL(lost_total, fw::estimator_stats().lost_frame_ticks - lost_after_full);
  LONGS_EQUAL(restarts_before, fw::estimator_stats().gap_restarts);
  CHECK(gappy.velocity_rms_m_s < all.velocity_rms_m_s + 0.01);
}

// A gap longer than the stale-frame limit restarts the filter; a repeated frame is skipped.
TEST(EstimatorStage, LongGapRestartsAndRepeatedFrameIsSkipped) {
  const Recording& rec = moving_recording();
  fw::estimator_reset();
  fw::ImuAccumulator imu;
  fw::Estimate e;
  hal::SensorFrame f = rec.frames[0];
  fw::imu_accumulate(imu, f.imu);
  CHECK(fw::estimator_run(f, imu, e) == fw::EstimatorResult::kOk);
  const uint32_t inits = fw::estimator_stats().initializations;
  const uint32_t repeated = fw::estimator_stats().repeated_frames;
  fw::imu_accumulate(imu, f.imu);
  CHECK(fw::estimator_run(f, imu, e) == fw::EstimatorResult::kWaiting);  // same tick again
  LONGS_EQUAL(repeated + 1, fw::estimator_stats().repeated_frames);
  f = rec.frames[fw::kMaxBridgedTicks];  // tick 1 + 20: bridged
  fw::imu_accumulate(imu, f.imu);
  CHECK(fw::estimator_run(f, imu, e) == fw::EstimatorResult::kOk);
  LONGS_EQUAL(inits, fw::estimator_stats().initializations);
  const uint32_t restarts = fw::estimator_stats().gap_restarts;
  f = rec.frames[2 * fw::kMaxBridgedTicks + 1];  // 21 ticks later: restart
  fw::imu_accumulate(imu, f.imu);
  CHECK(fw::estimator_run(f, imu, e) == fw::EstimatorResult::kOk);
  LONGS_EQUAL(restarts + 1, fw::estimator_stats().gap_restarts);
  LONGS_EQUAL(inits + 1, fw::estimator_stats().initializations);
  CHECK(e.valid);
  UNSIGNED_LONGS_EQUAL(f.source_tick, e.source_tick);
}
