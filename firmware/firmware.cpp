// Composition root: the static state of every component, the three tasks and the task table.
// Tasks are thin: read the stage before, call the component, write the stage after.
#include "firmware/firmware.hpp"

#include "firmware/command_gate.hpp"
#include "firmware/estimator_stage.hpp"
#include "firmware/firmware_config.hpp"
#include "firmware/sensor_validation.hpp"
#include "firmware/text_format.hpp"
#include "firmware/walking_stage.hpp"
#include "gaits/gait_library.hpp"
#include "gaits/gait_tables.hpp"
#include "hal/hal.hpp"

#if defined(EIGEN_RUNTIME_NO_MALLOC)
#include <Eigen/Core>
#endif

namespace fw {

namespace {

hal::SensorFrame g_incoming;      // scratch for hal::read_sensors
hal::SensorFrame g_latest_valid;  // the frame every task uses this tick
bool g_have_valid_frame = false;
bool g_estop_engaged = false;
InputStats g_input;
OutputStats g_output;
SupervisorState g_supervisor;
Estimate g_estimate;
ImuAccumulator g_imu_since_estimate;
hal::CommandFrame g_command;
uint32_t g_measured_source_tick = 0;  // source tick of the last accepted frame whose measurements changed

// Plausibility of the incoming frame, and its encoders' continuity with the last accepted one.
FrameCheck classify_incoming(const FirmwareConfig& config) {
  FrameCheck check = validate_sensor_frame(g_incoming, config.validation);
  if (check == FrameCheck::kValid && g_have_valid_frame) {
    // Measurement time from the source's tick count, as the estimator's (never the receive clock:
    // a lockstep simulator's frames arrive faster or slower than real time).
    const double dt_s = 1e-6 * hal::kSourceTickPeriod_us *
                        static_cast<double>(g_incoming.source_tick - g_measured_source_tick);  // wrap-safe
    check = check_encoder_continuity(g_latest_valid, g_incoming, dt_s, config.validation);
  }
  return check;
}

void count_rejection(FrameCheck check) {
  ++g_input.frames_rejected;
  switch (check) {
    case FrameCheck::kNonFinite: ++g_input.rejected_non_finite; break;
    case FrameCheck::kImuOutOfRange:
    case FrameCheck::kImuNotReady: ++g_input.rejected_imu; break;
    case FrameCheck::kEncoderJump: ++g_input.rejected_encoder_jump; break;
    case FrameCheck::kAuxOutOfRange: ++g_input.rejected_aux; break;
    default: ++g_input.rejected_out_of_range; break;
  }
  supervisor_raise(g_supervisor, Fault::kSensorInvalid);
}

// Frozen frames (a valid frame identical to the last accepted one, or with the robot's packet
// counter not advancing): returns false (frame not used) once the frozen limit is reached.
bool frame_is_fresh(const FirmwareConfig& config) {
  if (!g_have_valid_frame) {
    g_measured_source_tick = g_incoming.source_tick;
    return true;
  }
  const bool identical = same_measurements(g_latest_valid, g_incoming);
  const bool counter_stuck = g_incoming.has_link_counter && g_latest_valid.has_link_counter &&
                             g_incoming.link_counter == g_latest_valid.link_counter;
  g_input.consecutive_identical = identical ? g_input.consecutive_identical + 1 : 0;
  g_input.consecutive_counter_stuck = counter_stuck ? g_input.consecutive_counter_stuck + 1 : 0;
  const bool frozen = g_input.consecutive_identical >= config.validation.frozen_identical_frames ||
                      g_input.consecutive_counter_stuck >= config.validation.frozen_counter_frames;
  if (!frozen) {
    if (!identical) g_measured_source_tick = g_incoming.source_tick;
    return true;
  }
  if (g_input.consecutive_identical == config.validation.frozen_identical_frames ||
      g_input.consecutive_counter_stuck == config.validation.frozen_counter_frames) {
    supervisor_raise(g_supervisor, Fault::kSensorFrozen);
  }
  ++g_input.rejected_frozen;
  ++g_input.frames_rejected;
  return false;
}

// Raises `fault` on the rising edge of `flag` in the robot status mask.
void raise_on_onset(uint8_t now, uint8_t before, uint8_t flag, Fault fault) {
  if ((now & flag) != 0 && (before & flag) == 0) supervisor_raise(g_supervisor, fault);
}

// The robot's own status and the operator's switches, on an accepted frame. Returns whether the
// robot may be commanded.
bool robot_ready(const FirmwareConfig& config) {
  const hal::SensorFrame& f = g_latest_valid;
  const uint8_t status = robot_status(f);
  const uint8_t before = g_input.robot_status;
  g_input.robot_status = status;
  raise_on_onset(status, before, kStatusRadioLost, Fault::kRadioLost);
  raise_on_onset(status, before, kStatusNotCalibrated, Fault::kNotCalibrated);
  raise_on_onset(status, before, kStatusDriveFault, Fault::kDriveFault);
  raise_on_onset(status, before, kStatusDiagnostic, Fault::kRobotDiagnostic);

  // The e-stop is raised once per engagement (its response latches once torque was commanded).
  // As strict as the robot's own layer, which cuts torque whenever SA < 1: SA counts even with the
  // radio reported lost (its last value is all there is; a lost radio is a fault of its own).
  const bool engaged = !(f.radio.channel[8] >= config.estop_threshold);
  if (engaged && !g_estop_engaged) supervisor_raise(g_supervisor, Fault::kEStop);
  g_estop_engaged = engaged;

  if ((status & kStatusRadioLost) == 0) {
    supervisor_mode_switch(g_supervisor, decode_mode_switch(f.radio.channel[9]));
  }
  return status == 0 && !engaged && g_supervisor.mode_switch != ModeSwitch::kNull;
}

// Sensor input: accept the newest frame if it is plausible, otherwise keep the last valid one;
// escalate to kSensorStale when no valid frame arrived for stale_limit_ticks (once a valid frame
// has arrived: before the first one the firmware waits, with zero torque, for as long as it takes).
// Then what the robot says about itself (radio, calibration, drives, diagnostics, e-stop, SB):
// each condition is raised once per episode (at its onset) and, while present, keeps kStartup
// from promoting to kRun.
void sensor_input_task() {
  const FirmwareConfig& config = firmware_config();
  bool accepted = false;
  const hal::Status status = hal::read_sensors(g_incoming);
  if (status == hal::Status::kOk) {
    const FrameCheck check = classify_incoming(config);
    if (check != FrameCheck::kValid) {
      count_rejection(check);
    } else if (frame_is_fresh(config)) {
      g_latest_valid = g_incoming;
      g_have_valid_frame = true;
      imu_accumulate(g_imu_since_estimate, g_latest_valid.imu);
      accepted = true;
      ++g_input.frames_accepted;
    }
  } else {
    ++g_input.ticks_without_frame;
    if (status == hal::Status::kError) ++g_input.backend_errors;
  }

  if (accepted) {
    g_input.consecutive_ticks_stale = 0;
  } else if (!g_have_valid_frame) {
    ++g_input.ticks_waiting_for_link;  // the robot has not spoken yet: nothing has gone stale
  } else if (++g_input.consecutive_ticks_stale == config.stale_limit_ticks) {
    supervisor_raise(g_supervisor, Fault::kSensorStale);
  }
  const bool ready = accepted && robot_ready(config);
  if (accepted && !ready) ++g_input.frames_not_ready;
  supervisor_report_frame(g_supervisor, config.supervisor, ready);
}

// Estimator (500 Hz): the contact-aided EKF on the newest valid frame (estimator_stage.hpp).
void estimator_task() {
  if (!g_have_valid_frame) return;
  // kNoContactReset (a held or lifted robot) is not a fault: estimator_stage.hpp.
  if (estimator_run(g_latest_valid, g_imu_since_estimate, g_estimate) == EstimatorResult::kDiverged) {
    supervisor_raise(g_supervisor, Fault::kEstimatorDivergence);
  }
}

// Control (2 kHz): the walking controller (firmware/walking_stage.hpp) fills `request` in RUN;
// the gate turns the supervisor mode and the request into what is sent.
void control_task() {
  const FirmwareConfig& config = firmware_config();
  double request_Nm[hal::kNumDrives] = {};
  walking_stage_run(g_supervisor.mode == Mode::kRun && g_have_valid_frame, g_latest_valid, g_estimate, request_Nm);
  double velocity_rad_s[hal::kNumDrives];
  for (int i = 0; i < hal::kNumDrives; ++i) velocity_rad_s[i] = g_latest_valid.drive[i].velocity_rad_s;

  const GateResult result = gate_command(g_supervisor.mode, config.gate, request_Nm, velocity_rad_s, g_command);
  if (result == GateResult::kClamped) ++g_output.commands_clamped;
  if (result == GateResult::kRejectedNonFinite) {
    ++g_output.commands_rejected;
    supervisor_raise(g_supervisor, Fault::kCommandInvalid);
  }
  g_command.telemetry[0] = static_cast<int16_t>(g_supervisor.mode);
  hal::write_command(g_command);
  ++g_output.commands_sent;
}

// The scheduler counts every overrun; only a backend with real deadlines makes them a fault.
void on_task_overrun_fault(int /*task_index*/) {
  if (hal::overruns_are_faults()) supervisor_raise(g_supervisor, Fault::kTaskOverrun);
}

// The task table. Order within a tick matters: input first, then the estimator (every 4th tick)
// so that control on that tick uses an estimate from the very frame it acts on.
// Budgets are per-run limits in µs on the 2 kHz tick (500 µs in total).
constexpr TaskSpec kTasks[] = {
    {"sensor_input", 1, 0, 50, sensor_input_task},
    {"estimator", 4, 0, 300, estimator_task},
    {"control", 1, 0, 150, control_task},
};
constexpr int kTaskCount = static_cast<int>(sizeof kTasks / sizeof kTasks[0]);

// Tasks are timed with the task clock (hal.hpp): on a hosted backend, time the OS gave to other
// processes is not a task overrun (a missed deadline shows as stale frames instead).
constexpr ClockFunction kTaskClock = hal::task_clock_us;
Scheduler g_scheduler(kTasks, kTaskCount, firmware_config().scheduler, kTaskClock, on_task_overrun_fault);

}  // namespace

void firmware_init() {
#if defined(EIGEN_RUNTIME_NO_MALLOC)
  // Host builds: make any Eigen heap allocation in firmware code an assertion (see eigen_config.hpp).
  Eigen::internal::set_is_malloc_allowed(false);
#endif
  g_supervisor = SupervisorState{};
  g_input = InputStats{};
  g_output = OutputStats{};
  g_estimate = Estimate{};
  g_imu_since_estimate = ImuAccumulator{};
  estimator_reset();
  walking_stage_init();
  g_have_valid_frame = false;
  g_estop_engaged = false;
  g_measured_source_tick = 0;
  g_latest_valid = hal::SensorFrame{};
  g_command = hal::CommandFrame{};
  g_scheduler = Scheduler(kTasks, kTaskCount, firmware_config().scheduler, kTaskClock, on_task_overrun_fault);
}

void firmware_tick() { g_scheduler.run_tick(); }

const Scheduler& firmware_scheduler() { return g_scheduler; }
const SupervisorState& firmware_supervisor() { return g_supervisor; }
const InputStats& firmware_input_stats() { return g_input; }
const OutputStats& firmware_output_stats() { return g_output; }
const hal::SensorFrame& firmware_latest_valid_frame() { return g_latest_valid; }
const Estimate& firmware_estimate() { return g_estimate; }

void firmware_report() {
  char storage[320];  // the fault line: 11 faults with their names and counts
  TextBuffer line(storage, sizeof storage);
  const SchedulerState& s = g_scheduler.state();
  line.text("ticks ").uint(s.tick).text("  tick overruns ").uint(s.tick_overruns).text("  worst tick ")
      .uint(s.worst_tick_us).text(" us\n");
  hal::console_write(line.c_str());
  line.clear();
  line.padded("task", 14).padded("period", 8).padded("runs", 9).padded("overruns", 10)
      .padded("worst_us", 10).padded("mean_us", 10).text("budget_us\n");
  hal::console_write(line.c_str());
  for (int i = 0; i < g_scheduler.task_count(); ++i) {
    const TaskSpec& t = g_scheduler.task(i);
    const TaskStats& st = g_scheduler.stats(i);
    char number[24];
    TextBuffer field(number, sizeof number);
    line.clear();
    line.padded(t.name, 14);
    field.uint(t.period_ticks);
    line.padded(field.c_str(), 8);
    field.clear();
    field.uint(st.runs);
    line.padded(field.c_str(), 9);
    field.clear();
    field.uint(st.overruns);
    line.padded(field.c_str(), 10);
    field.clear();
    field.uint(st.worst_us);
    line.padded(field.c_str(), 10);
    field.clear();
    field.fixed(g_scheduler.mean_us(i), 3);
    line.padded(field.c_str(), 10);
    line.uint(t.budget_us).text("\n");
    hal::console_write(line.c_str());
  }
  line.clear();
  line.text("mode ").text(mode_name(g_supervisor.mode)).text("  frames accepted ").uint(g_input.frames_accepted)
      .text(" rejected ").uint(g_input.frames_rejected).text(" ticks without frame ")
      .uint(g_input.ticks_without_frame).text("\n");
  hal::console_write(line.c_str());
  line.clear();
  line.text("faults:");
  for (int f = 0; f < kFaultCount; ++f) {
    line.text(" ").text(fault_name(static_cast<Fault>(f))).text("=").uint(g_supervisor.fault_count[f]);
  }
  line.text("\n");
  hal::console_write(line.c_str());
  // The baked gaits the walking controller will track (gaits/gait_tables.hpp): linked into every
  // image, so the target's size and heap checks include them.
  const gaits::GaitTable* const baked[] = {&gaits::kGaitSteppingFull, &gaits::kGaitSteppingSimple};
  for (const gaits::GaitTable* g : baked) {
    line.clear();
    line.text("gait ").text(g->name).text(": ").text(g->model == gaits::GaitModel::kFull ? "full" : "simple")
        .text(" model, DS ").fixed(g->ds_duration_s, 3).text(" s + SS ").fixed(g->ss_duration_s, 3).text(" s, ")
        .uint(static_cast<uint32_t>(g->num_ds_nodes + g->num_ss_nodes)).text(" nodes, ").text(g->solver_status)
        .text(" after ").uint(static_cast<uint32_t>(g->iterations)).text(" iterations\n");
    hal::console_write(line.c_str());
  }
  const gaits::GaitLibrary& lib = gaits::kGaitLibrary;
  if (gaits::gait_library_is_valid(lib)) {
    const gaits::GaitLibraryEntry& last = lib.entries[lib.num_vx * lib.num_vy - 1];
    line.clear();
    line.text("gait library: ").uint(static_cast<uint32_t>(lib.num_vx)).text(" x ")
        .uint(static_cast<uint32_t>(lib.num_vy)).text(" entries, v_x ").fixed(lib.entries[0].vx_mps, 2).text(" .. ")
        .fixed(last.vx_mps, 2).text(" m/s, v_y ").fixed(lib.entries[0].vy_mps, 2).text(" .. ")
        .fixed(last.vy_mps, 2).text(" m/s\n");
    hal::console_write(line.c_str());
  }
}

}  // namespace fw
