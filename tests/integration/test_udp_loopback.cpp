// The firmware's UDP backend (build/host/cassie-fw-udp) and the simulator server
// (build/host/cassie-sim) as separate processes over 127.0.0.1, and each of them against this test
// playing the other end. Checks are made on what the programs print at exit (their parseable
// summary lines), on the server's binary log decoded here with the offsets of the protocol facts,
// and on datagrams this test sends and receives itself.
//
// Programs: build/host/cassie-sim and build/host/cassie-fw-udp relative to the CWD (the repository
// root under `make test`), or $CASSIE_SIM_BIN / $CASSIE_FW_UDP_BIN. Ports: free ones found by
// binding, starting from a PID-derived base (never 25000/25001), so concurrent runs do not clash.
// Every child is killed and reaped in teardown, also when a check fails.
#include <fcntl.h>
#include <netinet/in.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "hal/cassie_udp/datagram.hpp"
#include "hal/posix/udp_socket.hpp"

#include "CppUTest/TestHarness.h"

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;
using Summary = std::map<std::string, double>;

constexpr double kTicksPerSecond = 2000.0;
constexpr uint32_t kFirmwareModeRun = 1;        // fw::Mode::kRun, sent in telemetry[0]
constexpr uint32_t kFirmwareModeFaultStop = 3;  // fw::Mode::kFaultStop

// Lockstep reply timeout for runs whose subject is not the timeout itself: long enough that the
// scheduler of a loaded 2-core machine never fakes a lost reply (the default 500 µs is for a peer
// on a real-time clock; measured here under load, stalls of several ms occur).
constexpr const char* kPatientTimeoutUs = "100000";
constexpr const char* kLossTestTimeoutUs = "5000";

std::string program(const char* env_name, const char* fallback) {
  const char* value = std::getenv(env_name);
  return value != nullptr && *value != '\0' ? value : fallback;
}

std::string sim_program() { return program("CASSIE_SIM_BIN", "build/host/cassie-sim"); }
std::string firmware_program() { return program("CASSIE_FW_UDP_BIN", "build/host/cassie-fw-udp"); }

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string temp_path(const char* tag) {
  return "/tmp/cassie_udp_test_" + std::to_string(getpid()) + "_" + tag;
}

// A child process with stdout and stderr in one file.
struct Child {
  pid_t pid = -1;
  int status = 0;
  bool exited = false;
  std::string output_path;
  double run_time_s = 0.0;
  Clock::time_point start;
};

// Every child started and not yet reaped, by pid (values, not pointers: a failed check leaves the
// test body, and its Child objects, behind), and the files to remove; both handled in teardown.
std::vector<pid_t> g_live_pids;
std::vector<std::string> g_files;

void forget_pid(pid_t pid) {
  for (size_t i = 0; i < g_live_pids.size(); ++i) {
    if (g_live_pids[i] == pid) {
      g_live_pids.erase(g_live_pids.begin() + static_cast<long>(i));
      return;
    }
  }
}

bool spawn(Child& child, const std::string& path, const std::vector<std::string>& args, const char* tag) {
  child.output_path = temp_path(tag);
  g_files.push_back(child.output_path);
  std::vector<std::string> words;
  words.push_back(path);
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(&w[0]);
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, child.output_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  child.start = Clock::now();
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, path.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0 || pid <= 0) return false;
  child.pid = pid;
  g_live_pids.push_back(pid);
  return true;
}

bool poll_exit(Child& child) {
  if (child.exited || child.pid <= 0) return child.exited;
  if (waitpid(child.pid, &child.status, WNOHANG) == child.pid) {
    child.exited = true;
    child.run_time_s = std::chrono::duration<double>(Clock::now() - child.start).count();
    forget_pid(child.pid);
  }
  return child.exited;
}

// Waits up to `timeout_s` for the child to exit; kills it (SIGKILL) after that. True if it exited
// by itself with status 0.
bool wait_exit(Child& child, double timeout_s) {
  if (child.pid <= 0) return false;
  const Clock::time_point give_up = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                       std::chrono::duration<double>(timeout_s));
  while (!poll_exit(child)) {
    if (Clock::now() > give_up) {
      kill(child.pid, SIGKILL);
      waitpid(child.pid, &child.status, 0);
      child.exited = true;
      forget_pid(child.pid);
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return WIFEXITED(child.status) && WEXITSTATUS(child.status) == 0;
}

void stop_child(const Child& child, int signal_number) {
  if (child.pid > 0 && !child.exited) kill(child.pid, signal_number);
}

void reap_all() {
  for (pid_t pid : g_live_pids) {
    if (pid <= 0) continue;
    kill(pid, SIGKILL);
    waitpid(pid, nullptr, 0);
  }
  g_live_pids.clear();
  for (const std::string& f : g_files) std::remove(f.c_str());
  g_files.clear();
}

// Waits until `text` appears in the child's output (the server's "waiting for input" line).
bool wait_for_output(Child& child, const char* text, double timeout_s) {
  const Clock::time_point give_up = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                       std::chrono::duration<double>(timeout_s));
  while (Clock::now() < give_up) {
    if (read_text(child.output_path).find(text) != std::string::npos) return true;
    if (poll_exit(child)) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

// The key=value pairs of the last output line starting with `prefix`.
Summary parse_summary(const std::string& output, const std::string& prefix) {
  Summary summary;
  std::istringstream lines(output);
  std::string line;
  std::string found;
  while (std::getline(lines, line)) {
    if (line.compare(0, prefix.size(), prefix) == 0 && line.find('=') != std::string::npos) found = line;
  }
  std::istringstream words(found);
  std::string word;
  while (words >> word) {
    const size_t eq = word.find('=');
    if (eq == std::string::npos) continue;
    summary[word.substr(0, eq)] = std::strtod(word.c_str() + eq + 1, nullptr);
  }
  return summary;
}

double get(const Summary& s, const char* key) {
  const auto it = s.find(key);
  return it == s.end() ? std::nan("") : it->second;
}

// Free UDP ports on 127.0.0.1, searched from a PID-derived base.
uint16_t free_port() {
  static uint32_t next = 0;
  if (next == 0) next = 30000 + (static_cast<uint32_t>(getpid()) * 37U) % 25000U;
  for (int attempt = 0; attempt < 200; ++attempt) {
    const uint16_t candidate = static_cast<uint16_t>(30000 + (next++ - 30000) % 25000);
    if (candidate == 25000 || candidate == 25001) continue;
    sockaddr_in local{};
    posix_udp::make_endpoint("127.0.0.1", candidate, local);
    char error[100];
    const int fd = posix_udp::open_bound_socket(local, error, sizeof error);
    if (fd >= 0) {
      posix_udp::close_socket(fd);
      return candidate;
    }
  }
  return 0;
}

struct Pair {
  Child sim;
  Child firmware;
  Summary sim_summary;
  Summary fw_summary;
  std::string sim_output;
  std::string fw_output;
};

// Starts cassie-sim (lockstep or -r) with `sim_args`, waits until it listens, runs cassie-fw-udp
// against it with `fw_args`, waits for both to exit and parses their summaries.
void run_pair(Pair& pair, const std::vector<std::string>& sim_args, const std::vector<std::string>& fw_args) {
  const uint16_t sim_port = free_port();
  const uint16_t fw_port = free_port();
  CHECK(sim_port != 0 && fw_port != 0);
  // --idle-exit only as a safety net: the server is stopped with SIGTERM once the firmware is done.
  std::vector<std::string> s = {"-p", std::to_string(sim_port), "--idle-exit", "10"};
  s.insert(s.end(), sim_args.begin(), sim_args.end());
  CHECK_TEXT(spawn(pair.sim, sim_program(), s, "sim.txt"), ("cannot start " + sim_program()).c_str());
  CHECK_TEXT(wait_for_output(pair.sim, "waiting for input", 20.0), read_text(pair.sim.output_path).c_str());

  std::vector<std::string> f = {"-p", std::to_string(sim_port), "-c", std::to_string(fw_port)};
  f.insert(f.end(), fw_args.begin(), fw_args.end());
  CHECK_TEXT(spawn(pair.firmware, firmware_program(), f, "fw.txt"), ("cannot start " + firmware_program()).c_str());
  const bool fw_ok = wait_exit(pair.firmware, 60.0);
  // Grace for the server to answer the firmware's last command (nobody reads that reply).
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  stop_child(pair.sim, SIGTERM);
  const bool sim_ok = wait_exit(pair.sim, 10.0);
  pair.fw_output = read_text(pair.firmware.output_path);
  pair.sim_output = read_text(pair.sim.output_path);
  CHECK_TEXT(fw_ok, pair.fw_output.c_str());
  CHECK_TEXT(sim_ok, pair.sim_output.c_str());
  pair.fw_summary = parse_summary(pair.fw_output, "udp:");
  pair.sim_summary = parse_summary(pair.sim_output, "cassie-sim:");
  CHECK_TEXT(!pair.fw_summary.empty(), pair.fw_output.c_str());
  CHECK_TEXT(!pair.sim_summary.empty(), pair.sim_output.c_str());
}

bool output_has(const std::string& output, const char* text) { return output.find(text) != std::string::npos; }

// Server log records (host_sim/udp_server/agility_log.hpp; facts appendix): 697 bytes of packed
// cassie_out, then the packed cassie_user_in: torque[10] as float32 LE, telemetry[9] as int16 LE.
struct LoggedCommand {
  float torque_Nm[10];
  int16_t telemetry0;
};

std::vector<LoggedCommand> read_logged_commands(const std::string& path) {
  constexpr size_t kOut = 697;
  constexpr size_t kRecord = kOut + 58;
  const std::string bytes = read_text(path);
  std::vector<LoggedCommand> commands;
  for (size_t at = 0; at + kRecord <= bytes.size(); at += kRecord) {
    LoggedCommand c{};
    const unsigned char* in = reinterpret_cast<const unsigned char*>(bytes.data() + at + kOut);
    for (int i = 0; i < 10; ++i) {
      const uint32_t bits = static_cast<uint32_t>(in[4 * i]) | static_cast<uint32_t>(in[4 * i + 1]) << 8 |
                            static_cast<uint32_t>(in[4 * i + 2]) << 16 | static_cast<uint32_t>(in[4 * i + 3]) << 24;
      std::memcpy(&c.torque_Nm[i], &bits, sizeof bits);
    }
    c.telemetry0 = static_cast<int16_t>(static_cast<uint16_t>(in[40] | in[41] << 8));
    commands.push_back(c);
  }
  return commands;
}

// A UDP endpoint owned by the test.
struct TestSocket {
  int fd = -1;
  sockaddr_in local{};
  ~TestSocket() { posix_udp::close_socket(fd); }
  bool open(uint16_t port) {
    char error[120];
    posix_udp::make_endpoint("127.0.0.1", port, local);
    fd = posix_udp::open_bound_socket(local, error, sizeof error);
    return fd >= 0;
  }
  // Waits up to timeout_s for one datagram.
  bool receive(uint8_t* buffer, size_t capacity, size_t& length, sockaddr_in& from, double timeout_s) {
    const int64_t give_up = posix_udp::monotonic_ns() + static_cast<int64_t>(timeout_s * 1e9);
    for (;;) {
      if (posix_udp::receive_datagram(fd, buffer, capacity, length, from) == posix_udp::ReceiveStatus::kDatagram) {
        return true;
      }
      const int64_t left = give_up - posix_udp::monotonic_ns();
      if (left <= 0) return false;
      posix_udp::wait_readable(fd, left);
    }
  }
  void send(const uint8_t* bytes, size_t length, const sockaddr_in& to) {
    CHECK(posix_udp::send_datagram(fd, bytes, length, to));
  }
};

}  // namespace

TEST_GROUP(UdpLoopback) {
  void teardown() override { reap_all(); }
};

// Acceptance: 2 s of lockstep over loopback, every packet exchanged, clean sequence accounting.
TEST(UdpLoopback, LockstepTwoSecondsExchangesEveryPacketWithCleanSequenceAccounting) {
  Pair pair;
  run_pair(pair, {"-h"}, {"-d", "2", "-t", kPatientTimeoutUs});
  const Summary& fw = pair.fw_summary;
  const Summary& sim = pair.sim_summary;
  const double ticks = 2.0 * kTicksPerSecond;
  DOUBLES_EQUAL(ticks, get(fw, "ticks"), 0);
  // The firmware speaks first (one zero command), then one command per tick.
  DOUBLES_EQUAL(ticks + 1, get(fw, "sent"), 0);
  DOUBLES_EQUAL(get(fw, "sent"), get(sim, "received"), 0);
  CHECK(get(fw, "accepted") >= 0.999 * ticks);
  CHECK(get(sim, "replies") >= 0.999 * ticks);
  // Lockstep: one step per used command, one reply per step, each reply received.
  DOUBLES_EQUAL(get(sim, "accepted"), get(sim, "steps"), 0);
  DOUBLES_EQUAL(get(sim, "steps"), get(sim, "replies"), 0);
  DOUBLES_EQUAL(get(fw, "received"), get(fw, "accepted") + get(fw, "superseded"), 0);
  // Sequence: nothing lost or repeated, round trip one packet. The server's only "repeat" is the
  // firmware's first packet, header {0, 0}, against its fresh state {0, 0} (facts §2).
  DOUBLES_EQUAL(0, get(fw, "lost"), 0);
  DOUBLES_EQUAL(0, get(fw, "repeated"), 0);
  DOUBLES_EQUAL(1, get(fw, "max_delay"), 0);
  DOUBLES_EQUAL(get(fw, "accepted"), get(fw, "in_order"), 0);
  DOUBLES_EQUAL(0, get(sim, "lost"), 0);
  DOUBLES_EQUAL(1, get(sim, "repeated"), 0);
  DOUBLES_EQUAL(1, get(sim, "max_delay"), 0);
  DOUBLES_EQUAL(0, get(fw, "wrong_size") + get(fw, "foreign") + get(sim, "wrong_size"), 0);
  // The firmware ran on the simulated robot: RUN, every frame valid; the held pelvis stayed up.
  CHECK_TEXT(output_has(pair.fw_output, "mode RUN"), pair.fw_output.c_str());
  CHECK_TEXT(output_has(pair.fw_output, "sensor_stale=0"), pair.fw_output.c_str());
  CHECK(output_has(pair.fw_output, "rejected 0"));
  DOUBLES_EQUAL(1.0, get(sim, "pelvis_z"), 0.01);
  std::fprintf(stderr, "\n  [udp lockstep] %.0f ticks in %.3f s: %.0f packets/s each way\n", ticks,
               pair.firmware.run_time_s, ticks / pair.firmware.run_time_s);
}

// Acceptance: injected reply loss is counted by the firmware, and a loss of 2 % never adds up to
// the 10 ms stale limit, so the firmware stays in RUN.
TEST(UdpLoopback, InjectedReplyLossIsCountedByTheFirmwareWhichKeepsRunning) {
  Pair pair;
  run_pair(pair, {"-h", "--loss", "0.02", "--seed", "7"}, {"-d", "2", "-t", kLossTestTimeoutUs});
  const Summary& fw = pair.fw_summary;
  const Summary& sim = pair.sim_summary;
  const double dropped = get(sim, "dropped_loss");
  CHECK(dropped > 0.01 * 4000 && dropped < 0.03 * 4000);
  DOUBLES_EQUAL(get(sim, "steps"), get(sim, "replies") + dropped, 0);
  // Each dropped reply is a gap in the server's sequence numbers the firmware sees (the last
  // reply of the run may be dropped after the firmware's last tick: not seen), plus any reply
  // superseded in a drain.
  const double expected_lost = dropped + get(fw, "superseded");
  CHECK(get(fw, "lost") <= expected_lost);
  CHECK(get(fw, "lost") >= expected_lost - 1);
  // In lockstep a dropped reply can only end in the reply timeout: the tick runs without a frame.
  CHECK(get(fw, "timeouts") >= dropped - 1);
  DOUBLES_EQUAL(get(fw, "ticks") - get(fw, "accepted"), get(fw, "timeouts"), 0);
  // The command after a timeout goes out with the same header (the firmware's sequence number only
  // advances on a reply), so the server counts it as a repeat: one per command beyond the replies
  // received (if the server never had to skip a queued command).
  if (get(sim, "superseded") == 0) {
    DOUBLES_EQUAL(get(fw, "sent") - get(fw, "accepted"), get(sim, "repeated"), 0);
  }
  const std::string frameless = "ticks without frame " + std::to_string(static_cast<long>(get(fw, "timeouts")));
  CHECK_TEXT(output_has(pair.fw_output, frameless.c_str()), pair.fw_output.c_str());
  CHECK_TEXT(output_has(pair.fw_output, "mode RUN"), pair.fw_output.c_str());
  CHECK_TEXT(output_has(pair.fw_output, "sensor_stale=0"), pair.fw_output.c_str());
}

// Acceptance: no reply for 20 ms of simulated time → after 20 ticks without a valid frame the
// firmware takes the safe-mode timeout: FAULT_STOP (sensor_stale), zero torque from then on.
TEST(UdpLoopback, ReplyBlackoutTakesTheSafeModeTimeoutAndCommandsZeroTorque) {
  Pair pair;
  const std::string log_path = temp_path("blackout.log");
  g_files.push_back(log_path);
  run_pair(pair, {"-h", "--blackout", "0.5", "0.52", "-l", log_path}, {"-d", "1", "-t", kLossTestTimeoutUs});
  const Summary& fw = pair.fw_summary;
  const Summary& sim = pair.sim_summary;
  DOUBLES_EQUAL(40, get(sim, "dropped_blackout"), 0);  // steps ending at 0.5000 ... 0.5195 s
  CHECK(get(fw, "timeouts") >= 40);                      // each withheld reply: a tick without frame
  CHECK_TEXT(output_has(pair.fw_output, "mode FAULT_STOP"), pair.fw_output.c_str());
  CHECK_TEXT(output_has(pair.fw_output, "sensor_stale=1"), pair.fw_output.c_str());
  DOUBLES_EQUAL(0, get(sim, "max_torque_after_blackout"), 0);

  // The commands the server applied, step by step, from its log: RUN before the blackout, then
  // FAULT_STOP from the 20th tick without a frame on, and zero torque.
  const std::vector<LoggedCommand> log = read_logged_commands(log_path);
  DOUBLES_EQUAL(get(sim, "steps"), static_cast<double>(log.size()), 0);
  const size_t blackout_step = 999;  // the first step whose reply is withheld ends at 0.5 s
  size_t first_fault_stop = log.size();
  for (size_t k = 0; k < log.size(); ++k) {
    if (log[k].telemetry0 == static_cast<int16_t>(kFirmwareModeFaultStop)) {
      first_fault_stop = k;
      break;
    }
  }
  for (size_t k = 100; k <= blackout_step; ++k) {
    CHECK_EQUAL(static_cast<int16_t>(kFirmwareModeRun), log[k].telemetry0);
  }
  // Ticks without frame 1..20 apply at steps 1000..1019 (one command per step in lockstep); a
  // command superseded at the server would shift this by a step.
  CHECK(first_fault_stop >= blackout_step + 18 && first_fault_stop <= blackout_step + 23);
  for (size_t k = first_fault_stop; k < log.size(); ++k) {
    CHECK_EQUAL(static_cast<int16_t>(kFirmwareModeFaultStop), log[k].telemetry0);
    for (float torque : log[k].torque_Nm) CHECK(torque == 0.0f);
  }
}

// Real time on both ends: 2 kHz from the clock, never faster; the link carries frames.
TEST(UdpLoopback, RealTimeModesTickAtTwoKilohertzFromTheClock) {
  Pair pair;
  run_pair(pair, {"-h", "-r"}, {"-r", "-d", "0.5"});
  const Summary& fw = pair.fw_summary;
  const Summary& sim = pair.sim_summary;
  DOUBLES_EQUAL(1000, get(fw, "ticks"), 0);
  // Absolute deadlines: 1000 ticks cannot take less than 0.5 s (minus the first, immediate one).
  CHECK(pair.firmware.run_time_s >= 0.499);
  CHECK(pair.firmware.run_time_s < 5.0);
  CHECK(get(sim, "steps_per_s") <= 2000.0 * 1.01);
  // Only "it runs" from below: on 2 cores at load average 12 the server measured 1306 steps/s
  // (deadlines missed by more than a step restart the schedule instead of catching up).
  CHECK_TEXT(get(sim, "steps_per_s") >= 500.0, pair.sim_output.c_str());
  CHECK(get(fw, "accepted") >= 0.5 * get(fw, "ticks"));
  DOUBLES_EQUAL(0, get(fw, "wrong_size") + get(sim, "wrong_size"), 0);
}

// The firmware, against this test as the robot: wrong-size and malformed datagrams are rejected
// and counted by the codec, datagrams from another source are dropped as foreign, and only the
// valid replies are frames.
TEST(UdpLoopback, FirmwareRejectsAndCountsWrongSizeMalformedAndForeignDatagrams) {
  TestSocket robot;
  TestSocket stranger;
  CHECK(robot.open(free_port()));
  CHECK(stranger.open(free_port()));
  const uint16_t fw_port = free_port();
  const int ticks = 300;
  const int garbage_rounds = 50;
  Child firmware;
  CHECK(spawn(firmware, firmware_program(),
              {"-p", std::to_string(ntohs(robot.local.sin_port)), "-c", std::to_string(fw_port), "-n",
               std::to_string(ticks), "-t", kPatientTimeoutUs, "-q"},
              "fw_garbage.txt"));

  cassie_udp::PacketHeaderState header;
  cassie_udp::CodecCounters counters;
  cassie_udp::CassieUserIn command;
  const cassie_udp::CassieOut reply_message{};
  uint8_t rx[2048];
  uint8_t valid[cassie_udp::kCassieOutDatagramBytes];
  uint8_t garbage[cassie_udp::kCassieOutDatagramBytes + 1];
  std::memset(garbage, 0xA5, sizeof garbage);  // 0xA5 in every bool byte: not a packed message
  CHECK(cassie_udp::encode_cassie_out_datagram(reply_message, header, valid, sizeof valid) ==
        cassie_udp::DatagramStatus::kOk);
  int commands = 0;
  for (;;) {
    size_t length = 0;
    sockaddr_in from{};
    if (!robot.receive(rx, sizeof rx, length, from, 5.0)) break;
    CHECK(cassie_udp::decode_cassie_user_in_datagram(rx, length, header, command, counters) ==
          cassie_udp::DatagramStatus::kOk);
    ++commands;
    if (commands <= garbage_rounds) {
      stranger.send(valid, sizeof valid, from);  // a well-formed datagram, wrong source
      robot.send(garbage, 0, from);
      robot.send(garbage, cassie_udp::kCassieOutDatagramBytes - 1, from);
      robot.send(garbage, cassie_udp::kCassieOutDatagramBytes + 1, from);
      robot.send(garbage, cassie_udp::kCassieOutDatagramBytes, from);
    }
    CHECK(cassie_udp::encode_cassie_out_datagram(reply_message, header, valid, sizeof valid) ==
          cassie_udp::DatagramStatus::kOk);
    robot.send(valid, sizeof valid, from);
    if (commands == ticks + 1) break;  // the first zero command plus one per tick
  }
  CHECK(wait_exit(firmware, 10.0));
  const std::string output = read_text(firmware.output_path);
  const Summary fw = parse_summary(output, "udp:");
  CHECK_TEXT(!fw.empty(), output.c_str());
  CHECK_EQUAL(ticks + 1, commands);
  DOUBLES_EQUAL(3 * garbage_rounds, get(fw, "wrong_size"), 0);
  DOUBLES_EQUAL(garbage_rounds, get(fw, "non_boolean"), 0);
  DOUBLES_EQUAL(garbage_rounds, get(fw, "foreign"), 0);
  // Every tick got exactly its valid reply, in order.
  DOUBLES_EQUAL(ticks, get(fw, "accepted"), 0);
  DOUBLES_EQUAL(ticks + 5 * garbage_rounds, get(fw, "received"), 0);
  DOUBLES_EQUAL(0, get(fw, "superseded") + get(fw, "lost") + get(fw, "repeated") + get(fw, "timeouts"), 0);
  DOUBLES_EQUAL(1, get(fw, "max_delay"), 0);
  // And the firmware's own headers were right: its sequence numbers arrived in order here.
  UNSIGNED_LONGS_EQUAL(ticks, counters.sequence.in_order);
  UNSIGNED_LONGS_EQUAL(0, counters.sequence.lost_packets);
}

// The server, against this test as the controller: wrong-size datagrams are rejected and counted,
// never stepped and never answered; each valid command is one step and one reply to its sender.
TEST(UdpLoopback, SimServerRejectsAndCountsWrongSizeDatagramsAndAnswersOnlyCommands) {
  const uint16_t sim_port = free_port();
  TestSocket controller;
  CHECK(controller.open(free_port()));
  Child sim;
  CHECK(spawn(sim, sim_program(), {"-p", std::to_string(sim_port), "-h", "--idle-exit", "0.3"}, "sim_garbage.txt"));
  CHECK_TEXT(wait_for_output(sim, "waiting for input", 20.0), read_text(sim.output_path).c_str());
  sockaddr_in server{};
  posix_udp::make_endpoint("127.0.0.1", sim_port, server);

  const int rounds = 100;
  cassie_udp::PacketHeaderState header;
  cassie_udp::CodecCounters counters;
  cassie_udp::CassieOut reply;
  const cassie_udp::CassieUserIn zero{};
  uint8_t garbage[cassie_udp::kCassieOutDatagramBytes];
  std::memset(garbage, 0x5A, sizeof garbage);
  uint8_t command[cassie_udp::kCassieUserInDatagramBytes];
  uint8_t rx[2048];
  int replies = 0;
  for (int k = 0; k < rounds; ++k) {
    controller.send(garbage, 0, server);
    controller.send(garbage, cassie_udp::kCassieUserInDatagramBytes - 1, server);
    controller.send(garbage, cassie_udp::kCassieUserInDatagramBytes + 1, server);
    controller.send(garbage, cassie_udp::kCassieOutDatagramBytes, server);
    CHECK(cassie_udp::encode_cassie_user_in_datagram(zero, header, command, sizeof command) ==
          cassie_udp::DatagramStatus::kOk);
    controller.send(command, sizeof command, server);
    size_t length = 0;
    sockaddr_in from{};
    CHECK_TEXT(controller.receive(rx, sizeof rx, length, from, 5.0), "no reply from cassie-sim");
    CHECK(posix_udp::same_endpoint(from, server));
    CHECK(cassie_udp::decode_cassie_out_datagram(rx, length, header, reply, counters) ==
          cassie_udp::DatagramStatus::kOk);
    ++replies;
  }
  // Nothing more comes: garbage is never answered.
  size_t length = 0;
  sockaddr_in from{};
  CHECK_FALSE(controller.receive(rx, sizeof rx, length, from, 0.05));
  CHECK(wait_exit(sim, 10.0));
  const std::string output = read_text(sim.output_path);
  const Summary s = parse_summary(output, "cassie-sim:");
  CHECK_TEXT(!s.empty(), output.c_str());
  CHECK_EQUAL(rounds, replies);
  DOUBLES_EQUAL(4 * rounds, get(s, "wrong_size"), 0);
  DOUBLES_EQUAL(5 * rounds, get(s, "received"), 0);
  DOUBLES_EQUAL(rounds, get(s, "accepted"), 0);
  DOUBLES_EQUAL(rounds, get(s, "steps"), 0);
  DOUBLES_EQUAL(rounds, get(s, "replies"), 0);
  // The server's headers: one new sequence number per reply, echoing ours (delay 1 here).
  UNSIGNED_LONGS_EQUAL(rounds, counters.sequence.in_order);
  UNSIGNED_LONGS_EQUAL(1, counters.sequence.max_delay);
  DOUBLES_EQUAL(rounds - 1, get(s, "in_order"), 0);
  DOUBLES_EQUAL(0, get(s, "lost"), 0);
}

// The server in real time, against this test as a controller that sends one command and falls
// silent: the server keeps stepping at 2 kHz and replying with the same header (it only advances
// on a packet), and zeroes the command 10 ms after the last packet.
TEST(UdpLoopback, RealTimeServerZeroesTheCommandTenMillisecondsAfterTheLastPacket) {
  const uint16_t sim_port = free_port();
  TestSocket controller;
  CHECK(controller.open(free_port()));
  const std::string log_path = temp_path("rt_timeout.log");
  g_files.push_back(log_path);
  Child sim;
  CHECK(spawn(sim, sim_program(), {"-p", std::to_string(sim_port), "-h", "-r", "-l", log_path, "--idle-exit", "10"},
              "sim_rt_timeout.txt"));
  CHECK_TEXT(wait_for_output(sim, "waiting for input", 20.0), read_text(sim.output_path).c_str());
  sockaddr_in server{};
  posix_udp::make_endpoint("127.0.0.1", sim_port, server);

  cassie_udp::PacketHeaderState header;
  cassie_udp::CassieUserIn knee{};
  knee.torque[3] = 5.0;  // left knee, Nm
  uint8_t command[cassie_udp::kCassieUserInDatagramBytes];
  CHECK(cassie_udp::encode_cassie_user_in_datagram(knee, header, command, sizeof command) ==
        cassie_udp::DatagramStatus::kOk);
  controller.send(command, sizeof command, server);

  // Replies for 100 ms: all carry the server's first sequence number and our (zero) one.
  int replies = 0;
  bool headers_constant = true;
  const int64_t until = posix_udp::monotonic_ns() + 100000000;
  uint8_t rx[2048];
  while (posix_udp::monotonic_ns() < until) {
    size_t length = 0;
    sockaddr_in from{};
    if (!controller.receive(rx, sizeof rx, length, from, 0.01)) continue;
    ++replies;
    headers_constant = headers_constant && length == cassie_udp::kCassieOutDatagramBytes && rx[0] == 1 && rx[1] == 0;
  }
  stop_child(sim, SIGTERM);
  CHECK(wait_exit(sim, 10.0));
  const std::string output = read_text(sim.output_path);
  const Summary s = parse_summary(output, "cassie-sim:");
  CHECK_TEXT(!s.empty(), output.c_str());
  CHECK(replies >= 50);
  CHECK(headers_constant);
  DOUBLES_EQUAL(1, get(s, "accepted"), 0);
  DOUBLES_EQUAL(1, get(s, "input_timeouts"), 0);

  // The applied command, step by step: 5 Nm on the knee for at most 10 ms of steps, then zero.
  const std::vector<LoggedCommand> log = read_logged_commands(log_path);
  size_t held = 0;
  while (held < log.size() && log[held].torque_Nm[3] == 5.0f) ++held;
  CHECK(held >= 1 && held <= 21);
  CHECK(log.size() > held + 20);
  for (size_t k = held; k < log.size(); ++k) {
    for (float torque : log[k].torque_Nm) CHECK(torque == 0.0f);
  }
}
