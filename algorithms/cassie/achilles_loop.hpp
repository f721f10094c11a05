#pragma once
// The achilles loop closure of paper Sec. III-A-1: Γ_f(q) = d(q) − 0.5012 ≡ 0, d = distance from
// the rod's ball joint on the hip-pitch body to the rod's connect point on the heel spring, and
// its Jacobian J_c = ∂Γ_f/∂q_leg = eᵀ (J_heelpt − J_ball), e the unit vector ball → heel point.
// Only knee, shin, tarsus and heel spring move the heel point relative to the hip-pitch body, so
// the hip columns of J_c vanish (to rounding).
#include <Eigen/Core>

#include "algorithms/cassie/leg_kinematics.hpp"

namespace cassie {

enum class AchillesLoopStatus : int { kOk = 0, kDegenerate };  // kDegenerate: d ≈ 0 (no direction)

struct AchillesConstraint {
  double gamma_m;      // Γ_f = d − L
  double distance_m;   // d
  Eigen::Matrix<double, 1, kNumLegJoints> J_c;  // [m/rad], LegJoint order
};

AchillesLoopStatus achilles_constraint(const LegGeometry& geometry, const LegPoses& poses,
                                       AchillesConstraint* out);

}  // namespace cassie
