// The estimator in the loop over Agility's UDP protocol (and, last, the walking firmware over it):
// build/host/cassie-fw-udp against build/host/cassie-sim in lockstep over 127.0.0.1, the firmware
// logging its estimate (--estimate-log) and the simulator its truth (--truth-log), both under the
// frame's source tick, compared tick by tick. A lockstep simulator runs as fast as the two processes let it (here
// anywhere from a tenth to twice real time), so an estimator timed by the wall clock integrates the
// IMU with the wrong Δt; timed by the frame count it does not.
//
// Motion: the robot released from the initial pose with its drives torque-off (the server plays
// `estop 0` from the scenario keys: SA engaged, the simulated drives' safe torque off, whatever the
// firmware commands): the legs fold and the pelvis falls almost freely, 3 m/s after 0.35 s, the
// IMU alone carrying the estimate — exactly where a Δt error shows (at 4.9 × real time a wall-clock
// Δt integrates a fifth of gravity). Compared over those first 0.35 s, before the body hits the
// floor (then the legs' contacts are no longer at the feet and the kinematic update is wrong for
// any estimator of this kind).
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "hal/posix/udp_socket.hpp"

#include "CppUTest/TestHarness.h"

extern char** environ;

namespace {

std::string program(const char* env_name, const char* fallback) {
  const char* value = std::getenv(env_name);
  return value != nullptr && *value != '\0' ? value : fallback;
}

std::string temp_path(const char* tag) { return "/tmp/cassie_est_udp_" + std::to_string(getpid()) + "_" + tag; }

std::vector<pid_t> g_children;
std::vector<std::string> g_files;

pid_t spawn(const std::string& path, std::vector<std::string> words, const std::string& output) {
  words.insert(words.begin(), path);
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(&w[0]);
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, output.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, path.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return -1;
  g_children.push_back(pid);
  return pid;
}

// Waits for `pid` to exit (SIGKILL after timeout_s); true on exit status 0.
bool wait_exit(pid_t pid, double timeout_s) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<int>(timeout_s * 1e3));
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) != pid) {
    if (std::chrono::steady_clock::now() > give_up) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  for (size_t i = 0; i < g_children.size(); ++i) {
    if (g_children[i] == pid) g_children.erase(g_children.begin() + static_cast<long>(i));
  }
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

uint16_t free_port(uint16_t after) {
  for (uint32_t p = after + 1u; p < 60000u; ++p) {
    sockaddr_in local{};
    posix_udp::make_endpoint("127.0.0.1", static_cast<uint16_t>(p), local);
    char error[100];
    const int fd = posix_udp::open_bound_socket(local, error, sizeof error);
    if (fd >= 0) {
      posix_udp::close_socket(fd);
      return static_cast<uint16_t>(p);
    }
  }
  return 0;
}

struct Pose {
  double p[3], q[4], v[3];
};

// Log lines "tick px py pz qw qx qy qz vx vy vz", by tick.
std::map<uint32_t, Pose> read_poses(const std::string& path) {
  std::map<uint32_t, Pose> poses;
  std::istringstream lines(read_text(path));
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream w(line);
    uint32_t tick = 0;
    Pose p{};
    if (w >> tick >> p.p[0] >> p.p[1] >> p.p[2] >> p.q[0] >> p.q[1] >> p.q[2] >> p.q[3] >> p.v[0] >> p.v[1] >> p.v[2]) {
      poses[tick] = p;
    }
  }
  return poses;
}

// The body z axis in the world of a wxyz quaternion (third column of R).
void z_axis(const double q[4], double z[3]) {
  const double w = q[0], x = q[1], y = q[2], k = q[3];
  z[0] = 2 * (x * k + w * y);
  z[1] = 2 * (y * k - w * x);
  z[2] = 1 - 2 * (x * x + y * y);
}

struct Comparison {
  int compared = 0;
  double tilt_max_deg = 0.0;
  double velocity_rms_m_s = 0.0;
  double velocity_max_m_s = 0.0;
  double speed_max_m_s = 0.0;  // of the truth
  double wall_s = 0.0;
  double sim_steps = 0.0;
};

struct PairRun {
  std::string truth, estimate;  // the simulator's truth log, the firmware's estimate log
  double wall_s = 0.0;
};

// Runs build/host/cassie-sim (server arguments `sim_args`) against build/host/cassie-fw-udp for
// `seconds` of lockstep ticks over 127.0.0.1; both must exit cleanly.
PairRun run_pair(const std::vector<std::string>& sim_args, double seconds) {
  static uint16_t last_port = static_cast<uint16_t>(40000 + getpid() % 10000);
  const uint16_t sim_port = free_port(last_port);
  const uint16_t fw_port = free_port(sim_port);
  last_port = fw_port;
  PairRun run;
  run.truth = temp_path("truth.txt");
  run.estimate = temp_path("estimate.txt");
  const std::string sim_out = temp_path("sim.txt"), fw_out = temp_path("fw.txt");
  g_files.insert(g_files.end(), {run.truth, run.estimate, sim_out, fw_out});
  std::vector<std::string> s = {"-p", std::to_string(sim_port), "--idle-exit", "10", "--truth-log", run.truth};
  s.insert(s.end(), sim_args.begin(), sim_args.end());
  const pid_t sim = spawn(program("CASSIE_SIM_BIN", "build/host/cassie-sim"), s, sim_out);
  CHECK(sim > 0);
  for (int i = 0; i < 4000 && read_text(sim_out).find("waiting for input") == std::string::npos; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const auto start = std::chrono::steady_clock::now();
  const pid_t fw = spawn(program("CASSIE_FW_UDP_BIN", "build/host/cassie-fw-udp"),
                         {"-p", std::to_string(sim_port), "-c", std::to_string(fw_port), "-d", std::to_string(seconds),
                          "-t", "100000", "-q", "--estimate-log", run.estimate},
                         fw_out);
  CHECK(fw > 0);
  const bool fw_ok = wait_exit(fw, 120.0);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  kill(sim, SIGTERM);
  const bool sim_ok = wait_exit(sim, 10.0);
  CHECK_TEXT(fw_ok, read_text(fw_out).c_str());
  CHECK_TEXT(sim_ok, read_text(sim_out).c_str());
  return run;
}

// Runs the pair for `seconds` of lockstep ticks with the drives torque-off (`estop 0`) and the extra
// server arguments, compares the estimate with the truth at the same ticks up to `window_s`.
Comparison run_and_compare(const std::vector<std::string>& sim_extra, double seconds, double window_s) {
  std::vector<std::string> args = {"--set", "estop 0"};
  args.insert(args.end(), sim_extra.begin(), sim_extra.end());
  const PairRun run = run_pair(args, seconds);
  Comparison c;
  c.wall_s = run.wall_s;
  const std::string& truth = run.truth;
  const std::string& estimate = run.estimate;
  const std::map<uint32_t, Pose> truth_poses = read_poses(truth);
  const std::map<uint32_t, Pose> estimates = read_poses(estimate);
  c.sim_steps = static_cast<double>(truth_poses.size());
  double e2 = 0.0;
  for (const auto& [tick, e] : estimates) {
    if (tick > window_s * 2000.0) break;
    const auto found = truth_poses.find(tick);
    if (found == truth_poses.end()) continue;
    const Pose& t = found->second;
    double ze[3], zt[3];
    z_axis(e.q, ze);
    z_axis(t.q, zt);
    const double dot = std::fmin(1.0, ze[0] * zt[0] + ze[1] * zt[1] + ze[2] * zt[2]);
    c.tilt_max_deg = std::fmax(c.tilt_max_deg, std::acos(dot) * 180.0 / M_PI);
    double d2 = 0.0, s2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      d2 += (e.v[i] - t.v[i]) * (e.v[i] - t.v[i]);
      s2 += t.v[i] * t.v[i];
    }
    e2 += d2;
    c.velocity_max_m_s = std::fmax(c.velocity_max_m_s, std::sqrt(d2));
    c.speed_max_m_s = std::fmax(c.speed_max_m_s, std::sqrt(s2));
    ++c.compared;
  }
  c.velocity_rms_m_s = c.compared > 0 ? std::sqrt(e2 / c.compared) : NAN;
  return c;
}

}  // namespace

TEST_GROUP(EstimatorUdp) {
  void teardown() override {
    for (pid_t pid : g_children) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
    g_children.clear();
    for (const std::string& f : g_files) std::remove(f.c_str());
    g_files.clear();
  }
};

// Lockstep, every reply delivered, with 5 % of the replies dropped by the server (the firmware's
// frames then skip ticks, counted from the packet header), and against a mismatched simulator:
// the estimate tracks the truth.
TEST(EstimatorUdp, LockstepEstimateTracksTheSimulatorTruthWithLostRepliesAndAMismatchedSimulator) {
  const double seconds = 0.5, window_s = 0.35;
  const Comparison clean = run_and_compare({}, seconds, window_s);
  const Comparison lossy = run_and_compare({"--loss", "0.05", "--seed", "7"}, seconds, window_s);
  std::printf("\n  UDP lockstep, %.1f s: %.0f steps in %.2f s wall (%.2f x real time); estimate vs truth over "
              "%d estimates: tilt max %.3f deg, velocity RMS %.4f m/s, max %.4f m/s (true speed up to %.2f m/s)\n",
              seconds, clean.sim_steps, clean.wall_s, clean.sim_steps / 2000.0 / clean.wall_s, clean.compared,
              clean.tilt_max_deg, clean.velocity_rms_m_s, clean.velocity_max_m_s, clean.speed_max_m_s);
  std::printf("  with 5 %% reply loss: tilt max %.3f deg, velocity RMS %.4f m/s, max %.4f m/s over %d estimates\n",
              lossy.tilt_max_deg, lossy.velocity_rms_m_s, lossy.velocity_max_m_s, lossy.compared);
  // A simulator unlike ours the way others are (--set, docs/simulation.md): a frame one step staler
  // (the reference simulator's), 1 ms actuation delay, joint damping × 1.5. The truth is logged
  // for the state the fresh frame would describe, so the stale frame adds its 0.5 ms of motion.
  const Comparison mismatched = run_and_compare({"--set", "sensor_delay_steps 1", "--set", "actuation_delay_ms 1",
                                                 "--set", "joint_damping_scale 1.5"},
                                                seconds, window_s);
  std::printf("  against a mismatched simulator: tilt max %.3f deg, velocity RMS %.4f m/s over %d estimates\n",
              mismatched.tilt_max_deg, mismatched.velocity_rms_m_s, mismatched.compared);
  CHECK(mismatched.compared > 170);
  CHECK(mismatched.tilt_max_deg < 0.1);
  CHECK(mismatched.velocity_rms_m_s < 0.02);
  CHECK(clean.compared > 170);
  CHECK(lossy.compared > 100);
  CHECK(clean.speed_max_m_s > 2.0);  // the pelvis really moves
  CHECK(clean.tilt_max_deg < 0.1);
  CHECK(clean.velocity_rms_m_s < 0.02);
  CHECK(lossy.tilt_max_deg < 0.1);
  CHECK(lossy.velocity_rms_m_s < 0.02);
}

// The walking firmware over the protocol (issue 20): cassie-fw-udp against cassie-sim in lockstep,
// the server playing a stepping scenario (stand 2 s, then SB step; seed 1, IMU noise, no hold), for
// 7 s: 5 s of stepping. No fall (pelvis above 0.7 m, tilt below 0.5 rad, the controller's own fall
// latch is 0.8 rad), and the pelvis sways sideways as stepping does (standing moves it by millimetres).
TEST(EstimatorUdp, WalkingFirmwareStepsFiveSecondsAgainstTheSimServer) {
  const std::string scenario = temp_path("stepping.scn");
  g_files.push_back(scenario);
  {
    std::ofstream out(scenario);
    out << "seed 1\nhold_pelvis off\nimu_noise on\nradio 0 9 0\nradio 2.0 9 1\n";
  }
  const PairRun run = run_pair({"--scenario", scenario}, 7.0);
  const std::map<uint32_t, Pose> truth = read_poses(run.truth);
  double z_min = 10.0, tilt_max = 0.0, y_min = 10.0, y_max = -10.0;
  for (const auto& [tick, pose] : truth) {
    double z[3];
    z_axis(pose.q, z);
    z_min = std::fmin(z_min, pose.p[2]);
    tilt_max = std::fmax(tilt_max, std::acos(std::fmin(1.0, z[2])));
    if (tick > 3.0 * 2000.0) {  // stepping, after the launch
      y_min = std::fmin(y_min, pose.p[1]);
      y_max = std::fmax(y_max, pose.p[1]);
    }
  }
  std::printf("\n  UDP walking, lockstep, 7 s (5 s stepping): %zu steps in %.2f s wall; pelvis min %.3f m, tilt max "
              "%.1f deg, lateral sway %.3f m\n",
              truth.size(), run.wall_s, z_min, tilt_max * 180.0 / M_PI, y_max - y_min);
  CHECK(truth.size() > 13900);
  CHECK(z_min > 0.7);
  CHECK(tilt_max < 0.5);
  CHECK(y_max - y_min > 0.02);
}
