#pragma once
// Cassie's encoders as the Agility simulator models them (protocol facts §6): absolute encoders
// quantised to 2^bits counts per revolution (truncated toward zero), drive velocity from a 9-tap
// FIR differentiator on the counts, joint velocity from an IIR differentiator on the quantised
// angle. Both filters run at the 2 kHz sample rate.
#include <cstdint>

#include "algorithms/cassie/cassie_sensing.hpp"

namespace host_sim {

// A motor-shaft encoder behind a gearbox: it sees gear × joint angle.
class DriveEncoder {
 public:
  DriveEncoder() = default;
  DriveEncoder(int bits, double gear) : bits_(bits), gear_(gear) {}
  // Samples the joint angle; returns nothing, read position_rad()/velocity_rad_s() after.
  void sample(double joint_angle_rad);
  double position_rad() const { return position_rad_; }
  double velocity_rad_s() const { return velocity_rad_s_; }

 private:
  int bits_ = 13;
  double gear_ = 1.0;
  int64_t history_[cassie::kDriveVelocityTaps] = {};
  bool primed_ = false;
  double position_rad_ = 0.0;
  double velocity_rad_s_ = 0.0;
};

// An encoder directly on a joint (shin, tarsus, foot).
class JointEncoder {
 public:
  JointEncoder() = default;
  explicit JointEncoder(int bits) : bits_(bits) {}
  void sample(double joint_angle_rad);
  double position_rad() const { return position_rad_; }
  double velocity_rad_s() const { return velocity_rad_s_; }

 private:
  int bits_ = 18;
  double x_[4] = {};  // quantised angle history, newest first
  double y_[2] = {};  // filter output history, newest first
  bool primed_ = false;
  double position_rad_ = 0.0;
  double velocity_rad_s_ = 0.0;
};

// Quantisation shared by both: counts of 2^bits per revolution, truncated toward zero.
int64_t encoder_counts(double angle_rad, int bits);
double counts_to_rad(int64_t counts, int bits);

}  // namespace host_sim
