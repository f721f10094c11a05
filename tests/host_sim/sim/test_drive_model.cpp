#include <cmath>

#include "host_sim/sim/drive_model.hpp"

#include "CppUTest/TestHarness.h"

namespace {
double run_steps(host_sim::DriveModel& d, int steps, double command, double q, double qd, bool sto) {
  double motor = 0.0;
  for (int i = 0; i < steps; ++i) motor = d.step(command, q, qd, sto);
  return motor;
}
}  // namespace

TEST_GROUP(DriveModel) {
  host_sim::DriveParams knee = host_sim::drive_params(cassie::LegSide::kLeft, 3);
};

TEST(DriveModel, DelaysBySixSamples) {
  host_sim::DriveModel d(knee);
  for (int i = 0; i < 6; ++i) DOUBLES_EQUAL(0.0, d.step(32.0, -1.2, 0.0, false), 0.0);
  DOUBLES_EQUAL(2.0, d.step(32.0, -1.2, 0.0, false), 1e-12);  // 32 N·m / gear 16
  DOUBLES_EQUAL(32.0, d.measured_joint_torque_Nm(), 1e-12);
}

TEST(DriveModel, LimitsTorqueByMotorSpeed) {
  host_sim::DriveModel d(knee);
  // Full torque up to half the no-load speed, linear to zero at the no-load speed (facts §"Actuators").
  const double full_speed = cassie::joint_speed_full_torque_rad_s(cassie::kLegActuators[3]);
  const double zero_speed = cassie::joint_speed_zero_torque_rad_s(cassie::kLegActuators[3]);
  DOUBLES_EQUAL(4.25, full_speed, 0.01);
  DOUBLES_EQUAL(8.51, zero_speed, 0.01);
  DOUBLES_EQUAL(12.2, run_steps(d, 7, 1000.0, -1.2, 0.9 * full_speed, false), 1e-9);
  const double mid = 0.5 * (full_speed + zero_speed);
  DOUBLES_EQUAL(0.5 * 12.2, run_steps(d, 7, 1000.0, -1.2, mid, false), 1e-6);
  DOUBLES_EQUAL(0.0, run_steps(d, 7, 1000.0, -1.2, 1.1 * zero_speed, false), 0.0);
}

TEST(DriveModel, CoreClampsToTheAgilityTorqueLimit) {
  host_sim::DriveParams p = knee;
  p.motor_torque_limit_Nm = 1e6;  // isolate the core clamp
  host_sim::DriveModel d(p);
  DOUBLES_EQUAL(216.16 / 16.0, run_steps(d, 7, 1e4, -1.2, 0.0, false), 1e-9);
}

TEST(DriveModel, SoftLimitPushesBackOutsideTheBand) {
  host_sim::DriveModel d(knee);
  // Knee band [-2.572, -0.884] (facts §7): 0.01 rad past the top gives ≈ −11.5 N·m joint side.
  const double motor = run_steps(d, 7, 0.0, -0.874, 0.0, false);
  DOUBLES_EQUAL(-1150.0 * 0.01 / 16.0, motor, 1e-9);
  DOUBLES_EQUAL(0.0, run_steps(d, 7, 0.0, -1.5, 0.0, false), 0.0);
}

TEST(DriveModel, SafeTorqueOffAndNonFiniteCommandsGiveZero) {
  host_sim::DriveModel d(knee);
  DOUBLES_EQUAL(0.0, run_steps(d, 7, 50.0, -1.2, 0.0, true), 0.0);
  DOUBLES_EQUAL(0.0, run_steps(d, 7, std::nan(""), -1.2, 0.0, false), 0.0);
}

TEST(DriveModel, RightHipRollBandIsMirrored) {
  const host_sim::DriveParams right = host_sim::drive_params(cassie::LegSide::kRight, 0);
  DOUBLES_EQUAL(-0.199, right.soft_limit.lo_rad, 1e-12);
  DOUBLES_EQUAL(0.111, right.soft_limit.hi_rad, 1e-12);
}
