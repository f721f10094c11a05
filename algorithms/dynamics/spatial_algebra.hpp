#pragma once
// Spatial (6D) vector algebra for rigid-body dynamics, templated on the scalar type so the same
// code runs in double and in Eigen's AutoDiffScalar (unsupported/Eigen/AutoDiff) with fixed-size
// derivative vectors. Everything is fixed-size; nothing allocates.
//
// Conventions (Featherstone, "Rigid Body Dynamics Algorithms", 2008, ch. 2), all vectors expressed
// in the coordinates of one body frame B:
//   motion vector  m = [ω; v]   ω angular velocity, v velocity of the point at B's origin;
//   force vector   f = [n; f]   n moment about B's origin, f force;
//   both angular part first (rows 0..2), linear part second (rows 3..5).
// A `Pose` (R_PC, p_PC) places a child frame C in a parent frame P: R_PC takes C coordinates to P
// coordinates and p_PC is C's origin in P coordinates. It defines the motion transform
// X_CP (parent coordinates → child coordinates) and the force transform X_CPᵀ (child → parent).
// Rigid-body inertia is kept in the compact form (mass m, first moment h = m c, rotational
// inertia Ī about the frame origin), which is 10 numbers instead of 36 and never divides by m, so
// massless bodies are fine.
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()
#include <cmath>

namespace dynamics {

template <typename S>
using Vector3 = Eigen::Matrix<S, 3, 1>;
template <typename S>
using Matrix3 = Eigen::Matrix<S, 3, 3>;
template <typename S>
using SpatialVector = Eigen::Matrix<S, 6, 1>;

// Skew-symmetric cross-product matrix: skew(a) b = a × b.
template <typename S>
Matrix3<S> skew(const Vector3<S>& a) {
  Matrix3<S> m;
  m(0, 0) = S(0);
  m(0, 1) = -a(2);
  m(0, 2) = a(1);
  m(1, 0) = a(2);
  m(1, 1) = S(0);
  m(1, 2) = -a(0);
  m(2, 0) = -a(1);
  m(2, 1) = a(0);
  m(2, 2) = S(0);
  return m;
}

// Rotation by `angle_rad` about the unit axis `axis` (Rodrigues): R = 1 + sinθ [a]× + (1 − cosθ)[a]×².
// The axis is a model constant (double); the angle is the (possibly differentiated) joint value.
template <typename S>
Matrix3<S> rotation_about_axis(const Eigen::Vector3d& axis, const S& angle_rad) {
  using std::cos;
  using std::sin;
  const S s = sin(angle_rad);
  const S one_minus_c = S(1) - cos(angle_rad);
  const Eigen::Matrix3d k = skew<double>(axis);
  const Eigen::Matrix3d k2 = k * k;
  Matrix3<S> r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      r(i, j) = s * k(i, j) + one_minus_c * k2(i, j);
    }
    r(i, i) += S(1);
  }
  return r;
}

// Rotation matrix of the quaternion (w, x, y, z), normalised first (as MuJoCo does with qpos).
// Precondition: the quaternion is not near zero (the caller checks; see tree_kinematics.hpp).
template <typename S>
Matrix3<S> rotation_from_quaternion(const S& w_in, const S& x_in, const S& y_in, const S& z_in) {
  using std::sqrt;
  const S norm = sqrt(w_in * w_in + x_in * x_in + y_in * y_in + z_in * z_in);
  const S w = w_in / norm, x = x_in / norm, y = y_in / norm, z = z_in / norm;
  Matrix3<S> r;
  r(0, 0) = S(1) - S(2) * (y * y + z * z);
  r(0, 1) = S(2) * (x * y - w * z);
  r(0, 2) = S(2) * (x * z + w * y);
  r(1, 0) = S(2) * (x * y + w * z);
  r(1, 1) = S(1) - S(2) * (x * x + z * z);
  r(1, 2) = S(2) * (y * z - w * x);
  r(2, 0) = S(2) * (x * z - w * y);
  r(2, 1) = S(2) * (y * z + w * x);
  r(2, 2) = S(1) - S(2) * (x * x + y * y);
  return r;
}

// Placement of a child frame C in a parent frame P (see the file comment).
template <typename S>
struct Pose {
  Matrix3<S> R_PC = Matrix3<S>::Identity();
  Vector3<S> p_PC = Vector3<S>::Zero();
};

// X_CP m: a motion vector given in P coordinates, re-expressed in C coordinates.
// ω_C = Rᵀ ω, v_C = Rᵀ (v + ω × p)  (velocity of the point at C's origin).
template <typename S>
SpatialVector<S> motion_to_child(const Pose<S>& X, const SpatialVector<S>& m_P) {
  const Vector3<S> w = m_P.template head<3>();
  const Vector3<S> v = m_P.template tail<3>() + w.cross(X.p_PC);
  SpatialVector<S> m_C;
  m_C.template head<3>() = X.R_PC.transpose() * w;
  m_C.template tail<3>() = X.R_PC.transpose() * v;
  return m_C;
}

// X_CPᵀ f: a force vector given in C coordinates (moment about C's origin), re-expressed in P
// coordinates (moment about P's origin): f_P = R f, n_P = R n + p × (R f).
template <typename S>
SpatialVector<S> force_to_parent(const Pose<S>& X, const SpatialVector<S>& f_C) {
  const Vector3<S> f = X.R_PC * f_C.template tail<3>();
  SpatialVector<S> f_P;
  f_P.template head<3>() = X.R_PC * f_C.template head<3>() + X.p_PC.cross(f);
  f_P.template tail<3>() = f;
  return f_P;
}

// Spatial cross product for motion vectors, v ×m m = [ω × m_ω; ω × m_v + v × m_ω].
template <typename S>
SpatialVector<S> cross_motion(const SpatialVector<S>& v, const SpatialVector<S>& m) {
  const Vector3<S> w = v.template head<3>();
  const Vector3<S> lin = v.template tail<3>();
  const Vector3<S> mw = m.template head<3>();
  const Vector3<S> mv = m.template tail<3>();
  SpatialVector<S> out;
  out.template head<3>() = w.cross(mw);
  out.template tail<3>() = w.cross(mv) + lin.cross(mw);
  return out;
}

// Spatial cross product for force vectors, v ×f f = [ω × n + v × f; ω × f] (= −(v ×m)ᵀ f).
template <typename S>
SpatialVector<S> cross_force(const SpatialVector<S>& v, const SpatialVector<S>& f) {
  const Vector3<S> w = v.template head<3>();
  const Vector3<S> lin = v.template tail<3>();
  const Vector3<S> n = f.template head<3>();
  const Vector3<S> ff = f.template tail<3>();
  SpatialVector<S> out;
  out.template head<3>() = w.cross(n) + lin.cross(ff);
  out.template tail<3>() = w.cross(ff);
  return out;
}

// Rigid-body inertia about a frame's origin, in that frame's coordinates:
//   mass_kg, h = m c (first moment, c the COM), I_O = I_com + m (|c|² 1 − c cᵀ) (about the origin).
template <typename S>
struct SpatialInertia {
  S mass_kg = S(0);
  Vector3<S> h = Vector3<S>::Zero();
  Matrix3<S> I_O = Matrix3<S>::Zero();
};

// Builds the compact inertia from mass, COM (body frame) and rotational inertia about the COM.
inline SpatialInertia<double> spatial_inertia_from_com(double mass_kg, const Eigen::Vector3d& com_m,
                                                       const Eigen::Matrix3d& I_com) {
  SpatialInertia<double> out;
  out.mass_kg = mass_kg;
  out.h = mass_kg * com_m;
  out.I_O = I_com + mass_kg * (com_m.squaredNorm() * Eigen::Matrix3d::Identity() -
                               com_m * com_m.transpose());
  return out;
}

// f = I m for a motion m = [ω; v]:  n = I_O ω + h × v,  f = m v − h × ω.
template <typename S, typename T>
SpatialVector<S> apply_inertia(const SpatialInertia<T>& I, const SpatialVector<S>& m) {
  const Vector3<S> w = m.template head<3>();
  const Vector3<S> v = m.template tail<3>();
  const Vector3<S> h = I.h.template cast<S>();
  SpatialVector<S> f;
  f.template head<3>() = I.I_O.template cast<S>() * w + h.cross(v);
  f.template tail<3>() = S(I.mass_kg) * v - h.cross(w);
  return f;
}

// X_CPᵀ I_C X_CP: the inertia given about C's origin in C coordinates, re-expressed about P's
// origin in P coordinates. With a = R h:  m' = m,  h' = a + m p,
//   I_O' = R I_O Rᵀ + m (|p|² 1 − p pᵀ) + 2 (p·a) 1 − p aᵀ − a pᵀ,
// which is the parallel-axis theorem written without dividing by m.
template <typename S>
SpatialInertia<S> inertia_to_parent(const Pose<S>& X, const SpatialInertia<S>& I_C) {
  const Vector3<S> a = X.R_PC * I_C.h;
  const Vector3<S>& p = X.p_PC;
  SpatialInertia<S> out;
  out.mass_kg = I_C.mass_kg;
  out.h = a + I_C.mass_kg * p;
  out.I_O = X.R_PC * I_C.I_O * X.R_PC.transpose();
  const S pp = p.squaredNorm();
  const S pa = p.dot(a);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      out.I_O(i, j) -= I_C.mass_kg * p(i) * p(j) + p(i) * a(j) + a(i) * p(j);
    }
    out.I_O(i, i) += I_C.mass_kg * pp + S(2) * pa;
  }
  return out;
}

template <typename S>
void add_inertia(SpatialInertia<S>& accumulator, const SpatialInertia<S>& other) {
  accumulator.mass_kg += other.mass_kg;
  accumulator.h += other.h;
  accumulator.I_O += other.I_O;
}

template <typename S, typename T>
SpatialInertia<S> cast_inertia(const SpatialInertia<T>& in) {
  SpatialInertia<S> out;
  out.mass_kg = S(in.mass_kg);
  out.h = in.h.template cast<S>();
  out.I_O = in.I_O.template cast<S>();
  return out;
}

}  // namespace dynamics
