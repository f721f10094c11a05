#pragma once
// Plays a scenario's timed events and sensor faults on a running simulator, one step at a time.
// Call on_step() after every CassieSim::step() with the frame the step produced (the host
// backend's step hook does that); it may change the frame before the firmware sees it.
//
// Timing: an event at time T takes effect on the first step that ends at or after T; a fault is
// active on the frames stamped start <= t < start + duration (t = simulated time after the step).
//   push           CassieSim::push() from that step on, for its duration;
//   radio          the channel changes in this frame (and CassieSim reports it from now on);
//   nan            the chosen component of this frame becomes NaN;
//   imu_invalid    vector_nav.data_good = false;
//   encoder_jump   a drive or joint position is offset;
//   frozen         the frame is replaced by the last frame before the fault (content stops changing);
//   lost           StepEffects::drop_frame: the caller must not deliver this frame
//                  (hal::host::drop_frame() in-process).
#include <cstdint>

#include "hal/cassie_udp/cassie_out.hpp"
#include "host_sim/scenario/scenario.hpp"
#include "host_sim/sim/cassie_sim.hpp"

namespace host_sim {

struct StepEffects {
  bool drop_frame = false;
  uint32_t active_faults = 0;  // bit k set = scenario.faults[k] active on this frame (first 32)
};

class ScenarioPlayer {
 public:
  explicit ScenarioPlayer(const Scenario& scenario);

  StepEffects on_step(CassieSim& sim, cassie_udp::CassieOut& out);

 private:
  const Scenario& scenario_;
  size_t next_push_ = 0;     // events are kept sorted by time
  size_t next_radio_ = 0;
  std::vector<Push> pushes_;
  std::vector<RadioEvent> radio_events_;
  double radio_[16] = {};
  cassie_udp::CassieOut previous_out_{};  // last frame before this step (for frozen frames)
  cassie_udp::CassieOut frozen_out_{};
  bool have_previous_ = false;
  bool frozen_ = false;
};

// Frame-level fault application (exposed for tests): corrupts `out` as fault `f` does.
void apply_sensor_fault(const SensorFault& f, cassie_udp::CassieOut& out);

}  // namespace host_sim
