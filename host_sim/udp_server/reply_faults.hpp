#pragma once
// Fault injection on the simulator server's replies: independent random loss (seeded, so a run is
// reproducible) and a blackout window in simulated time.
#include <cstdint>

namespace host_sim::udp_server {

// Simulated time is a sum of 0.5 ms steps with rounding error; a step that ends at T0 or T1 to within
// this tolerance counts as ending exactly there.
constexpr double kTimeTolerance_s = 1e-9;

enum class ReplyFate : uint8_t { kSend, kDropLoss, kDropBlackout };

class ReplyFaults {
 public:
  // `loss_probability` in [0, 1]; blackout while start_s <= t < end_s (no blackout if end <= start).
  ReplyFaults(double loss_probability, uint64_t seed, double blackout_start_s, double blackout_end_s);

  // What happens to the reply produced at simulated time `sim_time_s`. One loss draw per call
  // outside the blackout, so the loss pattern depends only on the seed and the reply count.
  ReplyFate decide(double sim_time_s);

  bool after_blackout(double sim_time_s) const {
    return has_blackout() && sim_time_s >= blackout_end_s_ - kTimeTolerance_s;
  }
  bool has_blackout() const { return blackout_end_s_ > blackout_start_s_; }

 private:
  // splitmix64: a tiny, well-mixed generator with a fixed definition (reproducible across
  // standard libraries, unlike std::uniform_real_distribution).
  uint64_t next();

  double loss_probability_;
  uint64_t state_;
  double blackout_start_s_;
  double blackout_end_s_;
};

}  // namespace host_sim::udp_server
