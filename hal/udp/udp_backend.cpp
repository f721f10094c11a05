// hal:: functions of the Agility UDP backend (udp_backend.hpp).
#include "hal/udp/udp_backend.hpp"

#include <csignal>
#include <cstdio>
#include <cstring>

#include "hal/cassie_udp/frame_conversion.hpp"
#include "hal/hal.hpp"
#include "hal/posix/udp_socket.hpp"

namespace hal {

namespace {

constexpr int64_t kTickPeriod_ns = 500000;  // 2 kHz (protocol facts §3)
// A drain reads at most this many datagrams (fixed bound; a flood cannot hold the tick forever).
constexpr int kMaxDatagramsPerDrain = 64;
// Larger than any valid datagram, so oversize ones are still seen (and reported by their size).
constexpr size_t kReceiveBufferBytes = 2048;

udp::Options g_options;
udp::LinkStats g_stats;
char g_init_error[160] = "";
volatile std::sig_atomic_t g_stop_requested = 0;

int g_fd = -1;
sockaddr_in g_remote{};
cassie_udp::PacketHeaderState g_header;
cassie_udp::CassieOut g_out;
bool g_frame_ready = false;
bool g_connected = false;
uint32_t g_frame_sequence = 0;
uint32_t g_frame_time_us = 0;
uint32_t g_source_tick = 0;      // the peer's 2 kHz tick of the newest frame (SensorFrame::source_tick)
uint32_t g_real_time_tick = 0;   // real time: 2 kHz periods elapsed on our clock since init
uint8_t g_last_command[cassie_udp::kCassieUserInDatagramBytes] = {};
bool g_command_since_last_tick = false;
int64_t g_deadline_ns = 0;

uint8_t g_rx[kReceiveBufferBytes];
uint8_t g_candidate[cassie_udp::kCassieOutDatagramBytes];
cassie_udp::CassieOut g_scratch_out;

void send_last_command() {
  if (posix_udp::send_datagram(g_fd, g_last_command, sizeof g_last_command, g_remote)) {
    ++g_stats.sent;
  } else {
    ++g_stats.send_errors;
  }
}

// Reads everything queued. A datagram is a candidate if the codec would accept it (tried on
// copies of the header state and counters, so only the datagram finally used advances them);
// the newest candidate wins, as in Agility's get_newest_packet. Every rejection is recorded by
// decoding the datagram for real: a rejected decode changes nothing but its counter.
// Returns true if a new frame was taken.
bool drain_socket() {
  bool have_candidate = false;
  for (int i = 0; i < kMaxDatagramsPerDrain; ++i) {
    size_t length = 0;
    sockaddr_in from{};
    const posix_udp::ReceiveStatus status = posix_udp::receive_datagram(g_fd, g_rx, sizeof g_rx, length, from);
    if (status == posix_udp::ReceiveStatus::kEmpty) break;
    if (status == posix_udp::ReceiveStatus::kError) {
      ++g_stats.receive_errors;
      break;
    }
    ++g_stats.received;
    if (!posix_udp::same_endpoint(from, g_remote)) {
      ++g_stats.foreign;
      continue;
    }
    cassie_udp::PacketHeaderState trial_header = g_header;
    cassie_udp::CodecCounters trial_counters = g_stats.codec;
    if (cassie_udp::decode_cassie_out_datagram(g_rx, length, trial_header, g_scratch_out, trial_counters) ==
        cassie_udp::DatagramStatus::kOk) {
      if (have_candidate) ++g_stats.superseded;
      std::memcpy(g_candidate, g_rx, sizeof g_candidate);
      have_candidate = true;
    } else {
      cassie_udp::decode_cassie_out_datagram(g_rx, length, g_header, g_scratch_out, g_stats.codec);
    }
  }
  if (!have_candidate) return false;
  cassie_udp::decode_cassie_out_datagram(g_candidate, sizeof g_candidate, g_header, g_out, g_stats.codec);
  g_frame_ready = true;
  g_frame_time_us = now_us();
  g_source_tick = udp::frame_source_tick(g_options.real_time, g_source_tick, g_header.seq_num_in_diff,
                                         g_real_time_tick);
  if (!g_connected) {
    g_connected = true;
    if (!g_options.quiet) console_write("cassie-fw-udp: connected\n");
  }
  return true;
}

void wait_lockstep() {
  const int64_t give_up_ns = posix_udp::monotonic_ns() + static_cast<int64_t>(g_options.reply_timeout_us) * 1000;
  for (;;) {
    if (drain_socket() || g_stop_requested) return;
    const int64_t remaining_ns = give_up_ns - posix_udp::monotonic_ns();
    if (remaining_ns <= 0) break;
    posix_udp::wait_readable(g_fd, remaining_ns);
  }
  ++g_stats.timeouts;
}

void wait_real_time() {
  g_deadline_ns += kTickPeriod_ns;
  const int64_t now_ns = posix_udp::monotonic_ns();
  ++g_real_time_tick;
  if (now_ns > g_deadline_ns + kTickPeriod_ns) {
    // More than a whole tick behind: start again from now rather than run a burst of ticks. The
    // periods skipped still passed on the peer's clock (the wall clock in real time).
    ++g_stats.late_ticks;
    g_real_time_tick += static_cast<uint32_t>((now_ns - g_deadline_ns) / kTickPeriod_ns);
    g_deadline_ns = now_ns;
  } else if (now_ns < g_deadline_ns) {
    posix_udp::sleep_until_ns(g_deadline_ns);
  }
  drain_socket();
}

}  // namespace

namespace udp {

void configure(const Options& options) { g_options = options; }
const LinkStats& link_stats() { return g_stats; }
void request_stop() { g_stop_requested = 1; }
const char* init_error() { return g_init_error; }

void format_link_stats(const LinkStats& s, char* text, unsigned text_size) {
  const cassie_udp::SequenceCounters& q = s.codec.sequence;
  std::snprintf(text, text_size,
                "udp: ticks=%llu sent=%llu resent=%llu received=%llu accepted=%u wrong_size=%u non_boolean=%u "
                "foreign=%llu superseded=%llu timeouts=%llu late_ticks=%llu in_order=%u repeated=%u lost=%u "
                "loss_events=%u max_delay=%u send_errors=%llu receive_errors=%llu\n",
                static_cast<unsigned long long>(s.ticks), static_cast<unsigned long long>(s.sent),
                static_cast<unsigned long long>(s.resent), static_cast<unsigned long long>(s.received),
                static_cast<unsigned>(s.codec.accepted), static_cast<unsigned>(s.codec.wrong_size),
                static_cast<unsigned>(s.codec.non_boolean), static_cast<unsigned long long>(s.foreign),
                static_cast<unsigned long long>(s.superseded), static_cast<unsigned long long>(s.timeouts),
                static_cast<unsigned long long>(s.late_ticks), static_cast<unsigned>(q.in_order),
                static_cast<unsigned>(q.repeated), static_cast<unsigned>(q.lost_packets),
                static_cast<unsigned>(q.loss_events), static_cast<unsigned>(q.max_delay),
                static_cast<unsigned long long>(s.send_errors), static_cast<unsigned long long>(s.receive_errors));
}

}  // namespace udp

Status init() {
  g_stats = udp::LinkStats{};
  g_header = cassie_udp::PacketHeaderState{};
  g_frame_ready = false;
  g_connected = false;
  g_frame_sequence = 0;
  g_source_tick = 0;
  g_real_time_tick = 0;
  g_init_error[0] = '\0';
  posix_udp::close_socket(g_fd);
  g_fd = -1;

  sockaddr_in local{};
  if (!posix_udp::make_endpoint(g_options.local_address, g_options.local_port, local)) {
    std::snprintf(g_init_error, sizeof g_init_error, "bad local address '%s'", g_options.local_address);
    return Status::kError;
  }
  if (!posix_udp::make_endpoint(g_options.remote_address, g_options.remote_port, g_remote)) {
    std::snprintf(g_init_error, sizeof g_init_error, "bad remote address '%s'", g_options.remote_address);
    return Status::kError;
  }
  g_fd = posix_udp::open_bound_socket(local, g_init_error, sizeof g_init_error);
  if (g_fd < 0) return Status::kError;
  posix_udp::request_fine_timer_slack();

  if (!g_options.quiet) {
    char local_text[48];
    char remote_text[48];
    char line[160];
    posix_udp::format_endpoint(local, local_text, sizeof local_text);
    posix_udp::format_endpoint(g_remote, remote_text, sizeof remote_text);
    std::snprintf(line, sizeof line, "cassie-fw-udp: %s, local %s -> remote %s\n",
                  g_options.real_time ? "real time 2 kHz" : "lockstep", local_text, remote_text);
    console_write(line);
  }

  // The controller speaks first: an all-zero command with a fresh header {0, 0}.
  const cassie_udp::CassieUserIn zero{};
  cassie_udp::encode_cassie_user_in_datagram(zero, g_header, g_last_command, sizeof g_last_command);
  send_last_command();
  g_command_since_last_tick = true;
  g_deadline_ns = posix_udp::monotonic_ns();
  return Status::kOk;
}

Status read_sensors(SensorFrame& frame) {
  if (!g_frame_ready) return Status::kNoNewData;
  g_frame_ready = false;
  cassie_udp::to_sensor_frame(g_out, frame);
  frame.sequence = ++g_frame_sequence;
  frame.receive_time_us = g_frame_time_us;
  frame.source_tick = g_source_tick;
  frame.link_counter = g_header.seq_num_in_last;
  frame.has_link_counter = true;
  return Status::kOk;
}

void write_command(const CommandFrame& command) {
  cassie_udp::CassieUserIn message;
  cassie_udp::from_command_frame(command, message);
  cassie_udp::encode_cassie_user_in_datagram(message, g_header, g_last_command, sizeof g_last_command);
  send_last_command();
  g_command_since_last_tick = true;
}

uint32_t now_us() { return static_cast<uint32_t>(static_cast<uint64_t>(posix_udp::monotonic_ns()) / 1000U); }

uint32_t task_clock_us() { return static_cast<uint32_t>(static_cast<uint64_t>(posix_udp::thread_cpu_ns()) / 1000U); }

bool overruns_are_faults() { return g_options.real_time; }

void wait_next_tick() {
  if (g_fd < 0) return;
  if (!g_command_since_last_tick) {
    send_last_command();
    ++g_stats.resent;
  }
  g_command_since_last_tick = false;
  if (g_options.after_tick != nullptr) g_options.after_tick(g_options.after_tick_context);
  ++g_stats.ticks;
  if (g_options.real_time) {
    wait_real_time();
  } else {
    wait_lockstep();
  }
}

bool should_stop() {
  if (g_stop_requested || g_fd < 0) return true;
  return g_options.tick_limit > 0 && g_stats.ticks >= g_options.tick_limit;
}

}  // namespace hal
