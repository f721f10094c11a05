#pragma once
// Deterministic replay/loopback backend (tests and host tools).
//
// The test loads a sequence of frames (or a generator callback); each base tick delivers the next
// one (or none, to emulate a lost packet). The clock is simulated: wait_next_tick() advances it to
// the next 500 µs boundary and advance_us() lets a test charge execution time to a task. Every
// command written is kept (the last kCommandHistory) so a test can check what reached the motors.
#include <cstdint>

#include "hal/hal.hpp"

namespace hal::replay {

// Returns false if there is no frame for this tick (a lost packet); otherwise fills `frame`.
using FrameSource = bool (*)(uint64_t tick, SensorFrame& frame);

struct Options {
  FrameSource source = nullptr;
  uint64_t stop_after_ticks = 0;  // should_stop() becomes true after this many ticks (0 = never)
  uint32_t start_time_us = 0;     // initial clock reading (to test wraparound)
  uint32_t tick_period_us = 500;
};

void configure(const Options& options);

// Simulated execution time: the clock moves forward by `us` (as if the caller had been busy).
// Both clocks move: now_us() and task_clock_us().
void advance_us(uint32_t us);

// Simulated preemption: only the wall clock now_us() moves, not task_clock_us() (as if the OS had
// run another process for `us`). A scheduler timed with the wrong clock sees an overrun.
void preempt_us(uint32_t us);

uint64_t ticks_elapsed();
uint32_t commands_written();
const CommandFrame& last_command();

}  // namespace hal::replay
