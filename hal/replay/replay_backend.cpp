#include "hal/replay/replay_backend.hpp"

#include <cstdio>

namespace hal {

namespace {
replay::Options g_options;
uint32_t g_now_us = 0;
uint32_t g_task_us = 0;  // task_clock_us(): the caller's own execution time only
uint32_t g_tick_start_us = 0;
uint64_t g_tick = 0;        // ticks started (wait_next_tick calls)
bool g_frame_taken = true;  // the current tick's frame has been read
uint32_t g_sequence = 0;
uint32_t g_commands = 0;
CommandFrame g_last_command;
}  // namespace

namespace replay {
void configure(const Options& options) {
  g_options = options;
  g_now_us = options.start_time_us;
  g_task_us = options.start_time_us;
  g_tick_start_us = options.start_time_us;
  g_tick = 0;
  g_frame_taken = true;
  g_sequence = 0;
  g_commands = 0;
  g_last_command = CommandFrame{};
}
void advance_us(uint32_t us) {
  g_now_us += us;
  g_task_us += us;
}
void preempt_us(uint32_t us) { g_now_us += us; }
uint64_t ticks_elapsed() { return g_tick; }
uint32_t commands_written() { return g_commands; }
const CommandFrame& last_command() { return g_last_command; }
}  // namespace replay

Status init() { return Status::kOk; }

Status read_sensors(SensorFrame& frame) {
  if (g_frame_taken || g_options.source == nullptr || g_tick == 0) return Status::kNoNewData;
  g_frame_taken = true;
  SensorFrame candidate;
  if (!g_options.source(g_tick - 1, candidate)) return Status::kNoNewData;
  frame = candidate;
  frame.sequence = ++g_sequence;
  frame.receive_time_us = g_tick_start_us;
  frame.source_tick = static_cast<uint32_t>(g_tick - 1);  // the source's tick index
  return Status::kOk;
}

void write_command(const CommandFrame& command) {
  g_last_command = command;
  ++g_commands;
}

uint32_t now_us() { return g_now_us; }
uint32_t task_clock_us() { return g_task_us; }

bool overruns_are_faults() { return true; }

void wait_next_tick() {
  // Lockstep: the next tick starts at the next period boundary, or immediately if the previous
  // tick overran it.
  const uint32_t next = g_tick == 0 ? g_tick_start_us : g_tick_start_us + g_options.tick_period_us;
  if (static_cast<int32_t>(next - g_now_us) > 0) g_now_us = next;
  g_tick_start_us = g_now_us;
  ++g_tick;
  g_frame_taken = false;
}

bool should_stop() { return g_options.stop_after_ticks != 0 && g_tick >= g_options.stop_after_ticks; }

void console_write(const char* text) { std::fputs(text, stdout); }

}  // namespace hal
