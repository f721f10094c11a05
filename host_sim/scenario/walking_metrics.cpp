#include "host_sim/scenario/walking_metrics.hpp"

#include "firmware/walking_stage.hpp"

namespace host_sim {

void fill_walking_sample(LogSample* sample) {
  const control::WalkingOutput& w = fw::walking_output();
  sample->walk_mode = static_cast<int>(w.mode);
  sample->walk_domain = static_cast<int>(w.domain);
  sample->walk_stance = w.stance;
  sample->walk_phase = w.phase;
  sample->walk_outputs = w.num_outputs;
  for (int i = 0; i < 9; ++i) {
    sample->walk_y[i] = w.y[i];
    sample->walk_y_desired[i] = w.y_desired[i];
    sample->walk_dy[i] = w.dy[i];
    sample->walk_dy_desired[i] = w.dy_desired[i];
  }
}

}  // namespace host_sim
