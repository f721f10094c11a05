#include "hal/host/host_backend.hpp"

#include <cmath>
#include <memory>

#include "hal/cassie_udp/frame_conversion.hpp"
#include "hal/hal.hpp"

namespace hal {

namespace {
host::Options g_options;
std::unique_ptr<host_sim::CassieSim> g_sim;
std::string g_error;
cassie_udp::CassieUserIn g_pending_command;  // written this tick, applied at the next step
cassie_udp::CassieUserIn g_applied_command;  // applied at the most recent step
cassie_udp::CassieOut g_out;
uint64_t g_ticks = 0;
uint32_t g_sequence = 0;
bool g_frame_ready = false;
}  // namespace

namespace host {
void configure(const Options& options) { g_options = options; }
host_sim::CassieSim* simulator() { return g_sim.get(); }
const std::string& init_error() { return g_error; }
void drop_frame() { g_frame_ready = false; }
const cassie_udp::CassieUserIn& last_applied_command() { return g_applied_command; }
}  // namespace host

Status init() {
  g_error.clear();
  g_sim = host_sim::CassieSim::create(g_options.mjcf_xml, g_options.sim, &g_error);
  g_pending_command = cassie_udp::CassieUserIn{};
  g_applied_command = cassie_udp::CassieUserIn{};
  g_ticks = 0;
  g_sequence = 0;
  g_frame_ready = false;
  return g_sim ? Status::kOk : Status::kError;
}

Status read_sensors(SensorFrame& frame) {
  if (!g_frame_ready) return Status::kNoNewData;
  g_frame_ready = false;
  cassie_udp::to_sensor_frame(g_out, frame);
  frame.sequence = ++g_sequence;
  frame.receive_time_us = now_us();
  frame.source_tick = static_cast<uint32_t>(g_ticks);  // simulator steps taken: the frame's 2 kHz tick
  return Status::kOk;
}

void write_command(const CommandFrame& command) { cassie_udp::from_command_frame(command, g_pending_command); }

uint32_t now_us() {
  if (!g_sim) return 0;
  return static_cast<uint32_t>(static_cast<uint64_t>(std::llround(g_sim->time_s() * 1e6)));
}

uint32_t task_clock_us() { return now_us(); }

// The in-process simulation's clock is simulated time, so a task can only overrun it if the
// firmware itself is too slow for the target's budget: keep that a fault, as on the target.
bool overruns_are_faults() { return true; }

void wait_next_tick() {
  if (!g_sim) return;
  g_sim->step(g_pending_command, g_out);
  g_applied_command = g_pending_command;
  g_frame_ready = true;
  if (g_options.on_step != nullptr) g_options.on_step(*g_sim, g_out, g_ticks, g_options.hook_context);
  ++g_ticks;
}

bool should_stop() {
  if (!g_sim) return true;
  return g_options.duration_s > 0.0 && g_sim->time_s() >= g_options.duration_s - 1e-9;
}

}  // namespace hal
