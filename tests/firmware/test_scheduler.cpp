// Scheduler on a fake clock: rates over 10 s of simulated time, phases and ordering, overrun
// counting and escalation, 32-bit µs wraparound, invalid tables.
#include <cstdint>

#include "firmware/scheduler.hpp"

#include "CppUTest/TestHarness.h"

namespace {

uint32_t g_fake_now_us = 0;
uint32_t fake_clock() { return g_fake_now_us; }

// Per-task simulated execution time, and an execution log for ordering checks.
uint32_t g_cost_us[3] = {0, 0, 0};
int g_log[64];
int g_log_size = 0;
void record(int id) {
  if (g_log_size < 64) g_log[g_log_size++] = id;
  g_fake_now_us += g_cost_us[id];
}
void task_a() { record(0); }
void task_b() { record(1); }
void task_c() { record(2); }

int g_fault_calls = 0;
int g_fault_task = -1;
void on_fault(int task) {
  ++g_fault_calls;
  g_fault_task = task;
}

// Advances the fake clock to the next 500 µs boundary, as hal::wait_next_tick() would.
void wait_next_tick(uint32_t start_us, uint64_t tick) {
  g_fake_now_us = start_us + static_cast<uint32_t>((tick + 1) * 500u);
}

}  // namespace

TEST_GROUP(Scheduler) {
  void setup() override {
    g_fake_now_us = 0;
    g_cost_us[0] = g_cost_us[1] = g_cost_us[2] = 0;
    g_log_size = 0;
    g_fault_calls = 0;
    g_fault_task = -1;
  }
};

TEST(Scheduler, RunsControlAt2kHzAndEstimatorAt500HzOverTenSeconds) {
  const fw::TaskSpec table[] = {
      {"estimator", 4, 0, 400, task_a},
      {"control", 1, 0, 250, task_b},
  };
  fw::Scheduler s(table, 2, fw::SchedulerConfig{}, fake_clock, on_fault);
  CHECK(s.valid());
  const uint64_t ticks = 10 * 2000;  // 10 s of 500 µs ticks
  for (uint64_t k = 0; k < ticks; ++k) {
    s.run_tick();
    wait_next_tick(0, k);
  }
  UNSIGNED_LONGS_EQUAL(5000, s.stats(0).runs);
  UNSIGNED_LONGS_EQUAL(20000, s.stats(1).runs);
  UNSIGNED_LONGS_EQUAL(0, s.stats(0).overruns + s.stats(1).overruns);
  UNSIGNED_LONGS_EQUAL(0, g_fault_calls);
}

TEST(Scheduler, RunsTasksInTableOrderOnTheirPhase) {
  const fw::TaskSpec table[] = {
      {"estimator", 4, 0, 400, task_a},
      {"control", 1, 0, 250, task_b},
      {"logger", 4, 2, 100, task_c},
  };
  fw::Scheduler s(table, 3, fw::SchedulerConfig{}, fake_clock, on_fault);
  for (int k = 0; k < 5; ++k) s.run_tick();
  // tick0: a b | tick1: b | tick2: b c | tick3: b | tick4: a b
  const int expected[] = {0, 1, 1, 1, 2, 1, 0, 1};
  LONGS_EQUAL(8, g_log_size);
  for (int i = 0; i < 8; ++i) LONGS_EQUAL(expected[i], g_log[i]);
}

TEST(Scheduler, MeasuresWorstAndMeanExecutionTime) {
  const fw::TaskSpec table[] = {{"control", 1, 0, 250, task_a}};
  fw::Scheduler s(table, 1, fw::SchedulerConfig{}, fake_clock, on_fault);
  const uint32_t costs[] = {10, 30, 20};
  for (uint32_t c : costs) {
    g_cost_us[0] = c;
    s.run_tick();
  }
  UNSIGNED_LONGS_EQUAL(30, s.stats(0).worst_us);
  UNSIGNED_LONGS_EQUAL(20, s.stats(0).last_us);
  DOUBLES_EQUAL(20.0, s.mean_us(0), 1e-12);
}

TEST(Scheduler, CountsOverrunsAndEscalatesAfterConsecutiveMisses) {
  const fw::TaskSpec table[] = {
      {"estimator", 1, 0, 400, task_a},
      {"control", 1, 0, 100, task_b},
  };
  fw::SchedulerConfig config;
  config.escalate_after_consecutive_overruns = 3;
  fw::Scheduler s(table, 2, config, fake_clock, on_fault);

  g_cost_us[1] = 150;  // control over budget
  s.run_tick();
  s.run_tick();
  LONGS_EQUAL(0, g_fault_calls);  // two misses: counted, not escalated
  g_cost_us[1] = 50;
  s.run_tick();                    // back in budget resets the streak
  g_cost_us[1] = 150;
  s.run_tick();
  s.run_tick();
  LONGS_EQUAL(0, g_fault_calls);
  s.run_tick();                    // third consecutive miss
  LONGS_EQUAL(1, g_fault_calls);
  LONGS_EQUAL(1, g_fault_task);
  s.run_tick();                    // still overrunning: no repeated escalation
  LONGS_EQUAL(1, g_fault_calls);
  UNSIGNED_LONGS_EQUAL(6, s.stats(1).overruns);
  UNSIGNED_LONGS_EQUAL(0, s.stats(0).overruns);
}

TEST(Scheduler, CountsTicksThatExceedTheTickPeriod) {
  const fw::TaskSpec table[] = {
      {"estimator", 1, 0, 1000, task_a},
      {"control", 1, 0, 1000, task_b},
  };
  fw::Scheduler s(table, 2, fw::SchedulerConfig{}, fake_clock, on_fault);
  g_cost_us[0] = 300;
  g_cost_us[1] = 100;
  s.run_tick();  // 400 µs: fits
  g_cost_us[1] = 300;
  s.run_tick();  // 600 µs: over the 500 µs tick although both tasks are within budget
  UNSIGNED_LONGS_EQUAL(1, s.state().tick_overruns);
  UNSIGNED_LONGS_EQUAL(600, s.state().worst_tick_us);
}

TEST(Scheduler, TimesCorrectlyAcross32BitMicrosecondWraparound) {
  const fw::TaskSpec table[] = {{"control", 1, 0, 250, task_a}};
  fw::Scheduler s(table, 1, fw::SchedulerConfig{}, fake_clock, on_fault);
  g_fake_now_us = 0xFFFFFFFFu - 40u;  // 41 µs before the wrap
  g_cost_us[0] = 100;
  s.run_tick();
  UNSIGNED_LONGS_EQUAL(100, s.stats(0).last_us);
  UNSIGNED_LONGS_EQUAL(0, s.stats(0).overruns);
  // And a full 10 s run straddling the wrap keeps exact rates and no false overruns.
  const uint32_t start = 0xFFFFFFFFu - 5000000u;
  g_fake_now_us = start;
  g_cost_us[0] = 20;
  for (uint64_t k = 0; k < 20000; ++k) {
    s.run_tick();
    wait_next_tick(start, k);
  }
  UNSIGNED_LONGS_EQUAL(20001, s.stats(0).runs);
  UNSIGNED_LONGS_EQUAL(100, s.stats(0).worst_us);
  UNSIGNED_LONGS_EQUAL(0, s.stats(0).overruns);
}

TEST(Scheduler, RejectsInvalidTables) {
  const fw::TaskSpec zero_period[] = {{"bad", 0, 0, 10, task_a}};
  const fw::TaskSpec phase_too_big[] = {{"bad", 4, 4, 10, task_a}};
  const fw::TaskSpec no_function[] = {{"bad", 1, 0, 10, nullptr}};
  fw::Scheduler a(zero_period, 1, fw::SchedulerConfig{}, fake_clock, on_fault);
  fw::Scheduler b(phase_too_big, 1, fw::SchedulerConfig{}, fake_clock, on_fault);
  fw::Scheduler c(no_function, 1, fw::SchedulerConfig{}, fake_clock, on_fault);
  fw::Scheduler d(zero_period, 1, fw::SchedulerConfig{}, nullptr, on_fault);
  CHECK_FALSE(a.valid());
  CHECK_FALSE(b.valid());
  CHECK_FALSE(c.valid());
  CHECK_FALSE(d.valid());
  a.run_tick();  // runs nothing, does not crash
  LONGS_EQUAL(0, g_log_size);
}
