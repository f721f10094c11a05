#pragma once
// The hardware abstraction layer: one small interface, one implementation per backend, chosen at
// link time by the Makefile (no virtual dispatch anywhere on the 2 kHz path).
//
//   hal/target/   bare-metal Cortex-M7 (SysTick clock, semihosting console)
//   hal/replay/   deterministic replay of recorded frames with a loopback of commands (tests)
//   hal/host/     in-process MuJoCo simulation, lockstep
//   hal/udp/      Agility UDP protocol over POSIX sockets (robot or any protocol simulator);
//                 hal/posix/ holds what hosted backends share (console, assert, sockets)
//
// Timing contract: wait_next_tick() returns once per 500 µs base tick (or, in lockstep backends,
// once the next sensor frame is available); read_sensors() then yields that tick's newest frame.
#include <cstdint>

#include "hal/command_frame.hpp"
#include "hal/sensor_frame.hpp"

namespace hal {

enum class Status : uint8_t {
  kOk,         // a new frame was delivered
  kNoNewData,  // nothing new since the last call; the frame argument is untouched
  kError,      // the link reported a fault; the frame argument is untouched
};

// Brings the backend up. Must be called once before anything else.
Status init();

// Copies the newest sensor frame into `frame` if there is one.
Status read_sensors(SensorFrame& frame);

// Sends one command frame. The caller has already made it safe (firmware/command_gate.hpp).
void write_command(const CommandFrame& command);

// Monotonic microseconds, wrapping at 2^32 (71.6 min): compare with elapsed_us(), never with <.
uint32_t now_us();

// The microsecond clock the scheduler times task runs with (budgets, overruns, worst cases).
// now_us() on the target, the host simulation and replay; on the UDP backend the calling thread's
// CPU time, because a non-real-time host that preempts the process (other processes on a loaded
// machine) has not made the task itself run long — a missed wall-clock deadline shows up instead
// as stale frames, which the supervisor guards (stale_limit_ticks).
uint32_t task_clock_us();

// Whether a task over its budget has missed a real deadline, and so is a fault (the supervisor's
// kTaskOverrun) rather than only a count. True on the target, in UDP real-time mode, in replay
// (whose scripted clock stands in for the target's) and in the host simulation; false in UDP
// lockstep, where the simulator waits for every command: there a long run costs no deadline, and
// on a virtual machine the thread CPU time also holds time the hypervisor gave to others
// (measured: 2 ms "runs" of the 150 µs control task escalated a CI run to DAMPING). Overruns are
// counted and reported on every backend.
bool overruns_are_faults();

// Blocks until the next base tick.
void wait_next_tick();

// The backend's request to end the run: end of a replay, the target's tick budget under QEMU, a
// signal on hosts. Real-robot backends never ask to stop.
bool should_stop();

// Writes a NUL-terminated diagnostic line (semihosting on the target, stderr on hosts).
void console_write(const char* text);

// Wrap-safe interval between two now_us() readings (valid for intervals below 2^31 µs).
inline uint32_t elapsed_us(uint32_t from_us, uint32_t to_us) { return to_us - from_us; }

}  // namespace hal
