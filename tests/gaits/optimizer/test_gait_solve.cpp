// gaits/optimizer/gait_solve.hpp: the continuation's secant predictor against its closed form
// (primal and dual extrapolated linearly, bound multipliers kept non-negative, mismatched layouts
// left alone).
#include <vector>

#include "gaits/optimizer/gait_solve.hpp"

#include "CppUTest/TestHarness.h"

namespace {

gaits::opt::GaitSolution synthetic(double scale, int n) {
  gaits::opt::GaitSolution s;
  for (int i = 0; i < n; ++i) {
    s.z.push_back(scale * (i + 1));
    s.bound_lo_mult.push_back(scale * (i - 1));  // negative for i = 0 at scale > 0
    s.bound_hi_mult.push_back(scale * 0.5 * i);
    s.row_mult.push_back(-scale * (i + 2));
    s.close_row_mult.push_back(scale * (3 - i));
  }
  return s;
}

}  // namespace

TEST_GROUP(GaitContinuation){};

TEST(GaitContinuation, SecantPredictionExtrapolatesPrimalAndDualLinearly) {
  const gaits::opt::GaitSolution a = synthetic(1.0, 4), b = synthetic(2.0, 4);
  const double r = 0.75;  // e.g. v_a = 0, v_b = 0.2, v = 0.35
  const gaits::opt::GaitSolution p = gaits::opt::secant_prediction(a, b, r);
  for (size_t i = 0; i < 4; ++i) {
    DOUBLES_EQUAL(b.z[i] + r * (b.z[i] - a.z[i]), p.z[i], 1e-15);
    DOUBLES_EQUAL(b.row_mult[i] + r * (b.row_mult[i] - a.row_mult[i]), p.row_mult[i], 1e-15);
    DOUBLES_EQUAL(b.close_row_mult[i] + r * (b.close_row_mult[i] - a.close_row_mult[i]), p.close_row_mult[i], 1e-15);
    DOUBLES_EQUAL(b.bound_hi_mult[i] + r * (b.bound_hi_mult[i] - a.bound_hi_mult[i]), p.bound_hi_mult[i], 1e-15);
    // A bound multiplier is ≥ 0 (IPOPT's z_L, z_U): the extrapolation is cut at 0.
    const double lo = b.bound_lo_mult[i] + r * (b.bound_lo_mult[i] - a.bound_lo_mult[i]);
    DOUBLES_EQUAL(lo < 0.0 ? 0.0 : lo, p.bound_lo_mult[i], 1e-15);
  }
  DOUBLES_EQUAL(0.0, p.bound_lo_mult[0], 0.0);  // −2 − 0.75 = −2.75, cut
  // r = 0 is b itself.
  const gaits::opt::GaitSolution same = gaits::opt::secant_prediction(a, b, 0.0);
  for (size_t i = 0; i < 4; ++i) DOUBLES_EQUAL(b.z[i], same.z[i], 0.0);
}

TEST(GaitContinuation, SecantPredictionOfDifferentLayoutsIsTheNearerSolution) {
  const gaits::opt::GaitSolution a = synthetic(1.0, 3), b = synthetic(2.0, 4);
  const gaits::opt::GaitSolution p = gaits::opt::secant_prediction(a, b, 1.0);
  LONGS_EQUAL(4, static_cast<long>(p.z.size()));
  for (size_t i = 0; i < 4; ++i) {
    DOUBLES_EQUAL(b.z[i], p.z[i], 0.0);
    DOUBLES_EQUAL(b.row_mult[i], p.row_mult[i], 0.0);
  }
}
