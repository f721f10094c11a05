#include "firmware/firmware_config.hpp"

namespace fw {

namespace {

// TEMPORARY until algorithms/cassie/cassie_parameters.hpp lands (issue 3): joint-side torque
// limits = gear × motor ctrlrange, joint ranges from cassie_model_facts.md (MuJoCo model).
constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr double kTorqueLimit_Nm[hal::kNumDrives] = {112.5, 112.5, 195.2, 195.2, 45.0,
                                                     112.5, 112.5, 195.2, 195.2, 45.0};
constexpr Range kDriveRange_rad[hal::kNumDrives] = {
    {-15 * kDeg, 22.5 * kDeg}, {-22.5 * kDeg, 22.5 * kDeg}, {-50 * kDeg, 80 * kDeg},
    {-164 * kDeg, -37 * kDeg}, {-140 * kDeg, -30 * kDeg},   {-22.5 * kDeg, 15 * kDeg},
    {-22.5 * kDeg, 22.5 * kDeg}, {-50 * kDeg, 80 * kDeg},   {-164 * kDeg, -37 * kDeg},
    {-140 * kDeg, -30 * kDeg}};
constexpr Range kJointRange_rad[hal::kNumLegJoints] = {
    {-20 * kDeg, 20 * kDeg}, {50 * kDeg, 170 * kDeg}, {-140 * kDeg, -30 * kDeg},
    {-20 * kDeg, 20 * kDeg}, {50 * kDeg, 170 * kDeg}, {-140 * kDeg, -30 * kDeg}};

// Encoders can read slightly past a hard stop (compliance, calibration); beyond this margin the
// reading is an encoder fault, not a pose.
constexpr double kRangeMargin_rad = 10 * kDeg;

// Joint damping used in kDamping: enough to lower the robot over about a second without
// saturating (hip/knee ≈ 4 N·m per rad/s at the joint).
constexpr double kDamping_Nms_rad[hal::kNumDrives] = {4, 4, 8, 8, 1, 4, 4, 8, 8, 1};

constexpr FirmwareConfig make_config() {
  FirmwareConfig c{};
  c.scheduler.tick_period_us = 500;
  c.scheduler.escalate_after_consecutive_overruns = 3;
  c.supervisor.valid_frames_to_run = 20;
  for (int i = 0; i < hal::kNumDrives; ++i) {
    c.validation.drive_position_rad[i] = {kDriveRange_rad[i].min - kRangeMargin_rad,
                                          kDriveRange_rad[i].max + kRangeMargin_rad};
    c.gate.torque_limit_Nm[i] = kTorqueLimit_Nm[i];
    c.gate.damping_Nms_rad[i] = kDamping_Nms_rad[i];
    c.gate.damping_torque_limit_Nm[i] = 0.5 * kTorqueLimit_Nm[i];
  }
  for (int i = 0; i < hal::kNumLegJoints; ++i) {
    c.validation.joint_position_rad[i] = {kJointRange_rad[i].min - kRangeMargin_rad,
                                          kJointRange_rad[i].max + kRangeMargin_rad};
  }
  c.stale_limit_ticks = 20;  // 10 ms, the Agility/robot convention for a lost link
  c.estop_threshold = 0.5;
  return c;
}

constexpr FirmwareConfig kConfig = make_config();

}  // namespace

const FirmwareConfig& firmware_config() { return kConfig; }

}  // namespace fw
