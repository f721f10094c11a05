// cassie::available_joint_torque_Nm, the torque–speed envelope the gait optimizer and the gait
// checker use, against the simulator's own drive model (host_sim/sim/drive_model.hpp, written from
// the facts' cassiemujoco.c motor model): for every motor, at joint speeds from 0 to past the
// no-load speed in both directions, the saturated joint torque of a large command.
#include <cmath>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "host_sim/sim/drive_model.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(TorqueSpeedEnvelope){};

TEST(TorqueSpeedEnvelope, IsTheSimulatorsMotorSaturation) {
  for (int m = 0; m < cassie::kNumMotorsPerLeg; ++m) {
    const cassie::ActuatorParams& act = cassie::kLegActuators[m];
    const double w0 = cassie::joint_no_load_speed_rad_s(act);
    DOUBLES_EQUAL(2.0 * act.gear * act.ctrl_limit_Nm, cassie::joint_stall_torque_Nm(act), 1e-12);
    for (double f = 0.0; f <= 1.2; f += 0.05) {
      for (double sign : {1.0, -1.0}) {
        const double omega = sign * f * w0;
        host_sim::DriveModel d(host_sim::drive_params(cassie::LegSide::kLeft, m));
        double motor = 0.0;
        for (int i = 0; i < 7; ++i) motor = d.step(1e4, 0.0, omega, false);  // past the 6-sample delay
        DOUBLES_EQUAL(act.gear * std::fabs(motor), cassie::available_joint_torque_Nm(act, omega), 1e-9);
      }
    }
  }
}
