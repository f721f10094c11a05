// Contact classifier (paper Sec. III-A-2): 75 N threshold, 5 ms hold, immediate loss, chatter,
// configurable thresholds, fail-safe on non-finite input. Samples at the 2 kHz control rate.
#include <cmath>
#include <limits>

#include "algorithms/cassie/contact_classifier.hpp"

#include "CppUTest/TestHarness.h"

using namespace cassie;

namespace {
constexpr double kDt = 0.0005;
}

TEST_GROUP(ContactClassifier) {
  ContactClassifierConfig config;
  ContactClassifierState state;
};

TEST(ContactClassifier, RegistersContactAfterForceHeldAboveThresholdFor5ms) {
  // Samples at t = 0, 0.5, ..., 5 ms above threshold: contact on the sample at 5 ms (the 11th).
  for (int i = 0; i < 10; ++i) CHECK_FALSE(contact_classifier_update(config, &state, 200.0, kDt));
  CHECK_TRUE(contact_classifier_update(config, &state, 200.0, kDt));
  CHECK_TRUE(contact_classifier_update(config, &state, 200.0, kDt));
}

TEST(ContactClassifier, ForceAtOrBelowThresholdNeverRegisters) {
  for (int i = 0; i < 1000; ++i) CHECK_FALSE(contact_classifier_update(config, &state, 75.0, kDt));
  for (int i = 0; i < 1000; ++i) CHECK_FALSE(contact_classifier_update(config, &state, 74.9, kDt));
}

TEST(ContactClassifier, JustAboveThresholdRegistersAfterHold) {
  int first = -1;
  for (int i = 0; i < 40 && first < 0; ++i) {
    if (contact_classifier_update(config, &state, 75.01, kDt)) first = i;
  }
  CHECK_EQUAL(10, first);
}

TEST(ContactClassifier, LosesContactOnFirstSampleBelowThreshold) {
  for (int i = 0; i < 20; ++i) contact_classifier_update(config, &state, 300.0, kDt);
  CHECK_TRUE(state.in_contact);
  CHECK_FALSE(contact_classifier_update(config, &state, 74.0, kDt));
  // Re-registration needs a new full hold.
  for (int i = 0; i < 10; ++i) CHECK_FALSE(contact_classifier_update(config, &state, 300.0, kDt));
  CHECK_TRUE(contact_classifier_update(config, &state, 300.0, kDt));
}

TEST(ContactClassifier, ChatterAroundThresholdNeverRegisters) {
  // 4 ms above, one sample below, repeated: the hold restarts every time.
  for (int cycle = 0; cycle < 50; ++cycle) {
    for (int i = 0; i < 9; ++i) CHECK_FALSE(contact_classifier_update(config, &state, 120.0, kDt));
    CHECK_FALSE(contact_classifier_update(config, &state, 60.0, kDt));
  }
}

TEST(ContactClassifier, ChatterInContactBreaksContactEachDip) {
  for (int i = 0; i < 20; ++i) contact_classifier_update(config, &state, 300.0, kDt);
  CHECK_TRUE(state.in_contact);
  CHECK_FALSE(contact_classifier_update(config, &state, 70.0, kDt));
  CHECK_FALSE(contact_classifier_update(config, &state, 80.0, kDt));
  CHECK_FALSE(state.in_contact);
}

TEST(ContactClassifier, ThresholdAndHoldAreConfigurable) {
  config.threshold_N = 100.0;
  config.hold_s = 0.002;
  for (int i = 0; i < 100; ++i) CHECK_FALSE(contact_classifier_update(config, &state, 90.0, kDt));
  for (int i = 0; i < 4; ++i) CHECK_FALSE(contact_classifier_update(config, &state, 110.0, kDt));
  CHECK_TRUE(contact_classifier_update(config, &state, 110.0, kDt));
  // Zero hold: contact on the first sample above.
  contact_classifier_reset(&state);
  config.hold_s = 0.0;
  CHECK_TRUE(contact_classifier_update(config, &state, 110.0, kDt));
}

TEST(ContactClassifier, HoldCountsTimeNotSamples) {
  // At 500 Hz (2 ms period) the 5 ms hold is reached on the 4th sample above (t = 6 ms ≥ 5 ms).
  for (int i = 0; i < 3; ++i) CHECK_FALSE(contact_classifier_update(config, &state, 200.0, 0.002));
  CHECK_TRUE(contact_classifier_update(config, &state, 200.0, 0.002));
}

TEST(ContactClassifier, NonFiniteForceBreaksContact) {
  for (int i = 0; i < 20; ++i) contact_classifier_update(config, &state, 300.0, kDt);
  CHECK_FALSE(contact_classifier_update(config, &state, std::numeric_limits<double>::quiet_NaN(), kDt));
  CHECK_FALSE(state.in_contact);
  CHECK_FALSE(contact_classifier_update(config, &state, 300.0, std::numeric_limits<double>::infinity()));
}
