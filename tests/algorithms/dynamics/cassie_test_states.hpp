#pragma once
// Test-only: random Cassie states near the table's initial pose for the full and simple models.
#include <Eigen/Geometry>

#include <random>

#include "algorithms/cassie/cassie_parameters.hpp"
#include "algorithms/dynamics/cassie_models.hpp"

namespace dynamics_test {

// Pelvis near (0, 0, 1) with a tilt/yaw of up to ~0.3 rad, leg joints within ±0.25 rad of the
// initial pose (springs within ±0.1 rad of rest), velocities uniform in ±1.
template <dynamics::CassieModelKind kKind>
void random_cassie_state(std::mt19937& rng, Eigen::Matrix<double, dynamics::CassieModelTraits<kKind>::kNq, 1>& q,
                         Eigen::Matrix<double, dynamics::CassieModelTraits<kKind>::kNv, 1>& v) {
  using Traits = dynamics::CassieModelTraits<kKind>;
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  q.setZero();
  q(0) = 0.1 * u(rng);
  q(1) = 0.1 * u(rng);
  q(2) = 1.0 + 0.05 * u(rng);
  const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
  const Eigen::Quaterniond quat(Eigen::AngleAxisd(0.3 * u(rng), axis));
  q(3) = quat.w();
  q(4) = quat.x();
  q(5) = quat.y();
  q(6) = quat.z();
  for (int s = 0; s < 2; ++s) {
    const cassie::LegSide side = static_cast<cassie::LegSide>(s);
    for (int j = 0; j < Traits::kJointsPerLeg; ++j) {
      const cassie::LegJoint full_joint =
          kKind == dynamics::CassieModelKind::kFull ? static_cast<cassie::LegJoint>(j) : cassie::kSimpleToFull[j];
      const bool spring = full_joint == cassie::kShin || full_joint == cassie::kHeelSpring;
      q(dynamics::cassie_q_index<kKind>(side, j)) =
          cassie::initial_leg_angle(side, full_joint) + (spring ? 0.1 : 0.25) * u(rng);
    }
  }
  for (int i = 0; i < Traits::kNv; ++i) v(i) = u(rng);
}

}  // namespace dynamics_test
