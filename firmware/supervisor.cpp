#include "firmware/supervisor.hpp"

namespace fw {

namespace {
void enter(SupervisorState& state, Mode mode) {
  if (state.mode == mode) return;
  state.mode = mode;
  ++state.mode_changes;
}
}  // namespace

void supervisor_raise(SupervisorState& state, Fault fault) {
  const int index = static_cast<int>(fault);
  if (index < 0 || index >= kFaultCount) return;
  ++state.fault_count[index];
  state.last_fault = fault;
  switch (kFaultResponse[index]) {
    case FaultResponse::kCountOnly:
      break;
    case FaultResponse::kDamping:
      // Damping is only meaningful once the robot was commanded; in kStartup torque is already zero.
      if (state.mode == Mode::kRun) enter(state, Mode::kDamping);
      break;
    case FaultResponse::kFaultStop:
      enter(state, Mode::kFaultStop);
      break;
    case FaultResponse::kFaultStopOnceCommanded:
      if (state.mode != Mode::kStartup) enter(state, Mode::kFaultStop);
      break;
  }
}

ModeSwitch decode_mode_switch(double sb) {
  if (sb < -0.5) return ModeSwitch::kNull;
  if (sb > 0.5) return ModeSwitch::kWalk;
  return ModeSwitch::kStand;
}

void supervisor_mode_switch(SupervisorState& state, ModeSwitch position) {
  state.mode_switch = position;
  if (state.mode == Mode::kRun && position == ModeSwitch::kNull) {
    ++state.operator_stops;
    enter(state, Mode::kDamping);
  }
  if (state.mode != Mode::kDamping) {
    state.reset_armed = false;
    return;
  }
  if (position == ModeSwitch::kNull) {
    state.reset_armed = true;
  } else if (state.reset_armed) {
    state.reset_armed = false;
    if (supervisor_reset(state)) ++state.operator_resets;
  }
}

void supervisor_report_frame(SupervisorState& state, const SupervisorConfig& config, bool valid) {
  if (!valid) {
    state.consecutive_valid_frames = 0;
    return;
  }
  if (state.consecutive_valid_frames < config.valid_frames_to_run) ++state.consecutive_valid_frames;
  if (state.mode == Mode::kStartup && state.consecutive_valid_frames >= config.valid_frames_to_run) {
    enter(state, Mode::kRun);
  }
}

bool supervisor_reset(SupervisorState& state) {
  if (state.mode != Mode::kDamping) return false;
  state.consecutive_valid_frames = 0;
  state.reset_armed = false;
  enter(state, Mode::kStartup);
  return true;
}

const char* mode_name(Mode mode) {
  switch (mode) {
    case Mode::kStartup: return "STARTUP";
    case Mode::kRun: return "RUN";
    case Mode::kDamping: return "DAMPING";
    case Mode::kFaultStop: return "FAULT_STOP";
  }
  return "?";
}

const char* fault_name(Fault fault) {
  switch (fault) {
    case Fault::kTaskOverrun: return "task_overrun";
    case Fault::kSensorStale: return "sensor_stale";
    case Fault::kSensorInvalid: return "sensor_invalid";
    case Fault::kCommandInvalid: return "command_invalid";
    case Fault::kEstimatorDivergence: return "estimator_divergence";
    case Fault::kEStop: return "estop";
    case Fault::kSensorFrozen: return "sensor_frozen";
    case Fault::kRadioLost: return "radio_lost";
    case Fault::kNotCalibrated: return "not_calibrated";
    case Fault::kDriveFault: return "drive_fault";
    case Fault::kRobotDiagnostic: return "robot_diagnostic";
    case Fault::kCount: break;
  }
  return "none";
}

}  // namespace fw
