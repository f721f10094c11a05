#include "firmware/firmware_config.hpp"

#include "algorithms/cassie/cassie_parameters.hpp"

namespace fw {

namespace {

// Joints pass their nominal range in hard contacts and falls (the tarsus reaches 180° when the
// unpowered robot collapses in simulation: tests/hal/host); beyond this margin a reading is an
// encoder fault, not a pose.
constexpr double kRangeMargin_rad = cassie::deg_to_rad(30.0);

// Joint damping used in kDamping, per leg motor (hip roll, hip yaw, hip pitch, knee, foot): enough
// to lower the robot over about a second without saturating.
constexpr double kDampingPerLeg_Nms_rad[cassie::kNumMotorsPerLeg] = {4, 4, 8, 8, 1};

// The encoder-only joints of hal::LegJointIndex, per leg.
constexpr cassie::LegJoint kEncoderJoints[3] = {cassie::kShin, cassie::kTarsus, cassie::kFoot};

constexpr Range joint_range(cassie::LegSide side, cassie::LegJoint joint) {
  const cassie::BodyParams& body = cassie::leg_table(side).body[cassie::kJointBody[joint]];
  return {body.range_lo_rad - kRangeMargin_rad, body.range_hi_rad + kRangeMargin_rad};
}

constexpr FirmwareConfig make_config() {
  FirmwareConfig c{};
  c.scheduler.tick_period_us = 500;
  c.scheduler.escalate_after_consecutive_overruns = 3;
  c.supervisor.valid_frames_to_run = 20;
  for (int i = 0; i < hal::kNumDrives; ++i) {
    const cassie::LegSide side = i < cassie::kNumMotorsPerLeg ? cassie::LegSide::kLeft : cassie::LegSide::kRight;
    const cassie::ActuatorParams& motor = cassie::kLegActuators[i % cassie::kNumMotorsPerLeg];
    c.validation.drive_position_rad[i] = joint_range(side, motor.joint);
    c.gate.torque_limit_Nm[i] = cassie::joint_torque_limit_Nm(motor);
    c.gate.damping_Nms_rad[i] = kDampingPerLeg_Nms_rad[i % cassie::kNumMotorsPerLeg];
    c.gate.damping_torque_limit_Nm[i] = 0.5 * cassie::joint_torque_limit_Nm(motor);
  }
  for (int i = 0; i < hal::kNumLegJoints; ++i) {
    const cassie::LegSide side = i < 3 ? cassie::LegSide::kLeft : cassie::LegSide::kRight;
    c.validation.joint_position_rad[i] = joint_range(side, kEncoderJoints[i % 3]);
  }
  c.stale_limit_ticks = 20;  // 10 ms: the robot's own lost-link timeout (protocol facts §3)
  c.estop_threshold = 1.0;   // SA reads 1 fully released; the robot cuts torque below 1 (facts §7)
  return c;
}

constexpr FirmwareConfig kConfig = make_config();

}  // namespace

const FirmwareConfig& firmware_config() { return kConfig; }

}  // namespace fw
