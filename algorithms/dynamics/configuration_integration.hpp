#pragma once
// q ⊕ v·dt on the configuration manifold of a RigidBodyModel: 1-DOF joints add v·dt; the free root
// moves its origin by v_WB_W·dt (world linear velocity) and its orientation by the body-frame
// rotation vector ω_B·dt, quat ← quat ⊗ exp(ω_B dt / 2) (exact for constant ω_B). This is the
// exponential map that matches the velocity convention of rigid_body_model.hpp, so
// d/dt q(t) at t = 0 along q ⊕ v t is the velocity v. Used for finite differences and integration.
#include <Eigen/Core>
#include <cmath>

#include "algorithms/dynamics/rigid_body_model.hpp"
#include "algorithms/dynamics/scalar_value.hpp"

namespace dynamics {

template <typename S, int B, int Nq, int Nv>
Eigen::Matrix<S, Nq, 1> integrate_configuration(const RigidBodyModel<B, Nq, Nv>& model,
                                                const Eigen::Matrix<S, Nq, 1>& q,
                                                const Eigen::Matrix<S, Nv, 1>& v, const S& dt) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  Eigen::Matrix<S, Nq, 1> out = q;
  for (int i = 0; i < B && i < model.num_bodies; ++i) {
    const Body& body = model.bodies[i];
    const int iq = body.q_index;
    const int iv = body.v_index;
    if (body.joint == JointType::kRevolute || body.joint == JointType::kPrismatic) {
      out(iq) = q(iq) + v(iv) * dt;
    } else if (body.joint == JointType::kFree) {
      for (int k = 0; k < 3; ++k) out(iq + k) = q(iq + k) + v(iv + k) * dt;
      const S wx = v(iv + 3) * dt, wy = v(iv + 4) * dt, wz = v(iv + 5) * dt;
      const S angle2 = wx * wx + wy * wy + wz * wz;
      // exp of the half rotation vector; the series branch avoids 0/0 at zero rotation.
      S c, s_over_angle;
      if (value_of(angle2) < 1e-16) {
        c = S(1) - angle2 / S(8);
        s_over_angle = S(0.5) - angle2 / S(48);
      } else {
        const S angle = sqrt(angle2);
        c = cos(angle / S(2));
        s_over_angle = sin(angle / S(2)) / angle;
      }
      const S dw = c, dx = wx * s_over_angle, dy = wy * s_over_angle, dz = wz * s_over_angle;
      const S w = q(iq + 3), x = q(iq + 4), y = q(iq + 5), z = q(iq + 6);
      out(iq + 3) = w * dw - x * dx - y * dy - z * dz;
      out(iq + 4) = w * dx + x * dw + y * dz - z * dy;
      out(iq + 5) = w * dy - x * dz + y * dw + z * dx;
      out(iq + 6) = w * dz + x * dy - y * dx + z * dw;
    }
  }
  return out;
}

}  // namespace dynamics
