#include "firmware/scheduler.hpp"

namespace fw {

namespace {
bool table_is_valid(const TaskSpec* tasks, int count) {
  if (tasks == nullptr || count < 1 || count > kMaxTasks) return false;
  for (int i = 0; i < count; ++i) {
    const TaskSpec& t = tasks[i];
    if (t.run == nullptr || t.period_ticks == 0 || t.phase_ticks >= t.period_ticks) return false;
  }
  return true;
}
}  // namespace

Scheduler::Scheduler(const TaskSpec* tasks, int task_count, const SchedulerConfig& config,
                     ClockFunction clock, OverrunFaultFunction on_overrun_fault)
    : tasks_(tasks),
      task_count_(task_count),
      config_(config),
      clock_(clock),
      on_overrun_fault_(on_overrun_fault),
      valid_(clock != nullptr && table_is_valid(tasks, task_count)),
      state_() {
  if (!valid_) task_count_ = 0;
}

void Scheduler::run_tick() {
  const uint32_t tick_start_us = clock_ != nullptr ? clock_() : 0;
  for (int i = 0; i < task_count_; ++i) {
    const TaskSpec& task = tasks_[i];
    if ((state_.tick + task.period_ticks - task.phase_ticks) % task.period_ticks != 0) continue;

    const uint32_t start_us = clock_();
    task.run();
    const uint32_t duration_us = clock_() - start_us;  // unsigned: correct across the 2^32 wrap

    TaskStats& s = state_.stats[i];
    ++s.runs;
    s.last_us = duration_us;
    s.total_us += duration_us;
    if (duration_us > s.worst_us) s.worst_us = duration_us;
    if (duration_us > task.budget_us) {
      ++s.overruns;
      ++s.consecutive_overruns;
      if (s.consecutive_overruns == config_.escalate_after_consecutive_overruns &&
          on_overrun_fault_ != nullptr) {
        on_overrun_fault_(i);
      }
    } else {
      s.consecutive_overruns = 0;
    }
  }
  if (clock_ != nullptr) {
    const uint32_t tick_us = clock_() - tick_start_us;
    if (tick_us > state_.worst_tick_us) state_.worst_tick_us = tick_us;
    if (tick_us > config_.tick_period_us) ++state_.tick_overruns;
  }
  ++state_.tick;
}

double Scheduler::mean_us(int i) const {
  const TaskStats& s = state_.stats[i];
  return s.runs == 0 ? 0.0 : static_cast<double>(s.total_us) / static_cast<double>(s.runs);
}

}  // namespace fw
