#pragma once
// Tiny constexpr 3-D algebra for the Cassie parameter table: vectors, unit quaternions (w x y z),
// rotation matrices and symmetric inertia tensors. Only + − × /, so every derived number of the
// table (mirrored right leg, loop anchors, lumped inertias) is a compile-time constant. The
// run-time kinematics converts these to Eigen fixed-size types (see to_eigen.hpp).

namespace cassie {

struct Vec3 {
  double x, y, z;
};

// Unit quaternion (w, x, y, z), Hamilton convention like MuJoCo: v_parent = q ⊗ v_child ⊗ q*.
struct Quat {
  double w, x, y, z;
};

// Row-major 3x3 matrix.
struct Mat3 {
  double m[3][3];
};

// Symmetric inertia tensor about a point in some axes [kg m^2]; MuJoCo `fullinertia` order.
struct SymInertia {
  double xx, yy, zz, xy, xz, yz;
};

constexpr Vec3 operator+(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
constexpr Vec3 operator-(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Vec3 operator*(double s, const Vec3& a) { return {s * a.x, s * a.y, s * a.z}; }
constexpr double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

constexpr Quat quat_identity() { return {1.0, 0.0, 0.0, 0.0}; }

constexpr Quat operator*(const Quat& a, const Quat& b) {
  return {a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
          a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
          a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w};
}

constexpr Quat conjugate(const Quat& q) { return {q.w, -q.x, -q.y, -q.z}; }

// Rotation matrix of a unit quaternion.
constexpr Mat3 to_matrix(const Quat& q) {
  return {{{1 - 2 * (q.y * q.y + q.z * q.z), 2 * (q.x * q.y - q.w * q.z), 2 * (q.x * q.z + q.w * q.y)},
           {2 * (q.x * q.y + q.w * q.z), 1 - 2 * (q.x * q.x + q.z * q.z), 2 * (q.y * q.z - q.w * q.x)},
           {2 * (q.x * q.z - q.w * q.y), 2 * (q.y * q.z + q.w * q.x), 1 - 2 * (q.x * q.x + q.y * q.y)}}};
}

constexpr Vec3 operator*(const Mat3& r, const Vec3& v) {
  return {r.m[0][0] * v.x + r.m[0][1] * v.y + r.m[0][2] * v.z,
          r.m[1][0] * v.x + r.m[1][1] * v.y + r.m[1][2] * v.z,
          r.m[2][0] * v.x + r.m[2][1] * v.y + r.m[2][2] * v.z};
}

constexpr Mat3 operator*(const Mat3& a, const Mat3& b) {
  Mat3 c{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double s = 0.0;
      for (int k = 0; k < 3; ++k) s += a.m[i][k] * b.m[k][j];
      c.m[i][j] = s;
    }
  }
  return c;
}

constexpr Mat3 transpose(const Mat3& a) {
  Mat3 t{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) t.m[i][j] = a.m[j][i];
  }
  return t;
}

constexpr Vec3 rotate(const Quat& q, const Vec3& v) { return to_matrix(q) * v; }

// Quaternion of a rotation by `angle_rad` about the local z axis. cos/sin are supplied by the
// caller as numbers (constexpr code has no trigonometry); see rot_z_quat_from_angle below.
constexpr Quat rot_z_quat(double cos_half, double sin_half) { return {cos_half, 0.0, 0.0, sin_half}; }

// Taylor-series sine/cosine for |x| <= pi (error < 1e-16 with 30 terms), so that joint rotations
// at fixed configurations (initial pose, qpos0) can be evaluated at compile time.
constexpr double ct_sin(double x) {
  double term = x;
  double sum = x;
  for (int n = 1; n < 30; ++n) {
    term *= -x * x / ((2.0 * n) * (2.0 * n + 1.0));
    sum += term;
  }
  return sum;
}
constexpr double ct_cos(double x) {
  double term = 1.0;
  double sum = 1.0;
  for (int n = 1; n < 30; ++n) {
    term *= -x * x / ((2.0 * n - 1.0) * (2.0 * n));
    sum += term;
  }
  return sum;
}
constexpr Quat rot_z_quat_from_angle(double angle_rad) {
  return rot_z_quat(ct_cos(0.5 * angle_rad), ct_sin(0.5 * angle_rad));
}

constexpr Mat3 to_matrix(const SymInertia& i) {
  return {{{i.xx, i.xy, i.xz}, {i.xy, i.yy, i.yz}, {i.xz, i.yz, i.zz}}};
}
constexpr SymInertia to_sym(const Mat3& m) {
  return {m.m[0][0], m.m[1][1], m.m[2][2], 0.5 * (m.m[0][1] + m.m[1][0]),
          0.5 * (m.m[0][2] + m.m[2][0]), 0.5 * (m.m[1][2] + m.m[2][1])};
}

// R I Rᵀ: inertia given in child axes expressed in parent axes (R = R_parent_child).
constexpr SymInertia rotate_inertia(const Mat3& r, const SymInertia& i) {
  return to_sym(r * to_matrix(i) * transpose(r));
}

// Steiner term m (|c|² 1 − c cᵀ) for a point mass m at offset c.
constexpr SymInertia point_mass_inertia(double mass, const Vec3& c) {
  return {mass * (c.y * c.y + c.z * c.z), mass * (c.x * c.x + c.z * c.z),
          mass * (c.x * c.x + c.y * c.y), -mass * c.x * c.y, -mass * c.x * c.z, -mass * c.y * c.z};
}

constexpr SymInertia operator+(const SymInertia& a, const SymInertia& b) {
  return {a.xx + b.xx, a.yy + b.yy, a.zz + b.zz, a.xy + b.xy, a.xz + b.xz, a.yz + b.yz};
}
constexpr SymInertia operator-(const SymInertia& a, const SymInertia& b) {
  return {a.xx - b.xx, a.yy - b.yy, a.zz - b.zz, a.xy - b.xy, a.xz - b.xz, a.yz - b.yz};
}

}  // namespace cassie
