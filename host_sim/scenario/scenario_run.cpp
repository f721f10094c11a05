#include "host_sim/scenario/scenario_run.hpp"

#include <chrono>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <memory>

#include "hal/hal.hpp"
#include "hal/host/host_backend.hpp"
#include "host_sim/log/sim_log.hpp"
#include "host_sim/scenario/walking_metrics.hpp"
#include "host_sim/render/offscreen_renderer.hpp"
#include "host_sim/render/png_writer.hpp"
#include "host_sim/scenario/scenario_player.hpp"
#include "host_sim/scenario/scenario_setup.hpp"

namespace host_sim {

namespace {

struct HookContext {
  ScenarioPlayer* player = nullptr;
  cassie_udp::CassieOut delivered{};
  StepEffects effects;
  uint64_t frames_dropped = 0;
};

void on_step(CassieSim& sim, cassie_udp::CassieOut& out, uint64_t /*tick*/, void* context) {
  HookContext& c = *static_cast<HookContext*>(context);
  c.effects = c.player->on_step(sim, out);
  if (c.effects.drop_frame) {
    hal::host::drop_frame();
    ++c.frames_dropped;
  }
  c.delivered = out;
}

double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

double seconds_between(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

struct Accumulator {
  uint64_t n = 0;
  double sum_us = 0.0, worst_us = 0.0;
  void add(double us) {
    ++n;
    sum_us += us;
    if (us > worst_us) worst_us = us;
  }
};

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (static_cast<unsigned char>(ch) < 0x20) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04x", ch);
      out += esc;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

// MuJoCo's warnings during a run: kept here instead of MuJoCo's default handler, which appends
// every one to MUJOCO_LOG.TXT (an unstable run otherwise grows that file every step).
std::string g_last_mujoco_warning;
void record_mujoco_warning(const char* text) { g_last_mujoco_warning = text != nullptr ? text : ""; }

// Why the simulation can no longer be trusted, or "" if it can: MuJoCo reset it (its bad-qpos /
// qvel / qacc check, which also sets the time back to 0), or its state is not finite.
std::string instability(const mjModel* m, const mjData* d, double previous_time_s) {
  static const struct {
    int index;
    const char* what;
  } kChecks[] = {{mjWARN_BADQPOS, "bad qpos"}, {mjWARN_BADQVEL, "bad qvel"}, {mjWARN_BADQACC, "bad qacc"}};
  for (const auto& c : kChecks) {
    if (d->warning[c.index].number > 0) {
      return std::string("MuJoCo reset the simulation (") + c.what + " at dof " +
             std::to_string(d->warning[c.index].lastinfo) + ")" +
             (g_last_mujoco_warning.empty() ? "" : ": " + g_last_mujoco_warning);
    }
  }
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) return "non-finite qpos[" + std::to_string(i) + "]";
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(d->qvel[i])) return "non-finite qvel[" + std::to_string(i) + "]";
  }
  if (!(d->time >= previous_time_s)) return "the simulation time went backwards (a reset)";
  return "";
}

// Restores MuJoCo's warning handler when the run ends, whichever way.
struct WarningHandlerScope {
  void (*previous)(const char*) = mju_user_warning;
  WarningHandlerScope() {
    g_last_mujoco_warning.clear();
    mju_user_warning = record_mujoco_warning;
  }
  ~WarningHandlerScope() { mju_user_warning = previous; }
};

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

}  // namespace

bool run_scenario(const Scenario& scenario, const RunOptions& options, RunResult* result, std::string* error) {
  *result = RunResult{};
  ScenarioSimSetup setup;
  if (!scenario_sim_setup(scenario, &setup, error)) return false;
  ScenarioPlayer player(scenario);
  HookContext hook;
  hook.player = &player;

  hal::host::Options backend;
  backend.mjcf_xml = setup.mjcf;
  backend.sim = setup.sim;
  backend.duration_s = scenario.duration_s;
  backend.on_step = on_step;
  backend.hook_context = &hook;
  hal::host::configure(backend);
  if (hal::init() != hal::Status::kOk) {
    if (error) *error = "host backend: " + hal::host::init_error();
    return false;
  }
  CassieSim& sim = *hal::host::simulator();
  if (!prepare_scenario_sim(scenario, sim, error)) return false;
  const WarningHandlerScope warnings;

  SimLogWriter log;
  if (!options.log_path.empty() && !log.open(options.log_path, error)) return false;
  if (options.log_text != nullptr) *options.log_text += sim_log_header();
  const int decimation = options.log_decimation > 0 ? options.log_decimation : scenario.log_decimation;

  std::unique_ptr<OffscreenRenderer> renderer;
  const int pelvis_body = mj_name2id(sim.model(), mjOBJ_BODY, "cassie-pelvis");
  if (!options.frames_dir.empty()) {
    renderer = OffscreenRenderer::create(sim.model(), options.frame_width, options.frame_height, &result->render_error);
  }
  std::vector<uint8_t> rgb;
  double next_frame_s = 0.0;

  fw::firmware_init();
  const fw::Scheduler& scheduler = fw::firmware_scheduler();
  const int task_count = scheduler.task_count();
  std::vector<uint32_t> runs_before(task_count);
  std::vector<Accumulator> by_mask(1u << task_count);
  Accumulator step_time;
  result->min_pelvis_height_m = 1e9;
  result->max_pelvis_height_m = -1e9;

  LogSample sample;
  sample.firmware_present = true;
  uint64_t tick = 0;
  using Clock = std::chrono::steady_clock;
  const Clock::time_point loop_start = Clock::now();
  const double cpu_start = process_cpu_s();
  double previous_time_s = sim.time_s();
  while (!hal::should_stop()) {
    const Clock::time_point t0 = Clock::now();
    hal::wait_next_tick();
    // An unstable simulation ends the scenario with an error (it would otherwise be reset by
    // MuJoCo every step and never reach its duration).
    const std::string unstable = instability(sim.model(), sim.data(), previous_time_s);
    if (!unstable.empty()) {
      if (error) {
        char at[48];
        std::snprintf(at, sizeof at, "%.4f", previous_time_s);
        *error = "simulation unstable at t = " + std::string(at) + " s (tick " + std::to_string(tick) + "): " + unstable;
      }
      return false;
    }
    previous_time_s = sim.time_s();
    const Clock::time_point t1 = Clock::now();
    for (int i = 0; i < task_count; ++i) runs_before[i] = scheduler.stats(i).runs;
    fw::firmware_tick();
    const Clock::time_point t2 = Clock::now();
    unsigned mask = 0;
    for (int i = 0; i < task_count; ++i) {
      if (scheduler.stats(i).runs != runs_before[i]) mask |= 1u << i;
    }
    by_mask[mask].add(seconds_between(t1, t2) * 1e6);
    step_time.add(seconds_between(t0, t1) * 1e6);

    const double z = sim.pelvis_truth().p_WB_m[2];
    result->min_pelvis_height_m = std::fmin(result->min_pelvis_height_m, z);
    result->max_pelvis_height_m = std::fmax(result->max_pelvis_height_m, z);
    result->final_pelvis_height_m = z;
    walking_metrics_update(&result->walking, sim.pelvis_truth(), fw::firmware_estimate(),
                           fw::firmware_supervisor().mode == fw::Mode::kRun, 0.0005);

    const bool logging = !options.log_path.empty() || options.log_text != nullptr;
    if (logging && (tick + 1) % static_cast<uint64_t>(decimation) == 0) {
      fill_log_truth(sim, &sample);
      sample.tick = tick;
      sample.out = hook.delivered;
      sample.frame_delivered = !hook.effects.drop_frame;
      sample.active_faults = hook.effects.active_faults;
      sample.mode = static_cast<int>(fw::firmware_supervisor().mode);
      const hal::SensorFrame& held = fw::firmware_latest_valid_frame();
      sample.frame_sequence = held.sequence;
      sample.frames_rejected = fw::firmware_input_stats().frames_rejected;
      const fw::Estimate& estimate = fw::firmware_estimate();
      for (int i = 0; i < 4; ++i) sample.fw_q_WB_wxyz[i] = estimate.q_WB_wxyz[i];
      for (int i = 0; i < 3; ++i) {
        sample.fw_p_WB_m[i] = estimate.p_WB_m[i];
        sample.fw_v_WB_W_m_s[i] = estimate.v_WB_W_m_s[i];
        sample.fw_w_WB_B_rad_s[i] = estimate.w_WB_B_rad_s[i];
      }
      for (int leg = 0; leg < 2; ++leg) sample.fw_contact[leg] = estimate.contact[leg];
      fill_walking_sample(&sample);
      const cassie_udp::CassieUserIn& command = hal::host::last_applied_command();
      for (int i = 0; i < 10; ++i) sample.command_Nm[i] = command.torque[i];
      log.write(sample);
      if (options.log_text != nullptr) *options.log_text += format_sim_log_row(sample);
      ++result->log_rows;
    }
    if (renderer && sim.time_s() + 1e-9 >= next_frame_s) {
      renderer->render(sim.data(), pelvis_body, CameraView{}, &rgb);
      char name[32];
      std::snprintf(name, sizeof name, "/frame_%05d.png", result->frames_written);
      if (!write_png_rgb(options.frames_dir + name, renderer->width(), renderer->height(), rgb.data(), error)) return false;
      ++result->frames_written;
      next_frame_s += 1.0 / options.fps;
    }
    ++tick;
  }
  result->wall_time_s = seconds_between(loop_start, Clock::now());
  result->cpu_time_s = process_cpu_s() - cpu_start;
  if (!log.close()) {
    if (error) *error = options.log_path + ": write failed (disk full?)";
    return false;
  }

  result->sim_steps = tick;
  result->sim_time_s = sim.time_s();
  result->real_time_factor = result->wall_time_s > 0.0 ? result->sim_time_s / result->wall_time_s : 0.0;
  result->cpu_real_time_factor = result->cpu_time_s > 0.0 ? result->sim_time_s / result->cpu_time_s : 0.0;
  result->sim_step_mean_us = step_time.n ? step_time.sum_us / step_time.n : 0.0;
  result->sim_step_worst_us = step_time.worst_us;
  result->fell = result->min_pelvis_height_m < kFallHeight_m;
  walking_metrics_finish(&result->walking);
  result->supervisor = fw::firmware_supervisor();
  result->input = fw::firmware_input_stats();
  result->output = fw::firmware_output_stats();
  result->frames_dropped = hook.frames_dropped;
  for (unsigned mask = 0; mask < by_mask.size(); ++mask) {
    const Accumulator& a = by_mask[mask];
    if (a.n == 0) continue;
    TickTiming t;
    for (int i = 0; i < task_count; ++i) {
      if (!(mask & (1u << i))) continue;
      if (!t.tasks.empty()) t.tasks += "+";
      t.tasks += scheduler.task(i).name;
    }
    if (t.tasks.empty()) t.tasks = "(none)";
    t.ticks = a.n;
    t.mean_us = a.sum_us / a.n;
    t.worst_us = a.worst_us;
    result->tick_timing.push_back(t);
  }
  return true;
}

// The walking fields of summary.json (host_sim/scenario/walking_metrics.hpp). The control and
// estimator worst cases are host wall times of fw::firmware_tick: ticks without the estimator
// (sensor input + control) and the extra of the ticks with it over their mean.
template <typename Field>
void walking_fields(const RunResult& r, Field&& field) {
  const WalkingSummary& w = r.walking;
  double control_worst = 0.0, control_mean = 0.0, est_worst = 0.0;
  for (const TickTiming& t : r.tick_timing) {
    if (t.tasks.find("estimator") == std::string::npos && t.tasks.find("control") != std::string::npos) {
      control_worst = std::fmax(control_worst, t.worst_us);
      control_mean = t.mean_us;
    }
  }
  for (const TickTiming& t : r.tick_timing) {
    if (t.tasks.find("estimator") != std::string::npos) est_worst = std::fmax(est_worst, t.worst_us - control_mean);
  }
  field("distance_m", json_number(w.distance_m));
  field("speed_error_rms_mps", json_number(w.speed_error_rms_mps));
  field("steps", std::to_string(w.steps));
  field("step_time_s", json_number(w.step_time_s));
  field("mean_forward_speed_mps", json_number(w.mean_forward_speed_mps));
  field("mean_lateral_speed_mps", json_number(w.mean_lateral_speed_mps));
  field("control_worst_us", json_number(control_worst));
  field("estimator_worst_us", json_number(est_worst));
  field("velocity_estimate_rms_mps", json_number(w.velocity_estimate_rms_mps));
  field("com_height_rms_error_m", json_number(w.com_height_rms_error_m));
  field("spring_deflection_rms_error_rad", json_number(w.spring_deflection_rms_error_rad));
}

std::string summary_json(const Scenario& scenario, const RunResult& r) {
  std::string j = "{\n";
  auto field = [&](const char* key, const std::string& value, bool last = false) {
    j += "  " + json_string(key) + ": " + value + (last ? "\n" : ",\n");
  };
  field("scenario", json_string(scenario.name));
  field("source", json_string(scenario.source));
  field("duration_s", json_number(scenario.duration_s));
  field("seed", std::to_string(scenario.seed));
  field("hold_pelvis", scenario.hold_pelvis ? "true" : "false");
  field("terrain", json_string(terrain_kind_name(scenario.terrain.kind)));
  field("sim_steps", std::to_string(r.sim_steps));
  field("sim_time_s", json_number(r.sim_time_s));
  field("wall_time_s", json_number(r.wall_time_s));
  field("real_time_factor", json_number(r.real_time_factor));
  field("cpu_time_s", json_number(r.cpu_time_s));
  field("cpu_real_time_factor", json_number(r.cpu_real_time_factor));
  field("sim_step_mean_us", json_number(r.sim_step_mean_us));
  field("sim_step_worst_us", json_number(r.sim_step_worst_us));

  std::string faults = "{";
  for (int f = 0; f < fw::kFaultCount; ++f) {
    faults += (f ? ", " : "") + json_string(fw::fault_name(static_cast<fw::Fault>(f))) + ": " +
              std::to_string(r.supervisor.fault_count[f]);
  }
  faults += "}";
  const std::string last_fault = r.supervisor.last_fault == fw::Fault::kCount
                                     ? std::string("null")
                                     : json_string(fw::fault_name(r.supervisor.last_fault));
  field("supervisor", "{\"final_mode\": " + json_string(fw::mode_name(r.supervisor.mode)) +
                          ", \"mode_changes\": " + std::to_string(r.supervisor.mode_changes) +
                          ", \"last_fault\": " + last_fault + ", \"operator_stops\": " +
                          std::to_string(r.supervisor.operator_stops) + ", \"operator_resets\": " +
                          std::to_string(r.supervisor.operator_resets) + ", \"fault_counts\": " + faults + "}");
  field("frames", "{\"accepted\": " + std::to_string(r.input.frames_accepted) +
                      ", \"rejected\": " + std::to_string(r.input.frames_rejected) +
                      ", \"rejected_non_finite\": " + std::to_string(r.input.rejected_non_finite) +
                      ", \"rejected_out_of_range\": " + std::to_string(r.input.rejected_out_of_range) +
                      ", \"rejected_imu\": " + std::to_string(r.input.rejected_imu) +
                      ", \"ticks_without_frame\": " + std::to_string(r.input.ticks_without_frame) +
                      ", \"rejected_encoder_jump\": " + std::to_string(r.input.rejected_encoder_jump) +
                      ", \"rejected_aux\": " + std::to_string(r.input.rejected_aux) +
                      ", \"rejected_frozen\": " + std::to_string(r.input.rejected_frozen) +
                      ", \"ticks_waiting_for_link\": " + std::to_string(r.input.ticks_waiting_for_link) +
                      ", \"frames_not_ready\": " + std::to_string(r.input.frames_not_ready) +
                      ", \"dropped_by_scenario\": " + std::to_string(r.frames_dropped) + "}");
  field("commands", "{\"sent\": " + std::to_string(r.output.commands_sent) +
                        ", \"clamped\": " + std::to_string(r.output.commands_clamped) +
                        ", \"rejected\": " + std::to_string(r.output.commands_rejected) + "}");
  field("pelvis_height_m", "{\"min\": " + json_number(r.min_pelvis_height_m) + ", \"max\": " +
                               json_number(r.max_pelvis_height_m) + ", \"final\": " +
                               json_number(r.final_pelvis_height_m) + "}");
  field("fell", r.fell ? "true" : "false");
  field("fall_threshold_m", json_number(kFallHeight_m));
  std::string timing = "[";
  for (size_t i = 0; i < r.tick_timing.size(); ++i) {
    const TickTiming& t = r.tick_timing[i];
    timing += std::string(i ? ", " : "") + "{\"tasks\": " + json_string(t.tasks) + ", \"ticks\": " +
              std::to_string(t.ticks) + ", \"mean_us\": " + json_number(t.mean_us) + ", \"worst_us\": " +
              json_number(t.worst_us) + "}";
  }
  field("firmware_tick_wall_us", timing + "]");
  field("udp", "{\"loss_fraction\": " + json_number(scenario.udp.loss_fraction) + ", \"latency_s\": " +
                   json_number(scenario.udp.latency_s) + ", \"blackout_start_s\": " +
                   json_number(scenario.udp.blackout_start_s) + ", \"blackout_duration_s\": " +
                   json_number(scenario.udp.blackout_duration_s) + "}");
  field("mismatch", "{\"mass_scale\": " + json_number(scenario.mismatch.mass_scale) + ", \"spring_scale\": " +
                        json_number(scenario.mismatch.spring_scale) + ", \"friction_scale\": " +
                        json_number(scenario.mismatch.friction_scale) + "}");
  walking_fields(r, [&](const char* key, const std::string& value) { field(key, value); });
  field("log_rows", std::to_string(r.log_rows));
  field("frames_written", std::to_string(r.frames_written), r.render_error.empty());
  if (!r.render_error.empty()) field("render_error", json_string(r.render_error), true);
  return j + "}\n";
}

}  // namespace host_sim
