// Timing of the Cassie model kernels for `make bench` (mean µs per call; run under callgrind for
// instruction counts):
//   fk_jbar_both_legs  forward kinematics + constrained ankle Jacobian J̄, left and right leg
//   grf_both_legs      heel-spring solve + quasi-static GRF (FK, J̄, least squares), both legs
//   heel_spring_solve  one leg
// Usage: build/host/bench_model [iterations]   (default 200000)
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "algorithms/cassie/ground_reaction_force.hpp"
#include "algorithms/cassie/heel_spring_solver.hpp"

using namespace cassie;

namespace {

volatile double g_sink = 0.0;

LegVector standing_leg(LegSide side, double wiggle) {
  LegVector q;
  for (int j = 0; j < kNumLegJoints; ++j) q[j] = initial_leg_angle(side, static_cast<LegJoint>(j));
  q[kHipPitch] += wiggle;
  q[kShin] = -0.03;
  q[kHeelSpring] = -0.02;
  return q;
}

template <typename F>
double time_us(long iterations, F&& f) {
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < iterations; ++i) f(i);
  const auto t1 = std::chrono::steady_clock::now();
  return std::chrono::duration<double, std::micro>(t1 - t0).count() / static_cast<double>(iterations);
}

}  // namespace

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::atol(argv[1]) : 200000;
  const LegGeometry geo[2] = {make_leg_geometry(LegSide::kLeft), make_leg_geometry(LegSide::kRight)};
  const ConstrainedJacobianConfig jc;
  const GrfConfig gc;
  const HeelSpringConfig hc;
  MotorTorques u;
  u << 5.0, -2.0, 20.0, -60.0, 3.0;
  const Eigen::Vector3d g_P(0, 0, -9.81);

  const double fk_jbar = time_us(n, [&](long i) {
    for (int s = 0; s < 2; ++s) {
      const LegVector q = standing_leg(static_cast<LegSide>(s), 1e-9 * static_cast<double>(i & 7));
      LegPoses poses;
      leg_forward_kinematics(geo[s], q, &poses);
      ConstrainedLegJacobian cj;
      constrained_ankle_jacobian(geo[s], poses, jc, &cj);
      g_sink = g_sink + cj.J_bar_P(2, 3);
    }
  });
  const double grf = time_us(n, [&](long i) {
    for (int s = 0; s < 2; ++s) {
      LegVector q = standing_leg(static_cast<LegSide>(s), 1e-9 * static_cast<double>(i & 7));
      const HeelSpringResult h = solve_heel_spring(geo[s], hc, q[kKnee], q[kShin], q[kTarsus]);
      q[kHeelSpring] = h.heel_spring_rad;
      const GrfEstimate e = estimate_ground_reaction_force(geo[s], gc, q, LegVector::Zero(), u, g_P);
      g_sink = g_sink + e.F_P_N.z();
    }
  });
  const double heel = time_us(n, [&](long i) {
    const HeelSpringResult h = solve_heel_spring(geo[0], hc, -1.2 + 1e-9 * static_cast<double>(i & 7), 0.0, 1.43);
    g_sink = g_sink + h.heel_spring_rad;
  });
  std::printf("bench_model: iterations %ld\n", n);
  std::printf("fk_jbar_both_legs   %.3f us/call\n", fk_jbar);
  std::printf("grf_both_legs       %.3f us/call (incl. heel-spring solve)\n", grf);
  std::printf("heel_spring_solve   %.3f us/call (one leg)\n", heel);
  return 0;
}
