// cassie-fidelity: plan versus execution of stepping-in-place runs (docs/walking.md, "Fidelity").
//
//   cassie-fidelity RUN_DIR [RUN_DIR ...] [--summary FILE] [--skip-steps N]
//
// Each RUN_DIR holds a cassie-run log (log.csv) of stepping in place; the log's gait_library column
// says which library the firmware ran, and the plan compared is that library's stepping-in-place
// gait (its (0, 0) plan, host_sim/fidelity/fidelity_metrics.hpp for what is compared). Per run it
// writes RUN_DIR/fidelity.json (the numbers), RUN_DIR/fidelity.csv (the per-row comparison),
// RUN_DIR/fidelity_steps.csv (per step) and RUN_DIR/plan_cycle.csv (the plan over two steps, the
// right leg as stance then as swing: the nominal limit cycle), and prints one line. --summary FILE
// adds the object "fidelity": {"full": {...}, "simple": {...}} to the JSON object in FILE (make sim:
// build/sim/summary.json), replacing an earlier one. Exit 0 on success, 1 on an error (unreadable log,
// missing column, two runs of one library), 2 on bad arguments.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gaits/gait_library.hpp"
#include "gaits/gait_table.hpp"
#include "hal/posix/cli_args.hpp"
#include "host_sim/fidelity/fidelity_metrics.hpp"
#include "host_sim/fidelity/log_table.hpp"
#include "host_sim/fidelity/plan_sampler.hpp"

namespace {

constexpr const char* kUsage =
    "usage: cassie-fidelity RUN_DIR [RUN_DIR ...] [--summary FILE] [--skip-steps N]\n"
    "  RUN_DIR         a cassie-run output directory of stepping in place (RUN_DIR/log.csv)\n"
    "  --summary FILE  add \"fidelity\": {<library>: {...}} to the JSON object in FILE\n"
    "  --skip-steps N  steps after the step command not counted (default 4, 0..100)\n";

int usage(const std::string& why = "") {
  if (!why.empty()) std::fprintf(stderr, "cassie-fidelity: %s\n", why.c_str());
  std::fputs(kUsage, stderr);
  return 2;
}

const char* model_name(int model) { return model == 0 ? "full" : model == 1 ? "simple" : "unknown"; }

// The stepping-in-place plan of a library: its table nearest to (v_x, v_y) = (0, 0).
const gaits::GaitTable* in_place_plan(int model) {
  if (model != 0 && model != 1) return nullptr;
  const gaits::GaitLibraryPlans& plans = model == 0 ? gaits::kGaitLibraryFullPlans : gaits::kGaitLibrarySimplePlans;
  const gaits::GaitTable* best = nullptr;
  for (int i = 0; i < plans.num_tables; ++i) {
    const gaits::GaitTable* t = plans.tables[i];
    if (best == nullptr || std::hypot(t->vx_mps, t->vy_mps) < std::hypot(best->vx_mps, best->vy_mps)) best = t;
  }
  return best;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::string csv(double v) {
  if (std::isnan(v)) return "nan";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v);
  return text;
}

// One CSV row of `values`, newline-terminated.
template <size_t N>
std::string csv_row(const double (&values)[N]) {
  std::string row;
  for (size_t i = 0; i < N; ++i) row += (i ? "," : "") + csv(values[i]);
  return row + "\n";
}

bool write_text(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool flushed = std::fflush(f) == 0;
  return (std::fclose(f) == 0) && written && flushed;
}

std::string result_json(const host_sim::FidelityResult& r, const gaits::GaitTable& plan, const std::string& dir) {
  std::string j = "{";
  auto field = [&](const char* key, const std::string& value) {
    j += std::string(j.size() > 1 ? ", " : "") + "\"" + key + "\": " + value;
  };
  field("gait_library", std::string("\"") + model_name(r.gait_model) + "\"");
  field("plan", std::string("\"") + plan.name + "\"");
  field("run", "\"" + dir + "\"");
  field("steps", std::to_string(r.steps));
  field("skip_steps", std::to_string(r.skip_steps));
  field("steps_counted", std::to_string(r.steps_counted));
  field("counted_from_s", num(r.counted_from_s));
  field("counted_to_s", num(r.counted_to_s));
  field("stepping_ended", r.stepping_ended ? "true" : "false");
  field("com_height_rms_error_m", num(r.com_height_rms_error_m));
  field("com_height_mean_error_m", num(r.com_height_mean_error_m));
  field("spring_deflection_rms_error_rad", num(r.spring_deflection_rms_error_rad));
  field("stance_shin_rms_error_rad", num(r.stance_shin_rms_error_rad));
  field("stance_heel_rms_error_rad", num(r.stance_heel_rms_error_rad));
  field("pelvis_height_ds_m", num(r.pelvis_height_ds_m));
  field("pelvis_height_ss_m", num(r.pelvis_height_ss_m));
  field("plan_pelvis_height_ds_m", num(r.plan_pelvis_height_ds_m));
  field("plan_pelvis_height_ss_m", num(r.plan_pelvis_height_ss_m));
  field("double_support_s", num(r.double_support_s));
  field("plan_double_support_s", num(r.plan_double_support_s));
  field("com_height_error_parts",
        "{\"tracking_mean_m\": " + num(r.com_tracking_mean_m) + ", \"tracking_rms_m\": " + num(r.com_tracking_rms_m) +
            ", \"desired_vs_plan_mean_m\": " + num(r.com_desired_vs_plan_mean_m) +
            ", \"desired_vs_plan_rms_m\": " + num(r.com_desired_vs_plan_rms_m) +
            ", \"deflection_mean_m\": " + num(r.com_deflection_mean_m) +
            ", \"deflection_rms_m\": " + num(r.com_deflection_rms_m) + "}");
  return j + "}";
}

std::string trace_csv(const host_sim::FidelityResult& r) {
  std::string s =
      "time_s,step,counted,domain,stance,phase,plan_t_s,double_support,pelvis_z_m,plan_pelvis_z_m,"
      "com_bar_above_stance_m,plan_com_bar_above_stance_m,stance_shin_rad,plan_stance_shin_rad,stance_heel_rad,"
      "plan_stance_heel_rad,right_knee_rad,right_knee_rate_rad_s,plan_right_knee_rad,plan_right_knee_rate_rad_s,"
      "right_hip_pitch_rad,right_hip_pitch_rate_rad_s,plan_right_hip_pitch_rad,plan_right_hip_pitch_rate_rad_s\n";
  for (const host_sim::FidelityTraceRow& t : r.trace) {
    const double values[] = {t.time_s, static_cast<double>(t.step), t.counted ? 1.0 : 0.0,
                             static_cast<double>(t.domain), static_cast<double>(t.stance), t.phase, t.plan_t_s,
                             t.double_support ? 1.0 : 0.0, t.pelvis_z_m, t.plan_pelvis_z_m, t.com_bar_above_stance_m,
                             t.plan_com_bar_above_stance_m, t.stance_shin_rad, t.plan_stance_shin_rad,
                             t.stance_heel_rad, t.plan_stance_heel_rad, t.right_knee_rad, t.right_knee_rate_rad_s,
                             t.plan_right_knee_rad, t.plan_right_knee_rate_rad_s, t.right_hip_pitch_rad,
                             t.right_hip_pitch_rate_rad_s, t.plan_right_hip_pitch_rad,
                             t.plan_right_hip_pitch_rate_rad_s};
    s += csv_row(values);
  }
  return s;
}

std::string steps_csv(const host_sim::FidelityResult& r) {
  std::string s = "step,t_start_s,duration_s,double_support_s,plan_double_support_s,counted\n";
  for (const host_sim::FidelityStep& st : r.step_list) {
    s += std::to_string(st.index) + "," + csv(st.t_start_s) + "," + csv(st.duration_s) + "," +
         csv(st.double_support_s) + "," + csv(r.plan_double_support_s) + "," + (st.counted ? "1" : "0") + "\n";
  }
  return s;
}

// The plan over two steps at 1 ms: the right leg as the stance leg (table leg 0), then as the swing
// leg (table leg 1); t from the first step's start.
bool plan_cycle_csv(const gaits::GaitTable& plan, std::string* out) {
  std::string s = "t_s,step,domain,right_knee_rad,right_knee_rate_rad_s,right_hip_pitch_rad,right_hip_pitch_rate_rad_s,"
                  "pelvis_z_m,com_bar_above_stance_m,stance_shin_rad,stance_heel_rad\n";
  const double step_s = host_sim::plan_time_s(plan, host_sim::PlanDomain::kSingleSupport, 1.0) -
                        host_sim::plan_time_s(plan, host_sim::PlanDomain::kDoubleSupport, 0.0);
  for (int step = 0; step < 2; ++step) {
    const int leg = step == 0 ? 0 : 1;
    for (int d = 0; d < 2; ++d) {
      const host_sim::PlanDomain domain = static_cast<host_sim::PlanDomain>(d);
      const double t0 = host_sim::plan_time_s(plan, domain, 0.0), t1 = host_sim::plan_time_s(plan, domain, 1.0);
      const int n = std::max(1, static_cast<int>(std::ceil((t1 - t0) / 1e-3)));
      for (int i = 0; i <= n; ++i) {
        host_sim::PlanPoint p;
        if (!host_sim::sample_plan(plan, domain, t0 + (t1 - t0) * i / n, &p)) return false;
        const double values[] = {step * step_s + p.t_s, static_cast<double>(step), static_cast<double>(d),
                                 p.knee_rad[leg], p.knee_rate_rad_s[leg], p.hip_pitch_rad[leg],
                                 p.hip_pitch_rate_rad_s[leg], p.pelvis_z_m, p.com_bar_above_foot_m[0], p.shin_rad[0],
                                 p.heel_rad[0]};
        s += csv_row(values);
      }
    }
  }
  *out = s;
  return true;
}

// Issue 20's fidelity criteria, each a measured comparison: the full-model gait tracks its plan
// (COM height RMS < 1 cm, stance springs RMS < 0.02 rad); the simple-model gait shows the paper's
// Fig. 4 effect, the pelvis lower than planned and double support longer than planned, and (what
// makes it the simple model's effect) both more so than with the full-model gait.
std::string acceptance_json(const host_sim::FidelityResult& full, const host_sim::FidelityResult& simple) {
  auto drop = [](const host_sim::FidelityResult& r) {
    return 0.5 * ((r.plan_pelvis_height_ds_m - r.pelvis_height_ds_m) + (r.plan_pelvis_height_ss_m - r.pelvis_height_ss_m));
  };
  auto yes = [](bool b) { return b ? std::string("true") : std::string("false"); };
  return "{\"full_com_height_rms_below_0_01_m\": " + yes(full.com_height_rms_error_m < 0.01) +
         ", \"full_spring_deflection_rms_below_0_02_rad\": " + yes(full.spring_deflection_rms_error_rad < 0.02) +
         ", \"simple_pelvis_drop_m\": " + num(drop(simple)) + ", \"full_pelvis_drop_m\": " + num(drop(full)) +
         ", \"simple_pelvis_below_plan\": " + yes(drop(simple) > 0.0) +
         ", \"simple_double_support_longer_than_plan\": " +
         yes(simple.double_support_s > simple.plan_double_support_s) +
         ", \"simple_drops_more_than_full\": " + yes(drop(simple) > drop(full)) +
         ", \"simple_double_support_longer_than_full\": " + yes(simple.double_support_s > full.double_support_s) + "}";
}

// Inserts (or replaces) "fidelity": OBJECT as the last member of the JSON object in `path`.
bool add_to_summary(const std::string& path, const std::string& object, std::string* error) {
  std::ifstream in(path);
  if (!in) {
    *error = path + ": cannot open";
    return false;
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  const size_t old = text.find("\n  \"fidelity\": ");
  if (old != std::string::npos) {
    // Written by an earlier run of this tool: the last member, up to the closing brace.
    const size_t close = text.rfind('}');
    text = text.substr(0, old) + "\n" + text.substr(close);
    const size_t comma = text.rfind(',', old);
    if (comma != std::string::npos && comma + 1 == old) text.erase(comma, 1);
  }
  const size_t close = text.rfind('}');
  if (close == std::string::npos) {
    *error = path + ": not a JSON object";
    return false;
  }
  size_t last = close;
  while (last > 0 && (text[last - 1] == '\n' || text[last - 1] == ' ')) --last;
  const bool empty = last > 0 && text[last - 1] == '{';
  text = text.substr(0, last) + (empty ? "\n" : ",\n") + "  \"fidelity\": " + object + "\n}\n";
  if (!write_text(path, text)) {
    *error = path + ": write failed";
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> dirs;
  std::string summary, error;
  int skip_steps = host_sim::kFidelitySkipSteps;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (cli::is_help(argv[i])) {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--summary" || a == "--skip-steps") {
      if (i + 1 >= argc) return usage(a + " needs a value");
      if (a == "--summary") {
        summary = argv[++i];
        if (summary.empty()) return usage("--summary: empty file name");
      } else if (!cli::parse_int(a, argv[++i], 0, 100, &skip_steps, &error)) {
        return usage(error);
      }
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option '" + a + "'");
    } else {
      dirs.push_back(a);
    }
  }
  if (dirs.empty()) return usage("no run directory given");

  std::string object = "{\"skip_steps\": " + std::to_string(skip_steps);
  bool seen[2] = {false, false};
  host_sim::FidelityResult results[2];
  for (const std::string& dir : dirs) {
    host_sim::LogTable log;
    host_sim::FidelityResult r;
    if (!host_sim::read_log_table(dir + "/log.csv", &log, &error)) {
      std::fprintf(stderr, "cassie-fidelity: %s\n", error.c_str());
      return 1;
    }
    const int gait_col = log.column("gait_library");
    const int model = gait_col >= 0 && !log.rows.empty() && std::fabs(log.rows[0][gait_col]) < 10.0
                          ? static_cast<int>(log.rows[0][gait_col])
                          : -1;
    const gaits::GaitTable* plan = in_place_plan(model);
    if (plan == nullptr) {
      std::fprintf(stderr, "cassie-fidelity: %s/log.csv: no gait_library column or no firmware in the run\n", dir.c_str());
      return 1;
    }
    if (seen[model]) {
      std::fprintf(stderr, "cassie-fidelity: two runs of the %s library\n", model_name(model));
      return 1;
    }
    seen[model] = true;
    if (!host_sim::compute_fidelity(log, *plan, skip_steps, &r, &error)) {
      std::fprintf(stderr, "cassie-fidelity: %s: %s\n", dir.c_str(), error.c_str());
      return 1;
    }
    std::string cycle;
    if (!plan_cycle_csv(*plan, &cycle) || !write_text(dir + "/plan_cycle.csv", cycle) ||
        !write_text(dir + "/fidelity.csv", trace_csv(r)) || !write_text(dir + "/fidelity_steps.csv", steps_csv(r))) {
      std::fprintf(stderr, "cassie-fidelity: cannot write the fidelity files in %s\n", dir.c_str());
      return 1;
    }
    const std::string json = result_json(r, *plan, dir);
    if (!write_text(dir + "/fidelity.json", json + "\n")) {
      std::fprintf(stderr, "cassie-fidelity: cannot write %s/fidelity.json\n", dir.c_str());
      return 1;
    }
    object += std::string(", \"") + model_name(model) + "\": " + json;
    results[model] = r;
    std::printf("fidelity %-6s %2d of %2d steps (first %d skipped%s)  COM height rms %.4f m (mean %+.4f)  "
                "stance springs rms %.4f rad (shin %.4f, heel %.4f)  pelvis DS/SS %.3f/%.3f m (plan %.3f/%.3f)  "
                "double support %.3f s (plan %.3f)\n",
                model_name(model), r.steps_counted, r.steps, skip_steps, r.stepping_ended ? ", stepping ended" : "",
                r.com_height_rms_error_m, r.com_height_mean_error_m, r.spring_deflection_rms_error_rad,
                r.stance_shin_rms_error_rad, r.stance_heel_rms_error_rad, r.pelvis_height_ds_m, r.pelvis_height_ss_m,
                r.plan_pelvis_height_ds_m, r.plan_pelvis_height_ss_m, r.double_support_s, r.plan_double_support_s);
  }
  if (seen[0] && seen[1]) {
    const std::string verdict = acceptance_json(results[0], results[1]);
    object += ", \"acceptance\": " + verdict;
    std::printf("fidelity acceptance %s\n", verdict.c_str());
  }
  object += "}";
  if (!summary.empty() && !add_to_summary(summary, object, &error)) {
    std::fprintf(stderr, "cassie-fidelity: %s\n", error.c_str());
    return 1;
  }
  return 0;
}
