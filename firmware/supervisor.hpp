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
// Transitions only ever go towards safer modes, except kStartup → kRun and the operator's reset
// from kDamping back to kStartup (supervisor_mode_switch: SB through null, then stand or walk).
#include <cstdint>

namespace fw {

enum class Mode : uint8_t { kStartup, kRun, kDamping, kFaultStop };

enum class Fault : uint8_t {
  kTaskOverrun,          // a task missed its budget N times in a row (scheduler)
  kSensorStale,          // no valid sensor frame for longer than the stale limit
  kSensorInvalid,        // a frame with non-finite or out-of-range values (frame rejected)
  kCommandInvalid,       // the controller produced a non-finite torque
  kEstimatorDivergence,  // covariance blow-up or non-finite estimate
  kEStop,                // radio e-stop: SA not fully released (the robot's own layer: SA < 1)
  // Added by issue 21 (appended: the indices above are kept).
  kSensorFrozen,         // frames stopped changing: identical content or a stuck robot counter
  kRadioLost,            // the radio receiver reports no signal (SA cannot be trusted)
  kNotCalibrated,        // the robot reports its encoders as not calibrated
  kDriveFault,           // a drive's status word is not CiA 402 "operation enabled"
  kRobotDiagnostic,      // the robot reports a diagnostic code (messages[] non-zero)
  kCount
};
constexpr int kFaultCount = static_cast<int>(Fault::kCount);

enum class FaultResponse : uint8_t {
  kCountOnly,  // the data was rejected where it arrived; count, no mode change
  kDamping,
  kFaultStop,
  // kFaultStop once torque has been commanded (kRun, kDamping). In kStartup — zero torque since
  // boot or the last reset — the condition only keeps the robot in kStartup (the caller does not
  // report the frame ready), so that powering up with the e-stop engaged, or before the robot's
  // link is up, is the normal start and not a latch that needs a reboot.
  kFaultStopOnceCommanded,
};

// Why each response: a rejected sensor frame is replaced by holding the last good one (counted,
// and escalated through kSensorStale if it persists); a controller or estimator fault leaves
// good joint velocities, so damping lowers the robot; stale sensors leave nothing to damp with,
// and an e-stop must cut torque.
// Frozen frames are stale frames in disguise. A lost radio leaves the operator without an e-stop;
// the robot itself is still sensed, so it is lowered (damping) rather than dropped. An
// uncalibrated encoder, a drive that is not enabled or a robot diagnostic make the controller's
// model of the robot untrustworthy; the joint velocities still are, so damping.
constexpr FaultResponse kFaultResponse[kFaultCount] = {
    FaultResponse::kDamping,                  // kTaskOverrun
    FaultResponse::kFaultStopOnceCommanded,   // kSensorStale
    FaultResponse::kCountOnly,                // kSensorInvalid
    FaultResponse::kDamping,                  // kCommandInvalid
    FaultResponse::kDamping,                  // kEstimatorDivergence
    FaultResponse::kFaultStopOnceCommanded,   // kEStop
    FaultResponse::kFaultStopOnceCommanded,   // kSensorFrozen
    FaultResponse::kDamping,                  // kRadioLost
    FaultResponse::kDamping,                  // kNotCalibrated
    FaultResponse::kDamping,                  // kDriveFault
    FaultResponse::kDamping,                  // kRobotDiagnostic
};

// The radio's mode switch SB (channel 9): −1 null, 0 stand, 1 walk (Reher's convention, facts).
enum class ModeSwitch : uint8_t { kNull, kStand, kWalk };
// Nearest position: null below −0.5, walk above 0.5, stand between.
ModeSwitch decode_mode_switch(double sb);

struct SupervisorConfig {
  uint32_t valid_frames_to_run = 20;  // 10 ms of consecutive valid frames before kRun
};

struct SupervisorState {
  Mode mode = Mode::kStartup;
  uint32_t fault_count[kFaultCount] = {};
  Fault last_fault = Fault::kCount;  // kCount = none yet
  uint32_t consecutive_valid_frames = 0;
  uint32_t mode_changes = 0;
  ModeSwitch mode_switch = ModeSwitch::kStand;  // last SB position reported
  bool reset_armed = false;      // in kDamping, SB has been at null since the fault
  uint32_t operator_stops = 0;   // kRun → kDamping because SB went to null
  uint32_t operator_resets = 0;  // kDamping → kStartup by SB null → stand/walk
};

// Records a fault and applies its response.
void supervisor_raise(SupervisorState& state, Fault fault);

// Reports whether this tick's sensor frame was valid and the robot ready to be commanded (no
// blocking condition: e-stop, radio, calibration, drives, diagnostics, SB at null); promotes
// kStartup to kRun after config.valid_frames_to_run consecutive such frames.
void supervisor_report_frame(SupervisorState& state, const SupervisorConfig& config, bool valid);

// Operator reset: kDamping → kStartup (the robot must then prove valid sensing again).
// kFaultStop stays latched. Returns true if the mode changed.
bool supervisor_reset(SupervisorState& state);

// The operator's mode switch, reported on every frame with a good radio link. The rule:
//   kRun,     SB → null:              kDamping (the operator turned the controller off; the robot
//                                     is lowered, not dropped), counted in operator_stops;
//   kDamping, SB at null, then stand  supervisor_reset → kStartup, counted in operator_resets;
//             or walk:                kStartup then needs valid_frames_to_run ready frames again.
// Leaving SB at stand or walk never resets: a recovery takes a deliberate null → stand.
void supervisor_mode_switch(SupervisorState& state, ModeSwitch position);

const char* mode_name(Mode mode);
const char* fault_name(Fault fault);

}  // namespace fw
