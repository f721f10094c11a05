// `make bench`: cost of one 2 kHz walking-controller tick (algorithms/control/walking_controller.hpp):
// standing (DS, both legs' 4 × 4 solves), stepping in double support (a step after the first
// touchdown, mid-DS) and single support (the step mode's swing and stance legs), on the simulator's
// initial pose. The control task adds the command gate (bench_firmware).
#include "algorithms/control/walking_controller.hpp"
#include "host_sim/bench/bench_harness.hpp"

#include <cstdio>

namespace {

dynamics::CassieFullModel g_model;
dynamics::CassieConstraintGeometry g_geometry;
control::WalkingConfig g_config;
control::WalkingState g_stand, g_step, g_double;
control::WalkingOutput g_out;
control::WalkingInput g_in;

void setup() {
  dynamics::make_cassie_full_model(g_model);
  g_geometry = dynamics::make_cassie_constraint_geometry();
  g_config = control::make_walking_config();
  g_config.model = &g_model;
  g_config.geometry = &g_geometry;
  const double leg[5] = {0.0045, 0.0, 0.4973, -1.1997, -1.5968};  // simulator initial pose
  g_in = control::WalkingInput{};
  g_in.q_WB_wxyz[0] = 1.0;
  for (int i = 0; i < 5; ++i) {
    g_in.motor_q_rad[i] = leg[i];
    g_in.motor_q_rad[5 + i] = i < 2 ? -leg[i] : leg[i];
  }
  g_in.tarsus_rad[0] = g_in.tarsus_rad[1] = 1.4267;
  g_in.estimate_valid = true;
  g_in.request = control::WalkRequest::kStand;
  control::walking_reset(g_stand);
  control::walking_step(g_config, g_in, g_stand, g_out);
  // A state in single support: step mode, launch done, 0.1 s into SS.
  control::walking_reset(g_step);
  g_in.request = control::WalkRequest::kStep;
  for (int i = 0; i < 4000 && !(g_step.mode == control::WalkMode::kStep && g_step.domain == control::Domain::kSingleSupport); ++i) {
    control::walking_step(g_config, g_in, g_step, g_out);
  }
  // A state in the step mode's double support after the first step (not the launch), mid-DS.
  g_double = g_step;
  for (int i = 0; i < 8000; ++i) {
    const bool mid_ds = g_double.mode == control::WalkMode::kStep && g_double.domain == control::Domain::kDoubleSupport &&
                        g_double.steps >= 1 && g_double.t_s - g_double.t_domain_s >= 0.5 * g_double.gait.ds_duration_s;
    if (mid_ds) break;
    control::walking_step(g_config, g_in, g_double, g_out);
  }
}

void stand() {
  g_in.request = control::WalkRequest::kStand;
  control::WalkingState s = g_stand;
  control::walking_step(g_config, g_in, s, g_out);
  bench::keep(g_out.torque_Nm[3]);
}
void double_support() {
  g_in.request = control::WalkRequest::kStep;
  control::WalkingState s = g_double;
  control::walking_step(g_config, g_in, s, g_out);
  bench::keep(g_out.torque_Nm[3]);
}
void single_support() {
  g_in.request = control::WalkRequest::kStep;
  control::WalkingState s = g_step;
  control::walking_step(g_config, g_in, s, g_out);
  bench::keep(g_out.torque_Nm[3]);
}

const bench::Case kCases[] = {
    {"control.walking_step_stand", stand},
    {"control.walking_step_double_support", double_support},
    {"control.walking_step_single_support", single_support},
};

}  // namespace

int main(int argc, char** argv) {
  setup();
  const bool ss_ok = g_step.mode == control::WalkMode::kStep && g_step.domain == control::Domain::kSingleSupport;
  const bool ds_ok = g_double.mode == control::WalkMode::kStep && g_double.domain == control::Domain::kDoubleSupport &&
                     g_double.steps >= 1;
  if (!ss_ok || !ds_ok) {
    std::fprintf(stderr, "bench_walking: the step-mode states were not reached (SS %d, DS %d)\n", ss_ok, ds_ok);
    return 1;
  }
  return bench::run(argc, argv, kCases, 3);
}
