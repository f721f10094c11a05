#pragma once
// Contact switch from the implicit leg force (paper Sec. III-A-2): contact is registered when the
// axial leg force (ground_reaction_force.hpp) has stayed above 75 N for at least 5 ms, and broken
// as soon as it drops below 75 N. Threshold and hold time are configuration values. Time enters
// as the sample period of each update (no clock inside).
//
// Hold semantics: the first sample above the threshold starts the hold at 0 s; each further sample
// above adds its period; contact is registered on the sample at which the accumulated time reaches
// hold_s (with a 1e-9 s tolerance against rounding of the period sum). Any sample at or below the
// threshold resets the hold and, if in contact, breaks contact on that sample. A non-finite force
// or period counts as "below" (fail safe: no contact).
namespace cassie {

struct ContactClassifierConfig {
  double threshold_N = 75.0;  // paper Sec. III-A-2
  double hold_s = 0.005;      // paper Sec. III-A-2
};

struct ContactClassifierState {
  bool in_contact = false;
  bool above = false;     // previous sample was above the threshold
  double held_s = 0.0;    // time the force has been above the threshold
};

// Updates the state with one sample; returns the contact decision after this sample.
bool contact_classifier_update(const ContactClassifierConfig& config, ContactClassifierState* state,
                               double axial_force_N, double sample_period_s);

void contact_classifier_reset(ContactClassifierState* state);

}  // namespace cassie
