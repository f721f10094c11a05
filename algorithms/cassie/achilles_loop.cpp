#include "algorithms/cassie/achilles_loop.hpp"

namespace cassie {

AchillesLoopStatus achilles_constraint(const LegGeometry& g, const LegPoses& poses, AchillesConstraint* out) {
  const Eigen::Vector3d ball = achilles_ball_P(g, poses);
  const Eigen::Vector3d heel = achilles_heel_point_P(g, poses);
  const Eigen::Vector3d diff = heel - ball;
  out->distance_m = diff.norm();
  out->gamma_m = out->distance_m - g.achilles_length_m;
  if (!(out->distance_m > 1e-9)) {
    out->J_c.setZero();
    return AchillesLoopStatus::kDegenerate;
  }
  const Eigen::Vector3d e = diff / out->distance_m;
  LegJacobian J_heel, J_ball;
  point_jacobian_P(g, poses, kHeelSpring, heel, &J_heel);
  point_jacobian_P(g, poses, kHipPitch, ball, &J_ball);
  out->J_c = e.transpose() * (J_heel - J_ball);
  return AchillesLoopStatus::kOk;
}

}  // namespace cassie
