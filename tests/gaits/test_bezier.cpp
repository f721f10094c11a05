// gaits/bezier.hpp against closed forms (end-point interpolation, derivatives at the ends,
// monomials) and central finite differences; guards against B'' computed with the B' routine.
#include <cmath>

#include "gaits/bezier.hpp"

#include "CppUTest/TestHarness.h"

namespace {
const double kAlpha[gaits::kBezierCoefficients] = {0.3, -0.2, 0.9, 1.4, -0.7, 0.1, 0.5};
}

TEST_GROUP(Bezier){};

TEST(Bezier, InterpolatesFirstAndLastCoefficient) {
  DOUBLES_EQUAL(kAlpha[0], gaits::bezier_value(kAlpha, 0.0), 1e-15);
  DOUBLES_EQUAL(kAlpha[6], gaits::bezier_value(kAlpha, 1.0), 1e-15);
}

TEST(Bezier, EndDerivativesMatchClosedForm) {
  // B'(0) = M (α1 − α0), B'(1) = M (α6 − α5), B''(0) = M(M−1)(α2 − 2α1 + α0).
  DOUBLES_EQUAL(6.0 * (kAlpha[1] - kAlpha[0]), gaits::bezier_d1(kAlpha, 0.0), 1e-13);
  DOUBLES_EQUAL(6.0 * (kAlpha[6] - kAlpha[5]), gaits::bezier_d1(kAlpha, 1.0), 1e-13);
  DOUBLES_EQUAL(30.0 * (kAlpha[2] - 2 * kAlpha[1] + kAlpha[0]), gaits::bezier_d2(kAlpha, 0.0), 1e-12);
  DOUBLES_EQUAL(30.0 * (kAlpha[6] - 2 * kAlpha[5] + kAlpha[4]), gaits::bezier_d2(kAlpha, 1.0), 1e-12);
}

TEST(Bezier, ReproducesQuadraticMonomialExactly) {
  // s² in Bernstein form of degree 6: α_k = k(k−1)/30.
  double a[7];
  for (int k = 0; k < 7; ++k) a[k] = k * (k - 1) / 30.0;
  for (double s = 0.0; s <= 1.0; s += 0.125) {
    DOUBLES_EQUAL(s * s, gaits::bezier_value(a, s), 1e-14);
    DOUBLES_EQUAL(2.0 * s, gaits::bezier_d1(a, s), 1e-13);
    DOUBLES_EQUAL(2.0, gaits::bezier_d2(a, s), 1e-12);
  }
}

TEST(Bezier, DerivativesMatchCentralFiniteDifferences) {
  const double h = 1e-5;
  for (double s = 0.05; s < 0.96; s += 0.1) {
    const double d1_fd = (gaits::bezier_value(kAlpha, s + h) - gaits::bezier_value(kAlpha, s - h)) / (2 * h);
    const double d2_fd = (gaits::bezier_d1(kAlpha, s + h) - gaits::bezier_d1(kAlpha, s - h)) / (2 * h);
    DOUBLES_EQUAL(d1_fd, gaits::bezier_d1(kAlpha, s), 1e-8);
    DOUBLES_EQUAL(d2_fd, gaits::bezier_d2(kAlpha, s), 1e-7);
    // The public-code defect (B'' = B') would fail here for this α.
    CHECK(std::fabs(gaits::bezier_d2(kAlpha, s) - gaits::bezier_d1(kAlpha, s)) > 1e-3);
  }
}

TEST(Bezier, WeightsReproduceEvaluation) {
  double w0[7], w1[7], w2[7];
  gaits::bezier_weights(0.37, w0, w1, w2);
  double b0 = 0, b1 = 0, b2 = 0;
  for (int k = 0; k < 7; ++k) {
    b0 += w0[k] * kAlpha[k];
    b1 += w1[k] * kAlpha[k];
    b2 += w2[k] * kAlpha[k];
  }
  DOUBLES_EQUAL(gaits::bezier_value(kAlpha, 0.37), b0, 1e-14);
  DOUBLES_EQUAL(gaits::bezier_d1(kAlpha, 0.37), b1, 1e-13);
  DOUBLES_EQUAL(gaits::bezier_d2(kAlpha, 0.37), b2, 1e-12);
}

TEST(Bezier, ClampsPhaseOutsideUnitInterval) {
  DOUBLES_EQUAL(kAlpha[6], gaits::bezier_value(kAlpha, 1.3), 1e-15);
  DOUBLES_EQUAL(kAlpha[0], gaits::bezier_value(kAlpha, -0.2), 1e-15);
}
