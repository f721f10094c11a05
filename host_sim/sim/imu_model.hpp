#pragma once
// VN-100-like IMU errors on top of MuJoCo's ideal site sensors: white noise and a bias random
// walk per axis, for the gyro and the accelerometer; deterministic for a given seed.
#include <random>

namespace host_sim {

struct ImuNoiseConfig {
  double gyro_noise_density_rad_s_sqrtHz = 0.0;     // 0 = ideal
  double accel_noise_density_m_s2_sqrtHz = 0.0;
  double gyro_bias_walk_rad_s2_sqrtHz = 0.0;        // bias random-walk density
  double accel_bias_walk_m_s3_sqrtHz = 0.0;
  double gyro_initial_bias_rad_s[3] = {0.0, 0.0, 0.0};
  double accel_initial_bias_m_s2[3] = {0.0, 0.0, 0.0};
};

class ImuNoise {
 public:
  ImuNoise(const ImuNoiseConfig& config, unsigned long long seed, double sample_period_s);
  // Adds this sample's errors in place (axes of the IMU frame).
  void corrupt(double gyro_rad_s[3], double accel_m_s2[3]);
  const double* gyro_bias() const { return gyro_bias_; }
  const double* accel_bias() const { return accel_bias_; }

 private:
  ImuNoiseConfig config_;
  double dt_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double gyro_bias_[3];
  double accel_bias_[3];
};

}  // namespace host_sim
