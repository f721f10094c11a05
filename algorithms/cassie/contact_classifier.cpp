#include "algorithms/cassie/contact_classifier.hpp"

#include <cmath>

namespace cassie {

bool contact_classifier_update(const ContactClassifierConfig& config, ContactClassifierState* s,
                               double force_N, double period_s) {
  const bool valid = std::isfinite(force_N) && std::isfinite(period_s) && period_s >= 0.0;
  if (!valid || !(force_N > config.threshold_N)) {
    contact_classifier_reset(s);
    return false;
  }
  if (s->above) {
    s->held_s += period_s;
  } else {
    s->above = true;
    s->held_s = 0.0;
  }
  if (s->held_s >= config.hold_s - 1e-9) s->in_contact = true;
  return s->in_contact;
}

void contact_classifier_reset(ContactClassifierState* s) {
  s->in_contact = false;
  s->above = false;
  s->held_s = 0.0;
}

}  // namespace cassie
