#include "algorithms/cassie/constrained_jacobian.hpp"

#include <cmath>

namespace cassie {

ActiveVector active_from_leg(const LegVector& v) {
  ActiveVector a;
  for (int i = 0; i < kNumActive; ++i) a[i] = v[kActiveJoints[i]];
  return a;
}

LegVector leg_from_active(const ActiveVector& a, double passive) {
  LegVector v;
  for (int i = 0; i < kNumActive; ++i) v[kActiveJoints[i]] = a[i];
  v[kPassiveJoint] = passive;
  return v;
}

ConstrainedJacobianStatus constrained_ankle_jacobian(const LegGeometry& g, const LegPoses& poses,
                                                     const ConstrainedJacobianConfig& config,
                                                     ConstrainedLegJacobian* out) {
  out->J_bar_P.setZero();
  out->passive_per_active.setZero();
  out->p_ankle_P_m = ankle_pivot_P(g, poses);
  AchillesConstraint c;
  const AchillesLoopStatus loop = achilles_constraint(g, poses, &c);
  out->gamma_m = c.gamma_m;
  for (int i = 0; i < kNumActive; ++i) out->J_c_a[i] = c.J_c[kActiveJoints[i]];
  out->J_c_p = c.J_c[kPassiveJoint];
  if (loop != AchillesLoopStatus::kOk) return ConstrainedJacobianStatus::kDegenerateLoop;
  if (!(std::fabs(out->J_c_p) >= config.min_abs_passive_gain_m_per_rad)) {
    return ConstrainedJacobianStatus::kSingularPassive;
  }
  LegJacobian J_ee;
  point_jacobian_P(g, poses, kTarsus, out->p_ankle_P_m, &J_ee);
  out->passive_per_active = -out->J_c_a / out->J_c_p;
  for (int i = 0; i < kNumActive; ++i) {
    out->J_bar_P.col(i) = J_ee.col(kActiveJoints[i]) + J_ee.col(kPassiveJoint) * out->passive_per_active[i];
  }
  return ConstrainedJacobianStatus::kOk;
}

}  // namespace cassie
