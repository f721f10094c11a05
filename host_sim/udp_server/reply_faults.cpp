#include "host_sim/udp_server/reply_faults.hpp"

namespace host_sim::udp_server {

ReplyFaults::ReplyFaults(double loss_probability, uint64_t seed, double blackout_start_s, double blackout_end_s)
    : loss_probability_(loss_probability),
      state_(seed),
      blackout_start_s_(blackout_start_s),
      blackout_end_s_(blackout_end_s) {}

uint64_t ReplyFaults::next() {
  uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

ReplyFate ReplyFaults::decide(double sim_time_s) {
  if (has_blackout() && sim_time_s >= blackout_start_s_ - kTimeTolerance_s &&
      sim_time_s < blackout_end_s_ - kTimeTolerance_s) {
    return ReplyFate::kDropBlackout;
  }
  if (loss_probability_ <= 0.0) return ReplyFate::kSend;
  const double u = static_cast<double>(next() >> 11) * 0x1.0p-53;  // uniform in [0, 1)
  return u < loss_probability_ ? ReplyFate::kDropLoss : ReplyFate::kSend;
}

}  // namespace host_sim::udp_server
