#pragma once
// Heel-spring deflection from the measured joints (paper Sec. III-A-1: Cassie has no heel-spring
// encoder; the paper uses gradient-descent IK). Closed form instead: the achilles connect point c
// turns about the heel-spring hinge axis, so with the rod's ball joint B expressed in the hinge
// frame (B' = R_hᵀ (B_tarsus − o_h), at heel angle 0), Γ_f = 0 reads
//     |Rz(θ) c − B'|² = L²   ⇔   A cos θ + S sin θ = K,
//     A = B'x cx + B'y cy,  S = B'y cx − B'x cy,  K = (|c|² + |B'|² − L²)/2 − B'z cz,
// whose roots are θ = atan2(S, A) ± acos(K / √(A² + S²)). The root of smaller |θ| is the
// physical one (the other is the rod folded across the spring); two Newton steps on the scalar
// equation remove the rounding of acos near its ends. Only knee, shin and tarsus enter: the ball
// joint and the whole chain are carried by the hip-pitch body, so hip angles cancel.
#include "algorithms/cassie/leg_geometry.hpp"

namespace cassie {

enum class HeelSpringStatus : int {
  kOk = 0,
  kNonFiniteInput,  // a joint angle is NaN/Inf
  kInconsistent,    // no heel angle closes the loop (|K| > √(A² + S²))
  kOutOfRange,      // the solution exceeds max_abs_deflection_rad
};

struct HeelSpringConfig {
  double max_abs_deflection_rad = 0.15;  // jpreher: reject |x| > 0.15 rad (control-estimation facts)
};

struct HeelSpringResult {
  double heel_spring_rad;  // 0 unless status == kOk
  double gamma_m;          // Γ_f at the returned angle (at 0 on failure; NaN never returned)
  HeelSpringStatus status;
};

HeelSpringResult solve_heel_spring(const LegGeometry& geometry, const HeelSpringConfig& config,
                                   double knee_rad, double shin_rad, double tarsus_rad);

}  // namespace cassie
