#pragma once
// Cooperative, run-to-completion scheduler over a static task table (Betaflight/ArduPilot style).
//
// The base tick is 2 kHz (500 µs). A task with period P ticks and phase φ runs on the ticks k with
// (k − φ) mod P = 0, in table order; so a table that lists the estimator (P = 4) before the
// controller (P = 1) gives the controller, on the estimator's ticks, an estimate made from the
// same sensor frame it is about to use — the freshest one possible.
//
// Every run is timed with the HAL's monotonic microsecond clock (wrap-safe unsigned differences).
// A run longer than the task's budget is an overrun; `kEscalateAfterConsecutiveOverruns` in a row
// raise a fault to the supervisor. A tick whose tasks together exceed the tick period is counted
// separately (the next tick starts late).
#include <cstdint>

namespace fw {

using TaskFunction = void (*)();
using ClockFunction = uint32_t (*)();  // monotonic µs, wraps at 2^32

struct TaskSpec {
  const char* name;
  uint32_t period_ticks;  // ≥ 1
  uint32_t phase_ticks;   // < period_ticks
  uint32_t budget_us;
  TaskFunction run;
};

struct TaskStats {
  uint32_t runs = 0;
  uint32_t overruns = 0;
  uint32_t consecutive_overruns = 0;
  uint32_t last_us = 0;
  uint32_t worst_us = 0;
  uint64_t total_us = 0;  // for the mean; 2^64 µs never wraps
};

// Called once when a task reaches the consecutive-overrun limit (and again only after it has run
// within budget at least once in between).
using OverrunFaultFunction = void (*)(int task_index);

struct SchedulerConfig {
  uint32_t tick_period_us = 500;
  uint32_t escalate_after_consecutive_overruns = 3;
};

constexpr int kMaxTasks = 8;

struct SchedulerState {
  uint64_t tick = 0;               // index of the next tick to run
  uint32_t tick_overruns = 0;      // ticks whose tasks took longer than tick_period_us
  uint32_t worst_tick_us = 0;
  TaskStats stats[kMaxTasks];
};

class Scheduler {
 public:
  // `tasks` must outlive the scheduler (it is the static task table).
  Scheduler(const TaskSpec* tasks, int task_count, const SchedulerConfig& config,
            ClockFunction clock, OverrunFaultFunction on_overrun_fault);

  // Runs every task due on the current tick, then advances the tick counter.
  void run_tick();

  // True if the table was accepted (counts, periods and phases in range). A scheduler built from an
  // invalid table runs nothing.
  bool valid() const { return valid_; }

  int task_count() const { return task_count_; }
  const TaskSpec& task(int i) const { return tasks_[i]; }
  const TaskStats& stats(int i) const { return state_.stats[i]; }
  const SchedulerState& state() const { return state_; }
  // Mean execution time in µs (0 before the first run).
  double mean_us(int i) const;

 private:
  const TaskSpec* tasks_;
  int task_count_;
  SchedulerConfig config_;
  ClockFunction clock_;
  OverrunFaultFunction on_overrun_fault_;
  bool valid_;
  SchedulerState state_;
};

}  // namespace fw
