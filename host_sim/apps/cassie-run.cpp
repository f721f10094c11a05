// cassie-run: the firmware closed-loop on the MuJoCo simulator, in one process, on scenarios.
//
//   cassie-run SCENARIO.scn --out DIR [--frames DIR] [--fps 30] [--size 640x480]
//              [--decimation N] [--no-plots]
//   cassie-run A.scn B.scn ... --out DIR        each into DIR/<name>/, DIR/summary.json aggregates
//
// Per scenario: log.csv (docs/simulation.md), summary.json, and figures pelvis_height.png,
// grf.png, mode.png (gnuplot, tools/plot_sim.gp). --frames writes PNG frames for
// tools/make_video.sh. Exit status 0 when every scenario ran (whatever the robot did), 1 on an
// error (bad scenario file, unwritable directory), 2 on bad arguments.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/scenario_run.hpp"

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: cassie-run SCENARIO.scn [MORE.scn ...] --out DIR [--frames DIR] [--fps N] [--size WxH]\n"
               "                  [--decimation N] [--no-plots]\n");
  return 2;
}

// tools/plot_sim.gp next to the build tree (build/host/cassie-run → ../../tools) or in the cwd.
std::string find_plot_script() {
  char exe[4096] = {};
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  std::vector<std::string> candidates;
  if (n > 0) candidates.push_back((std::filesystem::path(exe).parent_path() / "../../tools/plot_sim.gp").string());
  candidates.push_back("tools/plot_sim.gp");
  for (const std::string& c : candidates) {
    if (std::filesystem::exists(c)) return c;
  }
  return "";
}

bool write_text(const std::string& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  return static_cast<bool>(f);
}

void plot(const std::string& dir) {
  const std::string script = find_plot_script();
  if (script.empty()) {
    std::fprintf(stderr, "cassie-run: tools/plot_sim.gp not found, no figures\n");
    return;
  }
  const std::string command = "gnuplot -e \"dir='" + dir + "'\" '" + script + "'";
  if (std::system(command.c_str()) != 0) std::fprintf(stderr, "cassie-run: gnuplot failed (%s)\n", command.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> scenario_paths;
  std::string out_dir, frames_dir;
  host_sim::RunOptions options;
  bool plots = true;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--out" && has_value) {
      out_dir = argv[++i];
    } else if (a == "--frames" && has_value) {
      frames_dir = argv[++i];
    } else if (a == "--fps" && has_value) {
      options.fps = std::atof(argv[++i]);
      if (!(options.fps > 0.0)) return usage();
    } else if (a == "--size" && has_value) {
      if (std::sscanf(argv[++i], "%dx%d", &options.frame_width, &options.frame_height) != 2 ||
          options.frame_width < 16 || options.frame_height < 16 || options.frame_width > 1920 ||
          options.frame_height > 1080) {
        return usage();
      }
    } else if (a == "--decimation" && has_value) {
      options.log_decimation = std::atoi(argv[++i]);
      if (options.log_decimation < 1) return usage();
    } else if (a == "--no-plots") {
      plots = false;
    } else if (!a.empty() && a[0] == '-') {
      return usage();
    } else {
      scenario_paths.push_back(a);
    }
  }
  if (scenario_paths.empty() || out_dir.empty()) return usage();
  if (!frames_dir.empty() && scenario_paths.size() > 1) {
    std::fprintf(stderr, "cassie-run: --frames takes one scenario\n");
    return 2;
  }

  std::vector<host_sim::Scenario> scenarios(scenario_paths.size());
  for (size_t i = 0; i < scenario_paths.size(); ++i) {
    std::string error;
    if (!host_sim::load_scenario_file(scenario_paths[i], &scenarios[i], &error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
  }

  std::string aggregate = "\"scenarios\": [\n";
  std::string top_level;  // the walking scenario's summary (its name starts with "walking")
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const host_sim::Scenario& scenario = scenarios[i];
    const std::string dir = scenarios.size() == 1 ? out_dir : out_dir + "/" + scenario.name;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!frames_dir.empty()) std::filesystem::create_directories(frames_dir, ec);
    host_sim::RunOptions run = options;
    run.log_path = dir + "/log.csv";
    run.frames_dir = frames_dir;
    host_sim::RunResult result;
    std::string error;
    if (!host_sim::run_scenario(scenario, run, &result, &error)) {
      std::fprintf(stderr, "cassie-run: %s: %s\n", scenario.name.c_str(), error.c_str());
      return 1;
    }
    const std::string summary = host_sim::summary_json(scenario, result);
    if (!write_text(dir + "/summary.json", summary)) {
      std::fprintf(stderr, "cassie-run: cannot write %s/summary.json\n", dir.c_str());
      return 1;
    }
    aggregate += summary + (i + 1 < scenarios.size() ? ",\n" : "\n");
    if (top_level.empty() && scenario.name.rfind("walking", 0) == 0) top_level = summary;
    if (plots) plot(dir);
    std::printf("%-16s %5.2f s  %6.1fx real time (%5.1fx per CPU s)  mode %-10s  frames ok %u rejected %u missing %u  pelvis %.3f..%.3f m%s\n",
                scenario.name.c_str(), result.sim_time_s, result.real_time_factor, result.cpu_real_time_factor,
                fw::mode_name(result.supervisor.mode), result.input.frames_accepted, result.input.frames_rejected,
                result.input.ticks_without_frame, result.min_pelvis_height_m, result.max_pelvis_height_m,
                result.fell ? "  FELL" : "");
    if (result.walking.step_time_s > 0.0) {
      std::printf("%-16s steps %u  distance %.2f m  mean speed %.2f / %.2f m/s  speed error rms %.3f m/s  "
                  "velocity estimate rms %.3f m/s  COM height rms %.4f m\n",
                  "", result.walking.steps, result.walking.distance_m, result.walking.mean_forward_speed_mps,
                  result.walking.mean_lateral_speed_mps, result.walking.speed_error_rms_mps,
                  result.walking.velocity_estimate_rms_mps, result.walking.com_height_rms_error_m);
    }
    if (!result.render_error.empty()) std::fprintf(stderr, "cassie-run: no frames: %s\n", result.render_error.c_str());
    if (result.frames_written) std::printf("%d frames in %s\n", result.frames_written, frames_dir.c_str());
  }
  aggregate += "]";
  // Top level: the walking scenario's own fields (with its "walking" metrics), then every scenario.
  if (!top_level.empty()) {
    const size_t close = top_level.rfind('}');
    aggregate = top_level.substr(0, close) + ",\n  " + aggregate + "\n}\n";
  } else {
    aggregate = "{" + aggregate + "}\n";
  }
  if (scenarios.size() > 1 && !write_text(out_dir + "/summary.json", aggregate)) {
    std::fprintf(stderr, "cassie-run: cannot write %s/summary.json\n", out_dir.c_str());
    return 1;
  }
  return 0;
}
