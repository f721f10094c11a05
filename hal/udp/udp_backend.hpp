#pragma once
// The firmware's Agility UDP backend: the firmware as a Linux program talking to Cassie's target
// computer, or to any simulator that speaks the protocol (host_sim's cassie-sim, Agility's
// cassiesim), over POSIX UDP (../shared/reference/cassie_udp_protocol.md §1-4).
//
// Link behaviour, as Agility's cassiectrl does it:
//   - the controller sends first: hal::init() sends an all-zero command (header {0, 0}); the
//     firmware's zero-torque start-up commands follow every tick until the first reply;
//   - receive drains the non-blocking socket and keeps the newest valid datagram; wrong-size and
//     malformed datagrams are rejected and counted by the codec (CodecCounters), older valid ones
//     are counted as superseded (the header accounting then counts them as lost, as Agility's);
//     datagrams from any source other than the configured remote are counted as foreign and
//     dropped, as the kernel does for cassiectrl's connected socket;
//   - every datagram runs through the protocol's packet header (§2) before its payload is used.
//
// Tick timing (wait_next_tick):
//   lockstep (default)  the reply drives the next tick: wait up to reply_timeout_us for a valid
//                       reply; on timeout return without a frame, so a lost packet cannot
//                       deadlock the link. The tick's command is the next datagram the peer
//                       gets, so exactly one command leaves per tick either way.
//   real time (-r)      2 kHz from CLOCK_MONOTONIC, absolute clock_nanosleep deadlines; each
//                       tick takes the newest reply that arrived meanwhile.
// Either way a tick whose firmware wrote no command re-sends the last one, so the peer never
// starves. Task overruns (thread CPU time over budget) are counted in both modes and are a fault
// only in real time (hal::overruns_are_faults). A lost link is the firmware's business: its
// stale-frame limit (20 ticks = 10 ms without a valid frame → kSensorStale → FAULT_STOP, zero
// torque; firmware/firmware.cpp) is the protocol's 10 ms safe-mode timeout.
#include <cstdint>

#include "hal/cassie_udp/datagram.hpp"

namespace hal::udp {

struct Options {
  char remote_address[64] = "127.0.0.1";  // the robot is 10.10.10.3 (configuration only)
  uint16_t remote_port = 25000;
  char local_address[64] = "127.0.0.1";
  uint16_t local_port = 25001;
  bool real_time = false;
  uint32_t reply_timeout_us = 500;  // lockstep only
  uint64_t tick_limit = 0;          // should_stop() after this many ticks (0 = run until a signal)
  bool quiet = false;               // no start-up / connection messages
  char estimate_log_path[256] = "";  // cassie-fw-udp --estimate-log (udp_main.cpp), "" = none
  // Called at the start of every wait_next_tick, i.e. after the firmware's previous tick (host
  // tools: cassie-fw-udp --estimate-log). Not called before the first tick's wait.
  void (*after_tick)(void* context) = nullptr;
  void* after_tick_context = nullptr;
};

// Link statistics since hal::init().
struct LinkStats {
  uint64_t ticks = 0;             // wait_next_tick calls
  uint64_t sent = 0;              // command datagrams sent (including re-sends and the first one)
  uint64_t resent = 0;            // ticks without a new command: the last one sent again
  uint64_t send_errors = 0;       // datagrams the socket refused
  uint64_t received = 0;          // datagrams read from the socket, of any size and source
  uint64_t foreign = 0;           // from a source other than the remote endpoint (dropped)
  uint64_t superseded = 0;        // valid datagrams replaced by a newer one in the same drain
  uint64_t timeouts = 0;          // lockstep waits that ended without a valid reply
  uint64_t late_ticks = 0;        // real time: deadlines missed by more than a tick (re-synchronised)
  uint64_t receive_errors = 0;
  cassie_udp::CodecCounters codec;  // accepted, wrong_size, non_boolean, header sequence accounting
};

// SensorFrame::source_tick of a newly received frame (the estimator's clock, see sensor_frame.hpp):
//   lockstep   the peer steps once per command it gets and numbers every reply (packet header
//              byte 0, facts §2), so the header step seq_num_in_diff is the number of simulator
//              steps since the previous frame we used: 1 in order, > 1 after lost or superseded
//              replies, 0 for a repeated one. Exact whatever the peer's speed against the wall clock.
//   real time  the peer steps on its own 2 kHz clock and (cassiesim -r) numbers replies only when a
//              command arrived, so its header does not count its steps; our 2 kHz tick count on
//              CLOCK_MONOTONIC does (both clocks are real time by definition of the mode).
inline uint32_t frame_source_tick(bool real_time, uint32_t previous_tick, uint8_t seq_num_in_diff,
                                  uint32_t real_time_tick) {
  return real_time ? real_time_tick : previous_tick + seq_num_in_diff;
}

// Must be called before hal::init().
void configure(const Options& options);

const LinkStats& link_stats();

// Asks should_stop() to return true (async-signal-safe: it only sets a flag).
void request_stop();

// The reason hal::init() failed (empty otherwise).
const char* init_error();

// One parseable line (ends in '\n'):
//   udp: ticks=N sent=N resent=N received=N accepted=N wrong_size=N non_boolean=N foreign=N
//        superseded=N timeouts=N late_ticks=N in_order=N repeated=N lost=N loss_events=N
//        max_delay=N send_errors=N receive_errors=N
void format_link_stats(const LinkStats& stats, char* text, unsigned text_size);

}  // namespace hal::udp
