// Heel-spring solve: recovers the heel deflection used to build a loop-consistent configuration
// (tarsus closed by bisection on MuJoCo's achilles distance), and reports each failure status
// with the defined result 0.
#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "algorithms/cassie/heel_spring_solver.hpp"
#include "tests/algorithms/cassie/closed_loop_reference.hpp"

#include "CppUTest/TestHarness.h"

using namespace cassie;

TEST_GROUP(HeelSpringSolver) {
  LegGeometry geo[2] = {make_leg_geometry(LegSide::kLeft), make_leg_geometry(LegSide::kRight)};
};

TEST(HeelSpringSolver, RecoversHeelDeflectionOfConsistentConfigurations) {
  cassie_test::Rng rng(21);
  double worst = 0.0;
  int tested = 0;
  for (int n = 0; n < 200; ++n) {
    const LegSide s = n % 2 ? LegSide::kRight : LegSide::kLeft;
    double leg[kNumLegJoints];
    cassie_test::random_leg(rng, s, leg);
    leg[kKnee] = rng.uniform(-2.3, -0.8);
    leg[kShin] = rng.uniform(-0.1, 0.1);
    leg[kHeelSpring] = rng.uniform(-0.14, 0.14);
    if (!cassie_test::close_loop_tarsus(s, leg)) continue;
    const HeelSpringResult r =
        solve_heel_spring(geo[static_cast<int>(s)], HeelSpringConfig(), leg[kKnee], leg[kShin], leg[kTarsus]);
    CHECK(r.status == HeelSpringStatus::kOk);
    worst = std::fmax(worst, std::fabs(r.heel_spring_rad - leg[kHeelSpring]));
    CHECK(std::fabs(r.gamma_m) < 1e-12);
    ++tested;
  }
  CHECK(tested >= 150);
  CHECK_TRUE(worst < 1e-9);
}

TEST(HeelSpringSolver, NonFiniteInputGivesZeroAndStatus) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  HeelSpringResult r = solve_heel_spring(geo[0], HeelSpringConfig(), nan, 0.0, 1.4);
  CHECK(r.status == HeelSpringStatus::kNonFiniteInput);
  DOUBLES_EQUAL(0.0, r.heel_spring_rad, 0.0);
  r = solve_heel_spring(geo[0], HeelSpringConfig(), -1.2, 0.0, inf);
  CHECK(r.status == HeelSpringStatus::kNonFiniteInput);
  CHECK(std::isfinite(r.gamma_m));
}

TEST(HeelSpringSolver, InconsistentTarsusGivesZeroAndStatus) {
  // Knee and tarsus swept (also outside their ranges). The solver says "no heel angle closes the loop" exactly when a scan of MuJoCo's achilles
  // distance over all heel angles never changes sign.
  double base[kNumLegJoints] = {0, 0, 0, -1.2, 0, 0, 0, -1.6};
  CHECK(cassie_test::close_loop_tarsus(LegSide::kLeft, base));
  int inconsistent = 0;
  for (int k = 0; k < 24; ++k) {
    double leg[kNumLegJoints];
    for (int j = 0; j < kNumLegJoints; ++j) leg[j] = base[j];
    leg[kKnee] = -kPi + 2 * kPi * k / 24;  // beyond the joint range on purpose
    leg[kTarsus] += 0.5 * (k % 3);
    double lo = 1e9, hi = -1e9;
    for (int i = 0; i <= 720; ++i) {
      leg[kHeelSpring] = -kPi + 2 * kPi * i / 720;
      const double g = cassie_test::mujoco_gamma(LegSide::kLeft, leg);
      lo = std::fmin(lo, g);
      hi = std::fmax(hi, g);
    }
    const bool closable = lo < 0.0 && hi > 0.0;
    HeelSpringConfig any;
    any.max_abs_deflection_rad = 10.0;
    const HeelSpringResult r = solve_heel_spring(geo[0], any, leg[kKnee], leg[kShin], leg[kTarsus]);
    CHECK_EQUAL(closable, r.status != HeelSpringStatus::kInconsistent);
    if (!closable) {
      ++inconsistent;
      DOUBLES_EQUAL(0.0, r.heel_spring_rad, 0.0);
      CHECK(std::isfinite(r.gamma_m));
    }
  }
  CHECK(inconsistent > 0);
}

TEST(HeelSpringSolver, DeflectionBeyondLimitGivesZeroAndStatus) {
  double leg[kNumLegJoints] = {0, 0, 0, -1.2, 0.05, 0, 0.3, -1.6};
  CHECK(cassie_test::close_loop_tarsus(LegSide::kRight, leg));
  const HeelSpringResult r = solve_heel_spring(geo[1], HeelSpringConfig(), leg[kKnee], leg[kShin], leg[kTarsus]);
  CHECK(r.status == HeelSpringStatus::kOutOfRange);
  DOUBLES_EQUAL(0.0, r.heel_spring_rad, 0.0);
  // With a wider limit the same input is solved.
  HeelSpringConfig wide;
  wide.max_abs_deflection_rad = 0.5;
  const HeelSpringResult w = solve_heel_spring(geo[1], wide, leg[kKnee], leg[kShin], leg[kTarsus]);
  CHECK(w.status == HeelSpringStatus::kOk);
  DOUBLES_EQUAL(0.3, w.heel_spring_rad, 1e-9);
}
