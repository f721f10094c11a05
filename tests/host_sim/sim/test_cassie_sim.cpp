// The host simulator against physical outcomes and the protocol facts' descriptions of the
// Agility simulator's sensing.
#include <cmath>
#include <memory>
#include <string>

#include "hal/cassie_udp/cassie_out.hpp"
#include "host_sim/model/cassie_mjcf.hpp"
#include "host_sim/sim/cassie_sim.hpp"

#include "CppUTest/TestHarness.h"

namespace {
std::unique_ptr<host_sim::CassieSim> make_sim(const host_sim::SimOptions& options) {
  std::string error;
  auto sim = host_sim::CassieSim::create(host_sim::cassie_simulation_mjcf(), options, &error);
  if (!sim) FAIL(error.c_str());
  return sim;
}

void run_zero_torque(host_sim::CassieSim& sim, double seconds, cassie_udp::CassieOut& out) {
  const cassie_udp::CassieUserIn zero{};
  const int steps = static_cast<int>(std::lround(seconds / 0.0005));
  for (int i = 0; i < steps; ++i) sim.step(zero, out);
}
}  // namespace

TEST_GROUP(CassieSim){};

TEST(CassieSim, FallsUnderZeroTorqueFromTheInitialPose) {
  auto sim = make_sim({});
  cassie_udp::CassieOut out;
  DOUBLES_EQUAL(1.01, sim->pelvis_truth().p_WB_m[2], 1e-9);
  run_zero_torque(*sim, 1.5, out);
  DOUBLES_EQUAL(1.5, sim->time_s(), 1e-9);
  CHECK_TEXT(sim->pelvis_truth().p_WB_m[2] < 0.3, "the unpowered robot must collapse");
}

TEST(CassieSim, HoldPelvisKeepsTheRobotUp) {
  host_sim::SimOptions options;
  options.hold_pelvis = true;
  auto sim = make_sim(options);
  cassie_udp::CassieOut out;
  run_zero_torque(*sim, 1.5, out);
  DOUBLES_EQUAL(1.0, sim->pelvis_truth().p_WB_m[2], 0.01);
}

TEST(CassieSim, ReportsRobotLikeSensorsAtRest) {
  host_sim::SimOptions options;
  options.hold_pelvis = true;
  auto sim = make_sim(options);
  cassie_udp::CassieOut out;
  run_zero_torque(*sim, 0.5, out);
  // Upright and nearly still: accelerometer reads +g on z, orientation ≈ identity.
  DOUBLES_EQUAL(9.81, out.pelvis.vector_nav.linear_acceleration[2], 0.3);
  DOUBLES_EQUAL(1.0, out.pelvis.vector_nav.orientation[0], 1e-2);
  // Drive positions are joint-side and quantised: knee ≈ its initial angle, on the 13-bit grid.
  const double knee = out.left_leg.knee_drive.position;
  DOUBLES_EQUAL(-1.1997, knee, 0.1);
  const double counts = knee * 16.0 / (2.0 * M_PI) * 8192.0;
  DOUBLES_EQUAL(std::round(counts), counts, 1e-6);
  DOUBLES_EQUAL(16.0, out.left_leg.knee_drive.gear_ratio, 0.0);
  DOUBLES_EQUAL(216.16, out.left_leg.knee_drive.torque_limit, 0.0);
  DOUBLES_EQUAL(1.0, out.pelvis.radio.channel[8], 0.0);
  CHECK(out.is_calibrated);
}

TEST(CassieSim, MeasuredTorqueIsTheCommandDelayedByThreeMilliseconds) {
  host_sim::SimOptions options;
  options.hold_pelvis = true;
  auto sim = make_sim(options);
  cassie_udp::CassieOut out;
  cassie_udp::CassieUserIn command{};
  command.torque[3] = 20.0;  // left knee, well inside every limit
  for (int step = 0; step < 6; ++step) {
    sim->step(command, out);
    DOUBLES_EQUAL(0.0, out.left_leg.knee_drive.torque, 0.0);
  }
  sim->step(command, out);
  DOUBLES_EQUAL(20.0, out.left_leg.knee_drive.torque, 1e-9);
}

TEST(CassieSim, EStopCutsMotorTorque) {
  host_sim::SimOptions options;
  options.hold_pelvis = true;
  auto sim = make_sim(options);
  double radio[16] = {};
  radio[8] = -1.0;
  sim->set_radio(radio);
  cassie_udp::CassieOut out;
  cassie_udp::CassieUserIn command{};
  for (double& t : command.torque) t = 10.0;
  for (int step = 0; step < 20; ++step) sim->step(command, out);
  DOUBLES_EQUAL(0.0, out.left_leg.hip_pitch_drive.torque, 0.0);
  DOUBLES_EQUAL(-1.0, out.pelvis.radio.channel[8], 0.0);
}

TEST(CassieSim, FootContactForcesCarryTheRobotWhenStanding) {
  // Hold the pelvis a little lower than the initial pose so both feet press on the floor; the
  // hold carries the rest. The feet must then carry a non-zero, upward force.
  host_sim::SimOptions options;
  options.hold_pelvis = true;
  auto sim = make_sim(options);
  cassie_udp::CassieOut out;
  const double down[3] = {0.0, 0.0, -150.0};
  sim->push(down, 1.0);
  run_zero_torque(*sim, 1.0, out);
  double f[2][3];
  sim->foot_contact_forces(f);
  CHECK(f[0][2] > 10.0);
  CHECK(f[1][2] > 10.0);
}
