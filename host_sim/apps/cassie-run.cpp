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
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "hal/posix/cli_args.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/scenario/scenario_run.hpp"

namespace {

constexpr const char* kUsage =
    "usage: cassie-run SCENARIO.scn [MORE.scn ...] --out DIR [--parents] [--frames DIR] [--fps N] [--size WxH]\n"
    "                  [--decimation N] [--no-plots]\n"
    "  --out DIR         output directory, created if missing (its parent must exist unless --parents)\n"
    "  --parents         create missing parent directories of --out and --frames\n"
    "  --frames DIR      PNG frames (one scenario only)   --fps N  frames per second (0 < N <= 1000)\n"
    "  --size WxH        frame size (16x16 .. 1920x1080)  --decimation N  one log row every N ticks (1..2000)\n"
    "  --no-plots        no gnuplot figures\n";

int usage(const std::string& why = "") {
  if (!why.empty()) std::fprintf(stderr, "cassie-run: %s\n", why.c_str());
  std::fputs(kUsage, stderr);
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

// Writes the whole file and checks every step, including the close (a full disk shows there).
bool write_text(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  const bool written = std::fwrite(text.data(), 1, text.size(), f) == text.size();
  const bool flushed = std::fflush(f) == 0;
  return (std::fclose(f) == 0) && written && flushed;
}

// Creates `dir` (one level, or with its parents if asked); an existing directory is fine.
bool make_directory(const std::string& dir, bool parents, std::string* error) {
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) return true;
  if (parents) {
    std::filesystem::create_directories(dir, ec);
  } else {
    std::filesystem::create_directory(dir, ec);
  }
  if (ec || !std::filesystem::is_directory(dir)) {
    *error = dir + ": cannot create directory (" + (ec ? ec.message() : std::string("not a directory")) +
             (parents ? ")" : "; --parents creates missing parents)");
    return false;
  }
  return true;
}

// gnuplot with an argument vector (fork/exec, no shell): the directory reaches the script as the
// string ARG1 (gnuplot -c), so no byte of it is ever interpreted as a command.
void plot(const std::string& dir) {
  const std::string script = find_plot_script();
  if (script.empty()) {
    std::fprintf(stderr, "cassie-run: tools/plot_sim.gp not found, no figures\n");
    return;
  }
  std::fflush(nullptr);
  const pid_t pid = fork();
  if (pid < 0) {
    std::fprintf(stderr, "cassie-run: fork failed (%s), no figures\n", std::strerror(errno));
    return;
  }
  if (pid == 0) {
    const char* argv[] = {"gnuplot", "-c", script.c_str(), dir.c_str(), nullptr};
    execvp(argv[0], const_cast<char* const*>(argv));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "cassie-run: gnuplot failed for %s (%s %d)\n", dir.c_str(),
                 WIFEXITED(status) ? "exit" : "signal", WIFEXITED(status) ? WEXITSTATUS(status) : WTERMSIG(status));
  }
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> scenario_paths;
  std::string out_dir, frames_dir, error;
  host_sim::RunOptions options;
  bool plots = true;
  bool parents = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool takes_value = a == "--out" || a == "--frames" || a == "--fps" || a == "--size" || a == "--decimation";
    if (takes_value && i + 1 >= argc) return usage(a + " needs a value");
    if (cli::is_help(argv[i])) {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--out") {
      out_dir = argv[++i];
      if (out_dir.empty()) return usage("--out: empty directory name");
    } else if (a == "--frames") {
      frames_dir = argv[++i];
      if (frames_dir.empty()) return usage("--frames: empty directory name");
    } else if (a == "--fps") {
      if (!cli::parse_double(a, argv[++i], 1e-3, 1000.0, &options.fps, &error)) return usage(error);
    } else if (a == "--size") {
      const std::string size = argv[++i];
      const size_t x = size.find('x');
      if (x == std::string::npos) return usage("--size: expected WxH, got '" + size + "'");
      if (!cli::parse_int("--size width", size.substr(0, x).c_str(), 16, 1920, &options.frame_width, &error) ||
          !cli::parse_int("--size height", size.substr(x + 1).c_str(), 16, 1080, &options.frame_height, &error)) {
        return usage(error);
      }
    } else if (a == "--decimation") {
      if (!cli::parse_int(a, argv[++i], 1, 2000, &options.log_decimation, &error)) return usage(error);
    } else if (a == "--no-plots") {
      plots = false;
    } else if (a == "--parents") {
      parents = true;
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option '" + a + "'");
    } else {
      scenario_paths.push_back(a);
    }
  }
  if (scenario_paths.empty()) return usage("no scenario given");
  if (out_dir.empty()) return usage("--out DIR is required");
  if (!frames_dir.empty() && scenario_paths.size() > 1) return usage("--frames takes one scenario");

  std::vector<host_sim::Scenario> scenarios(scenario_paths.size());
  for (size_t i = 0; i < scenario_paths.size(); ++i) {
    if (!host_sim::load_scenario_file(scenario_paths[i], &scenarios[i], &error)) {
      std::fprintf(stderr, "%s\n", error.c_str());
      return 1;
    }
  }
  // Each scenario writes into DIR/<name>/: two with one name would overwrite each other.
  std::set<std::string> names;
  for (const host_sim::Scenario& scenario : scenarios) {
    if (scenarios.size() > 1 && !names.insert(scenario.name).second) {
      std::fprintf(stderr, "cassie-run: two scenarios are named '%s' (%s): names must be unique\n",
                   scenario.name.c_str(), scenario.source.c_str());
      return 1;
    }
  }
  if (!make_directory(out_dir, parents, &error) || (!frames_dir.empty() && !make_directory(frames_dir, parents, &error))) {
    std::fprintf(stderr, "cassie-run: %s\n", error.c_str());
    return 1;
  }

  std::string aggregate = "\"scenarios\": [\n";
  std::string top_level;  // the walking scenario's summary (its name starts with "walking")
  for (size_t i = 0; i < scenarios.size(); ++i) {
    const host_sim::Scenario& scenario = scenarios[i];
    const std::string dir = scenarios.size() == 1 ? out_dir : out_dir + "/" + scenario.name;
    if (!make_directory(dir, false, &error)) {
      std::fprintf(stderr, "cassie-run: %s\n", error.c_str());
      return 1;
    }
    host_sim::RunOptions run = options;
    run.log_path = dir + "/log.csv";
    run.frames_dir = frames_dir;
    host_sim::RunResult result;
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
