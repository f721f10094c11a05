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

// Sensor input: accept the newest frame if it is plausible, otherwise keep the last valid one;
// escalate to kSensorStale when no valid frame arrived for stale_limit_ticks.
void sensor_input_task() {
  const FirmwareConfig& config = firmware_config();
  bool accepted = false;
  const hal::Status status = hal::read_sensors(g_incoming);
  if (status == hal::Status::kOk) {
    const FrameCheck check = validate_sensor_frame(g_incoming, config.validation);
    if (check == FrameCheck::kValid) {
      g_latest_valid = g_incoming;
      g_have_valid_frame = true;
      imu_accumulate(g_imu_since_estimate, g_latest_valid.imu);
      accepted = true;
      ++g_input.frames_accepted;
    } else {
      ++g_input.frames_rejected;
      if (check == FrameCheck::kNonFinite) {
        ++g_input.rejected_non_finite;
      } else if (check == FrameCheck::kImuOutOfRange || check == FrameCheck::kImuNotReady) {
        ++g_input.rejected_imu;
      } else {
        ++g_input.rejected_out_of_range;
      }
      supervisor_raise(g_supervisor, Fault::kSensorInvalid);
    }
  } else {
    ++g_input.ticks_without_frame;
    if (status == hal::Status::kError) ++g_input.backend_errors;
  }

  if (accepted) {
    g_input.consecutive_ticks_stale = 0;
  } else if (++g_input.consecutive_ticks_stale == config.stale_limit_ticks) {
    supervisor_raise(g_supervisor, Fault::kSensorStale);
  }
  supervisor_report_frame(g_supervisor, config.supervisor, accepted);

  // The e-stop is raised once per engagement (its response latches), not once per frame.
  if (accepted) {
    const bool engaged = g_latest_valid.radio.signal_good && g_latest_valid.radio.channel[8] < config.estop_threshold;
    if (engaged && !g_estop_engaged) supervisor_raise(g_supervisor, Fault::kEStop);
    g_estop_engaged = engaged;
  }
}

// Estimator (500 Hz): the contact-aided EKF on the newest valid frame (estimator_stage.hpp).
void estimator_task() {
  if (!g_have_valid_frame) return;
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

Scheduler g_scheduler(kTasks, kTaskCount, firmware_config().scheduler, hal::task_clock_us, on_task_overrun_fault);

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
  g_latest_valid = hal::SensorFrame{};
  g_command = hal::CommandFrame{};
  g_scheduler = Scheduler(kTasks, kTaskCount, firmware_config().scheduler, hal::now_us, on_task_overrun_fault);
}

void firmware_tick() { g_scheduler.run_tick(); }

const Scheduler& firmware_scheduler() { return g_scheduler; }
const SupervisorState& firmware_supervisor() { return g_supervisor; }
const InputStats& firmware_input_stats() { return g_input; }
const OutputStats& firmware_output_stats() { return g_output; }
const hal::SensorFrame& firmware_latest_valid_frame() { return g_latest_valid; }
const Estimate& firmware_estimate() { return g_estimate; }

void firmware_report() {
  char storage[160];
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
