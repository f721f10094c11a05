#include <cmath>
#include <limits>

#include "firmware/command_gate.hpp"

#include "CppUTest/TestHarness.h"

namespace {
fw::CommandGateConfig gate_config() {
  fw::CommandGateConfig c{};
  for (int i = 0; i < hal::kNumDrives; ++i) {
    c.torque_limit_Nm[i] = 100.0;
    c.damping_Nms_rad[i] = 5.0;
    c.damping_torque_limit_Nm[i] = 20.0;
  }
  return c;
}
}  // namespace

TEST_GROUP(CommandGate) {
  fw::CommandGateConfig config = gate_config();
  double request[hal::kNumDrives] = {};
  double velocity[hal::kNumDrives] = {};
  hal::CommandFrame out;
  void setup() override {
    for (int i = 0; i < hal::kNumDrives; ++i) {
      request[i] = 10.0 * (i + 1) - 50.0;  // -40 .. 50
      velocity[i] = 0.5 * (i - 5);          // -2.5 .. 2 rad/s
      out.torque_Nm[i] = 12345.0;
    }
  }
};

TEST(CommandGate, RunPassesRequestWithinLimits) {
  CHECK(fw::gate_command(fw::Mode::kRun, config, request, velocity, out) == fw::GateResult::kPassed);
  for (int i = 0; i < hal::kNumDrives; ++i) DOUBLES_EQUAL(request[i], out.torque_Nm[i], 0.0);
}

TEST(CommandGate, RunClampsToTorqueLimit) {
  request[3] = 250.0;
  request[7] = -1e9;
  CHECK(fw::gate_command(fw::Mode::kRun, config, request, velocity, out) == fw::GateResult::kClamped);
  DOUBLES_EQUAL(100.0, out.torque_Nm[3], 0.0);
  DOUBLES_EQUAL(-100.0, out.torque_Nm[7], 0.0);
}

TEST(CommandGate, NonFiniteRequestIsReplacedByDamping) {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  for (double b : bad) {
    request[2] = b;
    CHECK(fw::gate_command(fw::Mode::kRun, config, request, velocity, out) ==
          fw::GateResult::kRejectedNonFinite);
    for (int i = 0; i < hal::kNumDrives; ++i) {
      CHECK(std::isfinite(out.torque_Nm[i]));
      DOUBLES_EQUAL(-5.0 * velocity[i], out.torque_Nm[i], 1e-12);
    }
  }
}

TEST(CommandGate, DampingOpposesVelocityAndSaturates) {
  velocity[0] = 10.0;  // -50 Nm requested by the damper, limit 20
  fw::gate_command(fw::Mode::kDamping, config, request, velocity, out);
  DOUBLES_EQUAL(-20.0, out.torque_Nm[0], 0.0);
  for (int i = 1; i < hal::kNumDrives; ++i) DOUBLES_EQUAL(-5.0 * velocity[i], out.torque_Nm[i], 1e-12);
}

TEST(CommandGate, StartupAndFaultStopSendZero) {
  const fw::Mode modes[] = {fw::Mode::kStartup, fw::Mode::kFaultStop};
  for (fw::Mode m : modes) {
    request[0] = std::numeric_limits<double>::quiet_NaN();
    fw::gate_command(m, config, request, velocity, out);
    for (double t : out.torque_Nm) DOUBLES_EQUAL(0.0, t, 0.0);
  }
}
