#include "host_sim/sim/imu_model.hpp"

#include <cmath>

namespace host_sim {

ImuNoise::ImuNoise(const ImuNoiseConfig& config, unsigned long long seed, double sample_period_s)
    : config_(config), dt_(sample_period_s), rng_(seed) {
  for (int i = 0; i < 3; ++i) {
    gyro_bias_[i] = config.gyro_initial_bias_rad_s[i];
    accel_bias_[i] = config.accel_initial_bias_m_s2[i];
  }
}

void ImuNoise::corrupt(double gyro_rad_s[3], double accel_m_s2[3]) {
  // A white-noise density N sampled every dt has standard deviation N / sqrt(dt); a bias walk of
  // density W moves by W sqrt(dt) per sample.
  const double gyro_sigma = config_.gyro_noise_density_rad_s_sqrtHz / std::sqrt(dt_);
  const double accel_sigma = config_.accel_noise_density_m_s2_sqrtHz / std::sqrt(dt_);
  const double gyro_walk = config_.gyro_bias_walk_rad_s2_sqrtHz * std::sqrt(dt_);
  const double accel_walk = config_.accel_bias_walk_m_s3_sqrtHz * std::sqrt(dt_);
  for (int i = 0; i < 3; ++i) {
    gyro_bias_[i] += gyro_walk * normal_(rng_);
    accel_bias_[i] += accel_walk * normal_(rng_);
    gyro_rad_s[i] += gyro_bias_[i] + gyro_sigma * normal_(rng_);
    accel_m_s2[i] += accel_bias_[i] + accel_sigma * normal_(rng_);
  }
}

}  // namespace host_sim
