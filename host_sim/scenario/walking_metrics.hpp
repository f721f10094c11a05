#pragma once
// Walking metrics of a closed-loop run (host-only): the walking controller's state copied into the
// log sample, and what summary.json reports for a walking scenario (distance, speed error, steps,
// estimator velocity error, COM height and stance spring deflection against the plan).
#include "host_sim/log/sim_log.hpp"

namespace host_sim {

// Copies fw::walking_output() into the log sample's walk_* fields.
void fill_walking_sample(LogSample* sample);

}  // namespace host_sim
