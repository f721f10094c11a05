// `make bench`: the Cassie model kernels the estimator runs at 500 Hz —
//   model.fk_jbar_both_legs   forward kinematics + constrained ankle Jacobian J̄, both legs
//   model.grf_both_legs       heel-spring solve + quasi-static GRF (FK, J̄, least squares), both legs
//   model.heel_spring_solve   one leg
#include "algorithms/cassie/constrained_jacobian.hpp"
#include "algorithms/cassie/ground_reaction_force.hpp"
#include "algorithms/cassie/heel_spring_solver.hpp"
#include "algorithms/cassie/leg_kinematics.hpp"
#include "host_sim/bench/bench_harness.hpp"

using namespace cassie;

namespace {

const LegGeometry g_geometry[2] = {make_leg_geometry(LegSide::kLeft), make_leg_geometry(LegSide::kRight)};
int g_call = 0;

// The initial pose with loaded springs and a tiny per-call change (so nothing is constant-folded).
LegVector standing_leg(LegSide side) {
  LegVector q;
  for (int j = 0; j < kNumLegJoints; ++j) q[j] = initial_leg_angle(side, static_cast<LegJoint>(j));
  q[kHipPitch] += 1e-9 * static_cast<double>(++g_call & 7);
  q[kShin] = -0.03;
  q[kHeelSpring] = -0.02;
  return q;
}

void fk_jbar_both_legs() {
  const ConstrainedJacobianConfig config;
  for (int s = 0; s < 2; ++s) {
    const LegVector q = standing_leg(static_cast<LegSide>(s));
    LegPoses poses;
    leg_forward_kinematics(g_geometry[s], q, &poses);
    ConstrainedLegJacobian jacobian;
    constrained_ankle_jacobian(g_geometry[s], poses, config, &jacobian);
    bench::keep(jacobian.J_bar_P(2, 3));
  }
}

void grf_both_legs() {
  const GrfConfig config;
  const HeelSpringConfig heel_config;
  MotorTorques u;
  u << 5.0, -2.0, 20.0, -60.0, 3.0;
  for (int s = 0; s < 2; ++s) {
    LegVector q = standing_leg(static_cast<LegSide>(s));
    q[kHeelSpring] = solve_heel_spring(g_geometry[s], heel_config, q[kKnee], q[kShin], q[kTarsus]).heel_spring_rad;
    const GrfEstimate e =
        estimate_ground_reaction_force(g_geometry[s], config, q, LegVector::Zero(), u, Eigen::Vector3d(0, 0, -9.81));
    bench::keep(e.F_P_N.z());
  }
}

void heel_spring_solve() {
  const HeelSpringConfig config;
  const double knee = -1.2 + 1e-9 * static_cast<double>(++g_call & 7);
  bench::keep(solve_heel_spring(g_geometry[0], config, knee, 0.0, 1.43).heel_spring_rad);
}

const bench::Case kCases[] = {
    {"model.fk_jbar_both_legs", fk_jbar_both_legs},
    {"model.grf_both_legs", grf_both_legs},
    {"model.heel_spring_solve", heel_spring_solve},
};

}  // namespace

int main(int argc, char** argv) { return bench::run(argc, argv, kCases, 3); }
