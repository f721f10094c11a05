// Bare-metal Cortex-M7 backend of hal/hal.hpp.
//
// Clock: SysTick at the core clock (25 MHz on the MPS2 AN500 model) interrupts every 500 µs; the
// base tick counter plus the current SysTick count give a monotonic microsecond clock.
// Sensor and drive links: this build has none yet (the roadmap's processor-in-the-loop link
// brings Cassie frames over a byte channel), so read_sensors() reports no data and the firmware
// keeps the motors off, and write_command() only keeps the last frame. The run is bounded
// (kRunTicks) so that `make target-run` ends and reports.
#include <cstdint>

#include "firmware/config/fw_assert.hpp"
#include "firmware/text_format.hpp"
#include "hal/hal.hpp"
#include "hal/target/semihosting.hpp"
#include "hal/target/target_memory.hpp"

namespace {

constexpr uint32_t kCoreClock_Hz = 25000000;  // MPS2 AN500 (QEMU: SYSCLK 25 MHz)
constexpr uint32_t kTickPeriod_us = 500;
constexpr uint32_t kCountsPerTick = kCoreClock_Hz / 1000000 * kTickPeriod_us;  // 12 500
constexpr uint32_t kCountsPerUs = kCoreClock_Hz / 1000000;
constexpr uint64_t kRunTicks = 4000;  // 2 s of firmware time per run

struct SysTickRegisters {
  volatile uint32_t csr;  // control and status
  volatile uint32_t rvr;  // reload value
  volatile uint32_t cvr;  // current value (counts down)
  volatile uint32_t calib;
};
SysTickRegisters& systick() { return *reinterpret_cast<SysTickRegisters*>(0xE000E010u); }

volatile uint32_t g_systick_ticks = 0;  // incremented by the SysTick interrupt
uint32_t g_ticks_consumed = 0;          // base ticks handed to the firmware
uint32_t g_ticks_missed = 0;            // base ticks that passed while the firmware was busy
uint64_t g_ticks_run = 0;
hal::CommandFrame g_last_command;

}  // namespace

extern "C" void SysTick_Handler() { g_systick_ticks = g_systick_ticks + 1; }

namespace hal {

Status init() {
  SysTickRegisters& st = systick();
  st.csr = 0;
  st.rvr = kCountsPerTick - 1;
  st.cvr = 0;
  st.csr = 0x7;  // processor clock, interrupt enabled, counter enabled
  return Status::kOk;
}

Status read_sensors(SensorFrame& /*frame*/) { return Status::kNoNewData; }

void write_command(const CommandFrame& command) { g_last_command = command; }

uint32_t now_us() {
  uint32_t ticks, count;
  do {  // re-read if the tick interrupt fired between the two reads
    ticks = g_systick_ticks;
    count = systick().cvr;
  } while (ticks != g_systick_ticks);
  return ticks * kTickPeriod_us + (kCountsPerTick - 1 - count) / kCountsPerUs;
}

uint32_t task_clock_us() { return now_us(); }

bool overruns_are_faults() { return true; }

void wait_next_tick() {
  while (g_systick_ticks == g_ticks_consumed) asm volatile("wfi");
  const uint32_t now = g_systick_ticks;
  g_ticks_missed += now - g_ticks_consumed - 1;
  g_ticks_consumed = now;
  ++g_ticks_run;
}

bool should_stop() { return g_ticks_run >= kRunTicks; }

void console_write(const char* text) { target::semihosting_write(text); }

namespace target {
void report_memory_use() {
  char storage[160];
  fw::TextBuffer line(storage, sizeof storage);
  line.text("memory: .data ").uint(data_bytes()).text(" B, .bss ").uint(bss_bytes()).text(" B, stack used ")
      .uint(stack_bytes_used()).text(" of ").uint(stack_bytes_total()).text(" B; base ticks missed ")
      .uint(g_ticks_missed).text("\n");
  semihosting_write(line.c_str());
}
}  // namespace target

}  // namespace hal

namespace fw {
// On the target an assertion is a firmware defect: cut the motors, say where, stop.
void assert_failed(const char* file, int line, const char* expression) {
  for (double& t : g_last_command.torque_Nm) t = 0.0;
  hal::write_command(g_last_command);
  char storage[200];
  TextBuffer text(storage, sizeof storage);
  text.text("ASSERT ").text(file).text(":").int64(line).text(": ").text(expression).text("\n");
  hal::target::semihosting_write(text.c_str());
  hal::target::semihosting_exit(false);
}
}  // namespace fw
