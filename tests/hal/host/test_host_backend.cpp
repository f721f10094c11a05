// The firmware closed-loop on the in-process MuJoCo backend: frames flow every tick, the
// supervisor behaves on real simulated data, and the physical outcome is the expected one.
#include <cmath>
#include <string>

#include "firmware/firmware.hpp"
#include "hal/hal.hpp"
#include "hal/host/host_backend.hpp"
#include "host_sim/model/cassie_mjcf.hpp"

#include "CppUTest/TestHarness.h"

namespace {

struct Trace {
  double estop_at_s = -1.0;
  bool damping_only = false;  // radio SB null (channel 9 = -1): the walking controller only damps
  double min_pelvis_height_m = 10.0;
};

void on_step(host_sim::CassieSim& sim, cassie_udp::CassieOut& /*out*/, uint64_t /*tick*/, void* context) {
  Trace& trace = *static_cast<Trace*>(context);
  if (trace.damping_only) {
    double radio[16] = {};
    radio[8] = 1.0;   // SA released
    radio[9] = -1.0;  // SB null
    sim.set_radio(radio);
    trace.damping_only = false;
  }
  if (trace.estop_at_s >= 0.0 && sim.time_s() >= trace.estop_at_s) {
    double radio[16] = {};
    radio[8] = -1.0;
    sim.set_radio(radio);
    trace.estop_at_s = -1.0;
  }
  trace.min_pelvis_height_m = std::fmin(trace.min_pelvis_height_m, sim.pelvis_truth().p_WB_m[2]);
}

void run_closed_loop(double duration_s, bool hold_pelvis, Trace& trace) {
  hal::host::Options options;
  options.mjcf_xml = host_sim::cassie_simulation_mjcf();
  options.sim.hold_pelvis = hold_pelvis;
  options.duration_s = duration_s;
  options.on_step = on_step;
  options.hook_context = &trace;
  hal::host::configure(options);
  CHECK_TEXT(hal::init() == hal::Status::kOk, hal::host::init_error().c_str());
  fw::firmware_init();
  while (!hal::should_stop()) {
    hal::wait_next_tick();
    fw::firmware_tick();
  }
}

}  // namespace

TEST_GROUP(HostBackend){};

TEST(HostBackend, FirmwareReceivesEveryFrameAndRunsOnSimulatedSensors) {
  Trace trace;
  run_closed_loop(1.0, true, trace);
  const fw::InputStats& input = fw::firmware_input_stats();
  UNSIGNED_LONGS_EQUAL(2000, input.frames_accepted);
  UNSIGNED_LONGS_EQUAL(0, input.frames_rejected);
  UNSIGNED_LONGS_EQUAL(2000, fw::firmware_output_stats().commands_sent);
  CHECK(fw::firmware_supervisor().mode == fw::Mode::kRun);
  // Sequence numbers count frames; the frame the firmware holds is the last one.
  UNSIGNED_LONGS_EQUAL(2000, fw::firmware_latest_valid_frame().sequence);
  DOUBLES_EQUAL(1.0, trace.min_pelvis_height_m, 0.01);
}

TEST(HostBackend, UnpoweredRobotFallsWithTheFirmwareInTheLoop) {
  // "Unpowered": the walking controller would stand the robot up, so SB asks for damping only.
  Trace trace;
  trace.damping_only = true;
  run_closed_loop(1.5, false, trace);
  CHECK(hal::host::simulator()->pelvis_truth().p_WB_m[2] < 0.3);
  // The fall itself is not a sensor fault: every frame stayed plausible.
  UNSIGNED_LONGS_EQUAL(0, fw::firmware_input_stats().frames_rejected);
}

TEST(HostBackend, RadioEStopLatchesFaultStop) {
  Trace trace;
  trace.estop_at_s = 0.5;
  run_closed_loop(1.0, true, trace);
  CHECK(fw::firmware_supervisor().mode == fw::Mode::kFaultStop);
  UNSIGNED_LONGS_EQUAL(1, fw::firmware_supervisor().fault_count[static_cast<int>(fw::Fault::kEStop)]);
}
