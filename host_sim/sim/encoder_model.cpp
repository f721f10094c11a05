#include "host_sim/sim/encoder_model.hpp"

#include <cmath>

namespace host_sim {

namespace {
constexpr double kTwoPi = 2.0 * cassie::kPi;
constexpr double kSampleRate_Hz = 2000.0;
}  // namespace

int64_t encoder_counts(double angle_rad, int bits) {
  return static_cast<int64_t>(std::trunc(angle_rad / kTwoPi * std::ldexp(1.0, bits)));
}

double counts_to_rad(int64_t counts, int bits) {
  return static_cast<double>(counts) * kTwoPi / std::ldexp(1.0, bits);
}

void DriveEncoder::sample(double joint_angle_rad) {
  const int64_t counts = encoder_counts(gear_ * joint_angle_rad, bits_);
  if (!primed_) {  // the simulator pre-fills the history with the first reading
    for (int64_t& h : history_) h = counts;
    primed_ = true;
  }
  for (int k = cassie::kDriveVelocityTaps - 1; k > 0; --k) history_[k] = history_[k - 1];
  history_[0] = counts;
  double sum = 0.0;
  for (int k = 0; k < cassie::kDriveVelocityTaps; ++k) {
    sum += cassie::kDriveVelocityFir[k] * static_cast<double>(history_[k]);
  }
  const double rad_per_count = counts_to_rad(1, bits_) / gear_;
  position_rad_ = counts_to_rad(counts, bits_) / gear_;
  velocity_rad_s_ = sum * rad_per_count * kSampleRate_Hz / cassie::kDriveVelocityFirRampGain;
}

void JointEncoder::sample(double joint_angle_rad) {
  const double x = counts_to_rad(encoder_counts(joint_angle_rad, bits_), bits_);
  if (!primed_) {
    for (double& h : x_) h = x;
    primed_ = true;
  }
  for (int k = 3; k > 0; --k) x_[k] = x_[k - 1];
  x_[0] = x;
  const double* b = cassie::kJointVelocityIirB;
  const double* a = cassie::kJointVelocityIirA;
  const double y = b[0] * x_[0] + b[1] * x_[1] + b[2] * x_[2] + b[3] * x_[3] - a[1] * y_[0] - a[2] * y_[1];
  y_[1] = y_[0];
  y_[0] = y;
  position_rad_ = x;
  velocity_rad_s_ = y;
}

}  // namespace host_sim
