#include <cmath>

#include "host_sim/sim/encoder_model.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(EncoderModel){};

TEST(EncoderModel, QuantisesToTheDocumentedResolution) {
  // Protocol facts §6: 3.07e-5 rad (gear 25), 4.79e-5 rad (gear 16), 4.79e-7 rad (foot, 18 bits,
  // gear 50); joint encoders 2.40e-5 rad (18 bits) and 7.67e-4 rad (13 bits).
  DOUBLES_EQUAL(3.07e-5, host_sim::counts_to_rad(1, 13) / 25.0, 0.01e-5);
  DOUBLES_EQUAL(4.79e-5, host_sim::counts_to_rad(1, 13) / 16.0, 0.01e-5);
  DOUBLES_EQUAL(4.79e-7, host_sim::counts_to_rad(1, 18) / 50.0, 0.01e-7);
  DOUBLES_EQUAL(2.40e-5, host_sim::counts_to_rad(1, 18), 0.01e-5);
  DOUBLES_EQUAL(7.67e-4, host_sim::counts_to_rad(1, 13), 0.01e-4);
}

TEST(EncoderModel, TruncatesTowardZero) {
  const double step = host_sim::counts_to_rad(1, 13);
  LONGS_EQUAL(2, host_sim::encoder_counts(2.9 * step, 13));
  LONGS_EQUAL(-2, host_sim::encoder_counts(-2.9 * step, 13));
}

TEST(EncoderModel, DriveVelocityFilterReadsAConstantRate) {
  host_sim::DriveEncoder encoder(13, 16.0);
  const double rate = 2.0;  // rad/s joint side
  for (int n = 0; n < 200; ++n) encoder.sample(-1.0 + rate * 0.0005 * n);
  DOUBLES_EQUAL(rate, encoder.velocity_rad_s(), 0.02);  // within quantisation noise
}

TEST(EncoderModel, DriveVelocityIsZeroWhileStillAfterPriming) {
  host_sim::DriveEncoder encoder(13, 25.0);
  encoder.sample(0.3);
  DOUBLES_EQUAL(0.0, encoder.velocity_rad_s(), 0.0);
}

TEST(EncoderModel, JointVelocityFilterReadsAConstantRate) {
  host_sim::JointEncoder encoder(18);
  const double rate = -1.5;
  for (int n = 0; n < 2000; ++n) encoder.sample(1.4 + rate * 0.0005 * n);
  // DC gain of the IIR differentiator is 49.392 / 0.02465 per sample = 1.0018 × 2 kHz.
  DOUBLES_EQUAL(rate * 1.0018, encoder.velocity_rad_s(), 0.01);
}
