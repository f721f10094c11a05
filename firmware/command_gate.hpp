#pragma once
// The last stage before the motors: turns the supervisor's mode and the controller's request into
// the torques that are actually sent.
//   kRun:               the controller's torques, each clamped to the drive's torque limit; if any
//                       is non-finite the whole frame is replaced by damping (and the caller raises
//                       Fault::kCommandInvalid);
//   kDamping:           τ_i = −d_i q̇_i, clamped to the damping torque limit;
//   kStartup/kFaultStop: zero.
// Nothing non-finite can leave this function: velocities come from a validated frame.
#include "firmware/supervisor.hpp"
#include "hal/command_frame.hpp"

namespace fw {

struct CommandGateConfig {
  double torque_limit_Nm[hal::kNumDrives];
  double damping_Nms_rad[hal::kNumDrives];
  double damping_torque_limit_Nm[hal::kNumDrives];
};

enum class GateResult : uint8_t {
  kPassed,             // sent as requested (or the mode's fixed output)
  kClamped,            // at least one torque was clamped to its limit
  kRejectedNonFinite,  // the request had a non-finite torque; damping was sent instead
};

GateResult gate_command(Mode mode, const CommandGateConfig& config,
                        const double (&requested_torque_Nm)[hal::kNumDrives],
                        const double (&drive_velocity_rad_s)[hal::kNumDrives], hal::CommandFrame& out);

}  // namespace fw
