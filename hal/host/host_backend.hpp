#pragma once
// In-process host backend: the firmware and the MuJoCo simulator in one process, in lockstep.
//
// Each base tick (wait_next_tick) advances the simulator by one 0.5 ms step with the command the
// firmware wrote on the previous tick, exactly as the robot would apply it, and turns the
// simulator's cassie_out_t into the next SensorFrame through the same conversion the UDP backend
// uses (hal/cassie_udp). Time is the simulator's: deterministic, independent of the host's speed
// (so task timing statistics on this backend measure nothing; measure wall time outside).
#include <cstdint>
#include <string>

#include "host_sim/sim/cassie_sim.hpp"

namespace hal::host {

// Called after every simulator step with the frame the robot reports, before the firmware sees
// it (logging, scripted events, sensor-fault injection may modify `out`). `tick` counts from 0.
using StepHook = void (*)(host_sim::CassieSim& sim, cassie_udp::CassieOut& out, uint64_t tick, void* context);

struct Options {
  std::string mjcf_xml;              // the simulation model (host_sim/model generator)
  host_sim::SimOptions sim;
  double duration_s = 0.0;           // should_stop() after this much simulated time (0 = never)
  StepHook on_step = nullptr;
  void* hook_context = nullptr;
};

// Must be called before hal::init().
void configure(const Options& options);

// The running simulator (null before hal::init() succeeded). Its error, if init failed.
host_sim::CassieSim* simulator();
const std::string& init_error();

// Call from the step hook: this step's frame is not delivered (the firmware's read_sensors()
// returns kNoNewData on the next tick, as for a lost packet). Scenario fault injection.
void drop_frame();

// The command the simulator applied in its most recent step (what the firmware wrote on the tick
// before). Zero before the first step. For logs.
const cassie_udp::CassieUserIn& last_applied_command();

}  // namespace hal::host
