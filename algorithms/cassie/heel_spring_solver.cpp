#include "algorithms/cassie/heel_spring_solver.hpp"

#include <cmath>

namespace cassie {

namespace {

Eigen::Matrix3d rot_z(double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  Eigen::Matrix3d r;
  r << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return r;
}

double wrap_pi(double a) {
  const double two_pi = 2.0 * kPi;
  a = std::fmod(a, two_pi);
  if (a > kPi) a -= two_pi;
  if (a <= -kPi) a += two_pi;
  return a;
}

}  // namespace

HeelSpringResult solve_heel_spring(const LegGeometry& g, const HeelSpringConfig& config, double knee_rad,
                                   double shin_rad, double tarsus_rad) {
  HeelSpringResult r{0.0, 0.0, HeelSpringStatus::kOk};
  if (!std::isfinite(knee_rad) || !std::isfinite(shin_rad) || !std::isfinite(tarsus_rad)) {
    r.status = HeelSpringStatus::kNonFiniteInput;
    return r;
  }
  // Hip-pitch frame H → knee → shin → tarsus (pose of the tarsus in H).
  const Eigen::Matrix3d R_HK = g.R_parent[kKnee] * rot_z(knee_rad - g.ref_rad[kKnee]);
  const Eigen::Matrix3d R_KS = g.R_parent[kShin] * rot_z(shin_rad - g.ref_rad[kShin]);
  const Eigen::Matrix3d R_ST = g.R_parent[kTarsus] * rot_z(tarsus_rad - g.ref_rad[kTarsus]);
  const Eigen::Matrix3d R_HS = R_HK * R_KS;
  const Eigen::Matrix3d R_HT = R_HS * R_ST;
  const Eigen::Vector3d p_HT = g.p_parent_m[kKnee] + R_HK * g.p_parent_m[kShin] + R_HS * g.p_parent_m[kTarsus];
  const Eigen::Vector3d ball_T = R_HT.transpose() * (g.achilles_ball_hip_pitch_m - p_HT);
  // Heel-spring hinge frame at angle 0 (ref 0).
  const Eigen::Vector3d b = g.R_parent[kHeelSpring].transpose() * (ball_T - g.p_parent_m[kHeelSpring]);
  const Eigen::Vector3d& c = g.achilles_point_heel_spring_m;
  const double L = g.achilles_length_m;
  const double A = b.x() * c.x() + b.y() * c.y();
  const double S = b.y() * c.x() - b.x() * c.y();
  const double K = 0.5 * (c.squaredNorm() + b.squaredNorm() - L * L) - b.z() * c.z();
  const double radius = std::hypot(A, S);
  if (!(radius > 1e-12) || !(std::fabs(K) <= radius)) {
    r.status = HeelSpringStatus::kInconsistent;
    r.gamma_m = std::sqrt((c - b).squaredNorm()) - L;
    return r;
  }
  const double phi = std::atan2(S, A);
  const double delta = std::acos(K / radius);
  const double t1 = wrap_pi(phi + delta);
  const double t2 = wrap_pi(phi - delta);
  double theta = std::fabs(t1) <= std::fabs(t2) ? t1 : t2;
  for (int it = 0; it < 2; ++it) {
    const double f = A * std::cos(theta) + S * std::sin(theta) - K;
    const double df = -A * std::sin(theta) + S * std::cos(theta);
    if (std::fabs(df) > 1e-12 * radius) theta -= f / df;
  }
  const Eigen::Vector3d p = rot_z(theta) * c;
  const double gamma = (p - b).norm() - L;
  if (!(std::fabs(theta) <= config.max_abs_deflection_rad)) {
    r.status = HeelSpringStatus::kOutOfRange;
    r.gamma_m = (c - b).norm() - L;
    return r;
  }
  r.heel_spring_rad = theta;
  r.gamma_m = gamma;
  return r;
}

}  // namespace cassie
