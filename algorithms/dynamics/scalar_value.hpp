#pragma once
// value_of(x): the plain double inside a scalar, for decisions (thresholds, status checks) that
// must not depend on derivative parts. double → itself; Eigen's AutoDiffScalar (nested or not) →
// its value(), recursively. Keeps algorithms/ free of any AutoDiff include.
namespace dynamics {

inline double value_of(double x) { return x; }

template <typename S>
double value_of(const S& x) {
  return value_of(x.value());
}

}  // namespace dynamics
