#pragma once
// value_of(x): the plain double inside a scalar, for decisions (thresholds, status checks) that
// must not depend on derivative parts. double → itself; Eigen's AutoDiffScalar (nested or not) →
// its value(), recursively. Keeps algorithms/ free of any AutoDiff include.
// atan2_generic(y, x): atan2 for any scalar with + − × / sqrt asin (Eigen 3.4's AutoDiff atan2
// returns a dynamic-size derivative vector, i.e. allocates).
#include <cmath>

namespace dynamics {

inline double value_of(double x) { return x; }

template <typename S>
double value_of(const S& x) {
  return value_of(x.value());
}

// atan2(y, x) = φ0 + asin(y' / |(x', y')|), where φ0 = atan2 of the values and (x', y') is (x, y)
// rotated by −φ0: exact in value (y' ≈ 0), with the exact derivative (x dy − y dx)/(x² + y²).
// Precondition: (x, y) ≠ (0, 0).
template <typename S>
S atan2_generic(const S& y, const S& x) {
  using std::asin;
  using std::sqrt;
  const double phi0 = std::atan2(value_of(y), value_of(x));
  const double c = std::cos(phi0);
  const double s = std::sin(phi0);
  const S x_rot = c * x + s * y;
  const S y_rot = c * y - s * x;
  return S(phi0) + asin(y_rot / sqrt(x_rot * x_rot + y_rot * y_rot));
}

}  // namespace dynamics
