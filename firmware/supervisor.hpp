#pragma once
// The supervisor: the one place that decides what reaches the motors.
//
// Modes (see docs/safety.md):
//   kStartup   zero torque until sensor frames have been valid for a while;
//   kRun       the controller's command, checked and clamped (firmware/command_gate.hpp);
//   kDamping   joint damping only, τ = −K_d q̇ (for faults after which the robot should be
//              lowered gently rather than dropped);
//   kFaultStop zero torque, latched until reboot.
// Every fault source raises a Fault; each has a counter and a fixed response (kFaultResponse).
// Transitions only ever go towards safer modes, except kStartup → kRun and an explicit reset from
// kDamping back to kStartup.
#include <cstdint>

namespace fw {

enum class Mode : uint8_t { kStartup, kRun, kDamping, kFaultStop };

enum class Fault : uint8_t {
  kTaskOverrun,          // a task missed its budget N times in a row (scheduler)
  kSensorStale,          // no valid sensor frame for longer than the stale limit
  kSensorInvalid,        // a frame with non-finite or out-of-range values (frame rejected)
  kCommandInvalid,       // the controller produced a non-finite torque
  kEstimatorDivergence,  // covariance blow-up or non-finite estimate
  kEStop,                // radio e-stop (SA switch) engaged
  kCount
};
constexpr int kFaultCount = static_cast<int>(Fault::kCount);

enum class FaultResponse : uint8_t {
  kCountOnly,  // the data was rejected where it arrived; count, no mode change
  kDamping,
  kFaultStop,
};

// Why each response: a rejected sensor frame is replaced by holding the last good one (counted,
// and escalated through kSensorStale if it persists); a controller or estimator fault leaves
// good joint velocities, so damping lowers the robot; stale sensors leave nothing to damp with,
// and an e-stop must cut torque.
constexpr FaultResponse kFaultResponse[kFaultCount] = {
    FaultResponse::kDamping,    // kTaskOverrun
    FaultResponse::kFaultStop,  // kSensorStale
    FaultResponse::kCountOnly,  // kSensorInvalid
    FaultResponse::kDamping,    // kCommandInvalid
    FaultResponse::kDamping,    // kEstimatorDivergence
    FaultResponse::kFaultStop,  // kEStop
};

struct SupervisorConfig {
  uint32_t valid_frames_to_run = 20;  // 10 ms of consecutive valid frames before kRun
};

struct SupervisorState {
  Mode mode = Mode::kStartup;
  uint32_t fault_count[kFaultCount] = {};
  Fault last_fault = Fault::kCount;  // kCount = none yet
  uint32_t consecutive_valid_frames = 0;
  uint32_t mode_changes = 0;
};

// Records a fault and applies its response.
void supervisor_raise(SupervisorState& state, Fault fault);

// Reports whether this tick's sensor frame was valid; promotes kStartup to kRun after
// config.valid_frames_to_run consecutive valid frames.
void supervisor_report_frame(SupervisorState& state, const SupervisorConfig& config, bool valid);

// Operator reset: kDamping → kStartup (the robot must then prove valid sensing again).
// kFaultStop stays latched. Returns true if the mode changed.
bool supervisor_reset(SupervisorState& state);

const char* mode_name(Mode mode);
const char* fault_name(Fault fault);

}  // namespace fw
