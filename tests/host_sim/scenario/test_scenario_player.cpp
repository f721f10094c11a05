// Scenario events and sensor faults played on the simulator (no firmware): each takes effect on
// the frames of its window and nowhere else; fixed seeds give bit-identical runs.
#include <cmath>
#include <cstring>
#include <memory>
#include <string>

#include "hal/cassie_udp/cassie_out.hpp"
#include "host_sim/log/sim_log.hpp"
#include "host_sim/scenario/scenario_player.hpp"
#include "host_sim/scenario/scenario_setup.hpp"

#include "CppUTest/TestHarness.h"

namespace {

host_sim::Scenario parse(const std::string& text) {
  host_sim::Scenario s;
  std::string error;
  CHECK_TEXT(host_sim::parse_scenario(text, "t.scn", &s, &error), error.c_str());
  return s;
}

// Runs the scenario on the simulator with zero torque; `visit(step, out, effects)` sees every frame.
template <typename Visit>
void play(const host_sim::Scenario& scenario, double seconds, Visit&& visit) {
  std::string error;
  auto sim = host_sim::create_scenario_sim(scenario, &error);
  CHECK_TEXT(sim != nullptr, error.c_str());
  host_sim::ScenarioPlayer player(scenario);
  const cassie_udp::CassieUserIn zero{};
  cassie_udp::CassieOut out;
  for (int k = 0; k < static_cast<int>(std::lround(seconds / 0.0005)); ++k) {
    sim->step(zero, out);
    const host_sim::StepEffects effects = player.on_step(*sim, out);
    visit(*sim, k, out, effects);
  }
}

// The sim log of a simulator-only run (every 4th tick).
std::string log_of(const host_sim::Scenario& scenario, double seconds) {
  std::string log = host_sim::sim_log_header();
  host_sim::LogSample sample;
  play(scenario, seconds, [&](host_sim::CassieSim& sim, int k, const cassie_udp::CassieOut& out,
                              const host_sim::StepEffects& effects) {
    if ((k + 1) % 4 != 0) return;
    host_sim::fill_log_truth(sim, &sample);
    sample.tick = static_cast<uint64_t>(k);
    sample.out = out;
    sample.frame_delivered = !effects.drop_frame;
    sample.active_faults = effects.active_faults;
    log += host_sim::format_sim_log_row(sample);
  });
  return log;
}

}  // namespace

TEST_GROUP(ScenarioPlayer){};

TEST(ScenarioPlayer, NanFaultCorruptsOnlyTheChosenComponentForItsWindow) {
  const host_sim::Scenario s = parse("hold_pelvis on\nfault nan 0.01 0.005 gyro 1\n");
  int nan_frames = 0;
  play(s, 0.03, [&](host_sim::CassieSim& sim, int, const cassie_udp::CassieOut& out, const host_sim::StepEffects& e) {
    const bool in_window = sim.time_s() >= 0.01 - 1e-9 && sim.time_s() < 0.015 - 1e-9;
    CHECK_EQUAL(in_window, std::isnan(out.pelvis.vector_nav.angular_velocity[1]));
    CHECK_EQUAL(in_window, e.active_faults == 1u);
    CHECK(std::isfinite(out.pelvis.vector_nav.angular_velocity[0]));
    CHECK(std::isfinite(out.pelvis.vector_nav.angular_velocity[2]));
    if (in_window) ++nan_frames;
  });
  LONGS_EQUAL(10, nan_frames);  // 5 ms of 2 kHz frames
}

TEST(ScenarioPlayer, ImuInvalidEncoderJumpAndLostFramesApplyInTheirWindows) {
  const host_sim::Scenario s = parse(
      "hold_pelvis on\nfault imu_invalid 0.01 0.002\nfault encoder_jump 0.02 0.001 drive 3 0.5\n"
      "fault lost 0.03 0.0025\n");
  host_sim::Scenario clean_s = parse("hold_pelvis on\n");
  double clean_knee[80] = {};
  play(clean_s, 0.04, [&](host_sim::CassieSim&, int k, const cassie_udp::CassieOut& out, const host_sim::StepEffects&) {
    clean_knee[k] = out.left_leg.knee_drive.position;
  });
  int invalid = 0, jumped = 0, dropped = 0;
  play(s, 0.04, [&](host_sim::CassieSim&, int k, const cassie_udp::CassieOut& out, const host_sim::StepEffects& e) {
    if (!out.pelvis.vector_nav.data_good) ++invalid;
    const double offset = out.left_leg.knee_drive.position - clean_knee[k];
    if (offset != 0.0) {
      DOUBLES_EQUAL(0.5, offset, 1e-12);
      ++jumped;
    }
    if (e.drop_frame) ++dropped;
  });
  LONGS_EQUAL(4, invalid);
  LONGS_EQUAL(2, jumped);
  LONGS_EQUAL(5, dropped);
}

TEST(ScenarioPlayer, FrozenFramesRepeatTheLastFrameBeforeTheFault) {
  const host_sim::Scenario s = parse("fault frozen 0.02 0.01\n");  // robot falling: frames change
  cassie_udp::CassieOut before;
  int frozen = 0;
  play(s, 0.04, [&](host_sim::CassieSim& sim, int, const cassie_udp::CassieOut& out, const host_sim::StepEffects&) {
    const bool in_window = sim.time_s() >= 0.02 - 1e-9 && sim.time_s() < 0.03 - 1e-9;
    if (in_window) {
      CHECK(std::memcmp(&before.pelvis.vector_nav, &out.pelvis.vector_nav, sizeof before.pelvis.vector_nav) == 0);
      DOUBLES_EQUAL(before.left_leg.knee_drive.position, out.left_leg.knee_drive.position, 0.0);
      ++frozen;
    } else {
      CHECK(std::memcmp(&before.pelvis.vector_nav, &out.pelvis.vector_nav, sizeof before.pelvis.vector_nav) != 0);
      before = out;
    }
  });
  LONGS_EQUAL(20, frozen);
}

TEST(ScenarioPlayer, RadioEventChangesTheChannelFromItsTimeOn) {
  const host_sim::Scenario s = parse("hold_pelvis on\nestop 0.01\nradio 0.02 3 0.25\n");
  play(s, 0.03, [&](host_sim::CassieSim& sim, int, const cassie_udp::CassieOut& out, const host_sim::StepEffects&) {
    const double t = sim.time_s();
    DOUBLES_EQUAL(t >= 0.01 - 1e-9 ? -1.0 : 1.0, out.pelvis.radio.channel[8], 0.0);
    DOUBLES_EQUAL(t >= 0.02 - 1e-9 ? 0.25 : 0.0, out.pelvis.radio.channel[3], 0.0);
  });
}

TEST(ScenarioPlayer, PushChangesThePelvisMotionOnlyFromItsTimeOn) {
  // Free fall of the unheld robot, with and without a 500 N sideways push at 20 ms for 10 ms.
  const host_sim::Scenario pushed = parse("push 0.02 0 500 0 0.01\n");
  const host_sim::Scenario plain = parse("\n");
  double vy_plain[100] = {}, vy_pushed[100] = {};
  play(plain, 0.05, [&](host_sim::CassieSim& sim, int k, const cassie_udp::CassieOut&, const host_sim::StepEffects&) {
    vy_plain[k] = sim.pelvis_truth().v_WB_W_m_s[1];
  });
  play(pushed, 0.05, [&](host_sim::CassieSim& sim, int k, const cassie_udp::CassieOut&, const host_sim::StepEffects&) {
    vy_pushed[k] = sim.pelvis_truth().v_WB_W_m_s[1];
  });
  for (int k = 0; k < 40; ++k) DOUBLES_EQUAL(vy_plain[k], vy_pushed[k], 0.0);  // up to 20 ms
  // Impulse 5 N·s on ≈ 33 kg: the robot gains ≈ 0.15 m/s sideways (the legs share it).
  CHECK(vy_pushed[99] - vy_plain[99] > 0.05);
}

TEST(ScenarioPlayer, FixedSeedsGiveBitIdenticalLogsAndOtherSeedsDoNot) {
  const std::string text = "hold_pelvis on\nimu_noise on\nterrain rough 0.05\nfault nan 0.05 0.002 accel 2\n";
  const host_sim::Scenario a = parse("seed 11\n" + text);
  const host_sim::Scenario b = parse("seed 12\n" + text);
  const std::string first = log_of(a, 0.1);
  const std::string second = log_of(a, 0.1);
  const std::string other = log_of(b, 0.1);
  CHECK(first.size() > 1000);
  CHECK(first == second);
  CHECK(first != other);  // IMU noise follows the seed
}
