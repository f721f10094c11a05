#pragma once
// Cassie's leg as a constrained manipulator (paper Sec. III-A-1). With the leg coordinates split
// into the 7 active ones θ_a (hip roll, hip yaw, hip pitch, knee, shin, heel spring, foot; see
// kActiveJoints) and the passive tarsus θ_p, the achilles constraint gives
//     0 = J_c,a θ̇_a + J_c,p θ̇_p   ⇒   θ̇_p = −J_c,p⁻¹ J_c,a θ̇_a,
// and the ankle pivot (foot joint origin on the tarsus, the paper's end effector) moves with
//     ṙ = (J_ee,a − J_ee,p J_c,p⁻¹ J_c,a) θ̇_a = J̄ θ̇_a          (paper eq. activeJacobian).
// Frame: pelvis. J̄'s foot column is zero (the ankle pivot is on the tarsus).
#include <Eigen/Core>

#include "algorithms/cassie/achilles_loop.hpp"
#include "algorithms/cassie/leg_kinematics.hpp"

namespace cassie {

enum class ConstrainedJacobianStatus : int {
  kOk = 0,
  kSingularPassive,  // |J_c,p| below the threshold: the tarsus is not determined by the loop
  kDegenerateLoop,   // achilles distance ≈ 0
};

struct ConstrainedJacobianConfig {
  double min_abs_passive_gain_m_per_rad = 1e-4;  // |J_c,p| threshold (nominal ≈ 0.05 m/rad)
};

using ActiveJacobian = Eigen::Matrix<double, 3, kNumActive>;
using ActiveRow = Eigen::Matrix<double, 1, kNumActive>;

struct ConstrainedLegJacobian {
  ActiveJacobian J_bar_P;          // [m/rad], ankle pivot velocity in pelvis frame per θ̇_a
  ActiveRow passive_per_active;    // θ̇_tarsus = passive_per_active θ̇_a  (= −J_c,p⁻¹ J_c,a)
  ActiveRow J_c_a;                 // constraint Jacobian, active columns [m/rad]
  double J_c_p;                    // constraint Jacobian, tarsus column [m/rad]
  double gamma_m;                  // Γ_f at this configuration
  Eigen::Vector3d p_ankle_P_m;     // ankle pivot, pelvis frame
};

// Active coordinates (kActiveJoints order) of a leg vector, and back.
ActiveVector active_from_leg(const LegVector& v);
LegVector leg_from_active(const ActiveVector& a, double passive);

// J̄ and the passive-velocity map at the configuration whose poses are given. On a failure status
// J̄ and passive_per_active are zero.
ConstrainedJacobianStatus constrained_ankle_jacobian(const LegGeometry& geometry, const LegPoses& poses,
                                                     const ConstrainedJacobianConfig& config,
                                                     ConstrainedLegJacobian* out);

}  // namespace cassie
