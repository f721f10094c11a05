#include "firmware/command_gate.hpp"

#include <cmath>

namespace fw {

namespace {
double clamp_abs(double value, double limit, bool& clamped) {
  if (value > limit) {
    clamped = true;
    return limit;
  }
  if (value < -limit) {
    clamped = true;
    return -limit;
  }
  return value;
}

void write_damping(const CommandGateConfig& config, const double (&velocity)[hal::kNumDrives],
                   hal::CommandFrame& out) {
  bool unused = false;
  for (int i = 0; i < hal::kNumDrives; ++i) {
    out.torque_Nm[i] =
        clamp_abs(-config.damping_Nms_rad[i] * velocity[i], config.damping_torque_limit_Nm[i], unused);
  }
}
}  // namespace

GateResult gate_command(Mode mode, const CommandGateConfig& config,
                        const double (&requested_torque_Nm)[hal::kNumDrives],
                        const double (&drive_velocity_rad_s)[hal::kNumDrives], hal::CommandFrame& out) {
  switch (mode) {
    case Mode::kRun: {
      for (double t : requested_torque_Nm) {
        if (!std::isfinite(t)) {
          write_damping(config, drive_velocity_rad_s, out);
          return GateResult::kRejectedNonFinite;
        }
      }
      bool clamped = false;
      for (int i = 0; i < hal::kNumDrives; ++i) {
        out.torque_Nm[i] = clamp_abs(requested_torque_Nm[i], config.torque_limit_Nm[i], clamped);
      }
      return clamped ? GateResult::kClamped : GateResult::kPassed;
    }
    case Mode::kDamping:
      write_damping(config, drive_velocity_rad_s, out);
      return GateResult::kPassed;
    case Mode::kStartup:
    case Mode::kFaultStop:
      break;
  }
  for (double& t : out.torque_Nm) t = 0.0;
  return GateResult::kPassed;
}

}  // namespace fw
