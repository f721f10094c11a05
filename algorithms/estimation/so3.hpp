#pragma once
// Rotation helpers for the estimator: the skew matrix, the exponential map Λ(α) = exp([α]×)
// (seed paper, Sec. III-A, eq. for Λ) and its inverse, numerically safe at small and large angles.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

namespace estimation {

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return S;
}

// Λ(α) = I + sin‖α‖/‖α‖ [α]× + (1 − cos‖α‖)/‖α‖² [α]×² (Rodrigues).
// Why the branch: both coefficients are 0/0 at α = 0; below 1e-4 rad their Taylor series to the
// shown order are exact in double precision (next terms ~θ⁴/120 < 1e-18). A public Cassie stack
// had this branch inverted (NaN at exactly zero rotation); tests/algorithms/estimation checks α = 0.
inline Eigen::Matrix3d so3_exp(const Eigen::Vector3d& alpha) {
  const double theta2 = alpha.squaredNorm();
  const double theta = std::sqrt(theta2);
  double a, b;  // sin θ / θ and (1 − cos θ) / θ²
  if (theta < 1e-4) {
    a = 1.0 - theta2 / 6.0;
    b = 0.5 - theta2 / 24.0;
  } else {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / theta2;
  }
  const Eigen::Matrix3d S = skew(alpha);
  return Eigen::Matrix3d::Identity() + a * S + b * S * S;
}

// The rotation vector of R (inverse of so3_exp for angles below π).
inline Eigen::Vector3d so3_log(const Eigen::Matrix3d& R) {
  const double c = std::fmin(1.0, std::fmax(-1.0, 0.5 * (R.trace() - 1.0)));
  const double theta = std::acos(c);
  const Eigen::Vector3d w(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  if (theta < 1e-4) return 0.5 * (1.0 + theta * theta / 6.0) * w;
  return theta / (2.0 * std::sin(theta)) * w;
}

// Re-orthonormalises a rotation matrix that accumulated rounding (Gram-Schmidt on the columns).
inline Eigen::Matrix3d orthonormalize(const Eigen::Matrix3d& R) {
  Eigen::Vector3d x = R.col(0).normalized();
  Eigen::Vector3d y = (R.col(1) - x.dot(R.col(1)) * x).normalized();
  Eigen::Matrix3d out;
  out.col(0) = x;
  out.col(1) = y;
  out.col(2) = x.cross(y);
  return out;
}

}  // namespace estimation
