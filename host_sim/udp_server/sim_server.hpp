#pragma once
// The simulator server behind build/host/cassie-sim: CassieSim (host_sim/sim) on Agility's UDP
// protocol, behaving as Agility's cassiesim (../shared/reference/cassie_udp_protocol.md §2-4):
//   - binds ADDR:PORT, does nothing until the controller's first valid packet;
//   - receive drains the socket and keeps the newest valid datagram (wrong sizes rejected and
//     counted by the codec); every used datagram runs through the packet header (§2) first;
//   - lockstep (default): one simulator step per received valid command, reply to the source of
//     that command;
//   - real time: a step every 500 µs (absolute CLOCK_MONOTONIC deadlines) with the newest command,
//     zeroed once no valid packet came for 10 ms; the reply goes to the source of the most recent
//     valid packet; the header only advances when a packet arrives (as in cassiesim -r);
//   - optional per-step binary log (agility_log.hpp) and reply fault injection (reply_faults.hpp);
//   - optional scenario (--scenario/--set): the simulator it describes, and its events and sensor
//     faults played on every reply as in-process (scenario_player.hpp; `fault lost` withholds it).
#include <csignal>
#include <cstdint>
#include <string>

#include "hal/cassie_udp/datagram.hpp"
#include "host_sim/udp_server/sim_server_options.hpp"

namespace host_sim::udp_server {

struct ServerStats {
  uint64_t steps = 0;
  uint64_t received = 0;          // datagrams read, any size
  uint64_t superseded = 0;        // valid datagrams replaced by a newer one in the same drain
  uint64_t replies_sent = 0;
  uint64_t dropped_loss = 0;      // replies withheld by --loss
  uint64_t dropped_blackout = 0;  // replies withheld by --blackout
  uint64_t dropped_fault = 0;     // replies withheld by a scenario `fault lost`
  uint64_t send_errors = 0;
  uint64_t receive_errors = 0;
  uint64_t input_timeouts = 0;    // real time: inputs zeroed after 10 ms without a valid packet
  uint64_t late_steps = 0;        // real time: deadlines missed by more than a step
  cassie_udp::CodecCounters codec;
  double sim_time_s = 0.0;
  double pelvis_height_m = 0.0;              // true pelvis height at exit
  double max_abs_torque_Nm = 0.0;            // over every command applied
  double max_abs_torque_after_blackout_Nm = 0.0;  // over commands applied at sim time >= T1
  double wall_time_s = 0.0;  // serving time: first valid packet to the last (lockstep) / to exit (real time)
};

// Serves until a run limit, `stop` becoming non-zero (signal handler) or the idle timeout.
// Returns 0, or 1 with `error` set if the model, the socket or the log could not be set up.
int run_sim_server(const ServerOptions& options, const volatile std::sig_atomic_t& stop, ServerStats& stats,
                   std::string& error);

// One parseable line ending in '\n':
//   cassie-sim: steps=N received=N accepted=N wrong_size=N superseded=N in_order=N repeated=N
//     lost=N loss_events=N max_delay=N replies=N dropped_loss=N dropped_blackout=N dropped_fault=N send_errors=N
//     input_timeouts=N late_steps=N sim_time=S pelvis_z=M max_torque=T
//     max_torque_after_blackout=T wall_s=S steps_per_s=R
std::string format_server_summary(const ServerStats& stats);

}  // namespace host_sim::udp_server
