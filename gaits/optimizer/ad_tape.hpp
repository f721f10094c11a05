#pragma once
// A block's Jacobian, and the Hessian columns of its Lagrangian term φ(z) = μᵀ f(z), by
// reverse-mode automatic differentiation on a tape (host-only; gaits/optimizer/nlp_blocks.hpp).
//
// Why: a block has fewer rows than inputs (the equations of motion: n_v + n_c rows of 3 n_v + n_c
// inputs), so reverse mode gives its Jacobian in fewer passes than forward mode; and the exact
// Hessian (`--hessian exact`) by central differences of the gradient costs 2 · n_nonlinear
// gradients per block, 2.1 s per evaluation on the simple model, against 73 ms here.
//
// Jacobian: one recording, then one reverse sweep per K output rows (value_and_jacobian).
// Hessian: evaluating f once with TapeScalar records every operation c = op(a, b) on the tape with its
// local first partials (∂c/∂a, ∂c/∂b) and second partials (∂²c/∂a², ∂²c/∂a∂b, ∂²c/∂b²) as
// numbers. Then, without evaluating f again,
//   1. one reverse sweep gives the adjoints ā = ∂φ/∂(node) (seeded ā_out = μ):
//          ā_a += ā_c ∂c/∂a;
//   2. per group of K seed directions ż_k = e_{j_k}: a forward sweep gives the tangents
//          ċ = ∂c/∂a ȧ + ∂c/∂b ḃ,
//      and a reverse sweep differentiates step 1 along ż_k (the product rule on ā_c · ∂c/∂a):
//          (ā_a)˙ += (ā_c)˙ ∂c/∂a + ā_c (∂²c/∂a² ȧ + ∂²c/∂a∂b ḃ),
//      (and the same for b), which leaves (H ż_k)_j = (ā_j)˙ at the input z_j: K exact Hessian
//      columns, no step size, no truncation error.
// The sweeps are plain loops over arrays (K doubles per node, vectorised), so a block's Hessian
// costs one recording plus ⌈n_nonlinear / K⌉ pairs of sweeps.
//
// Node 0 of the tape is the constant: TapeScalar built from a double points at it, its tangents
// are zero and whatever adjoint it collects is ignored, so the sweeps need no branches for
// constant operands (a unary operation has b = 0, ∂c/∂b = 0). The tape is a process-wide buffer,
// reused between recordings (not thread-safe: the optimizer evaluates blocks sequentially), stored
// as two arrays (first-order records, curvature) so that the Jacobian sweeps read only the first.
// Operations on constants, by an exact 0 or 1 (joint axes, zero offsets, the first term of a sum)
// are folded instead of recorded: that halved the tapes (the simple model's double-support
// dynamics 9421 → 5054 nodes, its impact 8904 → 2896).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace gaits::opt {

// First-order record of c = op(a, b): what every sweep reads (24 bytes a node, so the Jacobian
// sweeps stream half the memory they would with the curvature beside it).
struct TapeNode {
  int a, b;               // argument nodes (0: the constant)
  double pa, pb;          // ∂c/∂a, ∂c/∂b
};
// Second-order record of the same operation: only the Hessian sweeps read it.
struct TapeCurvature {
  double paa, pab, pbb;   // ∂²c/∂a², ∂²c/∂a∂b, ∂²c/∂b²
};
struct Tape {
  std::vector<TapeNode> node;
  std::vector<TapeCurvature> curvature;  // same length as node
};

inline Tape& ad_tape() {
  static Tape tape;
  return tape;
}

// Constant folding (see the top of the file): an operation on constants only, by an exact 0 or 1,
// or adding an exact 0 returns a constant or its operand instead of recording a node.
class TapeScalar {
 public:
  TapeScalar() : TapeScalar(0.0) {}
  TapeScalar(double c) : v_(c), node_(0) {}  // NOLINT: implicit, constants mix with variables
  double value() const { return v_; }
  int node() const { return node_; }
  bool is_constant() const { return node_ == 0; }

  // A new independent input on the tape, value v.
  static TapeScalar input(double v) {
    TapeScalar x(v);
    x.node_ = push({0, 0, 0.0, 0.0}, {0.0, 0.0, 0.0});
    return x;
  }
  // c = g(a), value c_v, g'(a) = d1, g''(a) = d2.
  static TapeScalar unary(double c_v, const TapeScalar& a, double d1, double d2) {
    TapeScalar c(c_v);
    if (a.node_ != 0) c.node_ = push({a.node_, 0, d1, 0.0}, {d2, 0.0, 0.0});
    return c;
  }
  // c = op(a, b), value c_v, with its first and second partials.
  static TapeScalar binary(double c_v, const TapeScalar& a, const TapeScalar& b, double pa, double pb, double paa,
                           double pab, double pbb) {
    TapeScalar c(c_v);
    if (a.node_ != 0 || b.node_ != 0) c.node_ = push({a.node_, b.node_, pa, pb}, {paa, pab, pbb});
    return c;
  }

  TapeScalar& operator+=(const TapeScalar& o) { return *this = *this + o; }
  TapeScalar& operator-=(const TapeScalar& o) { return *this = *this - o; }
  TapeScalar& operator*=(const TapeScalar& o) { return *this = *this * o; }
  TapeScalar& operator/=(const TapeScalar& o) { return *this = *this / o; }

  friend TapeScalar operator+(const TapeScalar& a, const TapeScalar& b) {
    if (a.is_constant()) return a.v_ + b;
    if (b.is_constant()) return a + b.v_;
    return binary(a.v_ + b.v_, a, b, 1.0, 1.0, 0.0, 0.0, 0.0);
  }
  friend TapeScalar operator-(const TapeScalar& a, const TapeScalar& b) {
    if (a.is_constant()) return a.v_ - b;
    if (b.is_constant()) return a - b.v_;
    return binary(a.v_ - b.v_, a, b, 1.0, -1.0, 0.0, 0.0, 0.0);
  }
  friend TapeScalar operator-(const TapeScalar& a) { return unary(-a.v_, a, -1.0, 0.0); }
  friend TapeScalar operator+(const TapeScalar& a) { return a; }
  friend TapeScalar operator*(const TapeScalar& a, const TapeScalar& b) {
    if (a.is_constant()) return a.v_ * b;
    if (b.is_constant()) return a * b.v_;
    return binary(a.v_ * b.v_, a, b, b.v_, a.v_, 0.0, 1.0, 0.0);
  }
  // a/b: ∂/∂a = 1/b, ∂/∂b = −a/b², ∂²/∂a∂b = −1/b², ∂²/∂b² = 2a/b³.
  friend TapeScalar operator/(const TapeScalar& a, const TapeScalar& b) {
    if (a.is_constant()) return a.v_ / b;
    if (b.is_constant()) return a / b.v_;
    const double ib = 1.0 / b.v_, ib2 = ib * ib;
    return binary(a.v_ * ib, a, b, ib, -a.v_ * ib2, 0.0, -ib2, 2.0 * a.v_ * ib2 * ib);
  }
  friend TapeScalar operator+(const TapeScalar& a, double b) { return b == 0.0 ? a : unary(a.v_ + b, a, 1.0, 0.0); }
  friend TapeScalar operator+(double a, const TapeScalar& b) { return a == 0.0 ? b : unary(a + b.v_, b, 1.0, 0.0); }
  friend TapeScalar operator-(const TapeScalar& a, double b) { return b == 0.0 ? a : unary(a.v_ - b, a, 1.0, 0.0); }
  friend TapeScalar operator-(double a, const TapeScalar& b) { return unary(a - b.v_, b, -1.0, 0.0); }
  // a · 0 keeps its value (NaN · 0 is NaN) but no node.
  friend TapeScalar operator*(const TapeScalar& a, double b) {
    if (b == 0.0) return TapeScalar(a.v_ * b);
    return b == 1.0 ? a : unary(a.v_ * b, a, b, 0.0);
  }
  friend TapeScalar operator*(double a, const TapeScalar& b) { return b * a; }
  friend TapeScalar operator/(const TapeScalar& a, double b) { return b == 1.0 ? a : unary(a.v_ / b, a, 1.0 / b, 0.0); }
  friend TapeScalar operator/(double a, const TapeScalar& b) {
    const double ib = 1.0 / b.v_;
    return unary(a * ib, b, -a * ib * ib, 2.0 * a * ib * ib * ib);
  }

  // Comparisons on values: branches see the point of evaluation.
  friend bool operator<(const TapeScalar& a, const TapeScalar& b) { return a.v_ < b.v_; }
  friend bool operator>(const TapeScalar& a, const TapeScalar& b) { return a.v_ > b.v_; }
  friend bool operator<=(const TapeScalar& a, const TapeScalar& b) { return a.v_ <= b.v_; }
  friend bool operator>=(const TapeScalar& a, const TapeScalar& b) { return a.v_ >= b.v_; }
  friend bool operator==(const TapeScalar& a, const TapeScalar& b) { return a.v_ == b.v_; }
  friend bool operator!=(const TapeScalar& a, const TapeScalar& b) { return a.v_ != b.v_; }

 private:
  static int push(const TapeNode& n, const TapeCurvature& c) {
    Tape& tape = ad_tape();
    tape.node.push_back(n);
    tape.curvature.push_back(c);
    return static_cast<int>(tape.node.size()) - 1;
  }
  double v_;
  int node_;
};

// --- Functions: c = g(a) with g'(a), g''(a) ------------------------------------------------------
inline TapeScalar sqrt(const TapeScalar& a) {
  const double s = std::sqrt(a.value());
  return TapeScalar::unary(s, a, 0.5 / s, -0.25 / (s * s * s));
}
inline TapeScalar sin(const TapeScalar& a) {
  const double s = std::sin(a.value());
  return TapeScalar::unary(s, a, std::cos(a.value()), -s);
}
inline TapeScalar cos(const TapeScalar& a) {
  const double c = std::cos(a.value());
  return TapeScalar::unary(c, a, -std::sin(a.value()), -c);
}
inline TapeScalar exp(const TapeScalar& a) {
  const double e = std::exp(a.value());
  return TapeScalar::unary(e, a, e, e);
}
inline TapeScalar log(const TapeScalar& a) {
  const double x = a.value();
  return TapeScalar::unary(std::log(x), a, 1.0 / x, -1.0 / (x * x));
}
// asin' = (1 − a²)^(−1/2), asin'' = a (1 − a²)^(−3/2); acos the negatives.
inline TapeScalar asin(const TapeScalar& a) {
  const double x = a.value(), r = 1.0 / std::sqrt(1.0 - x * x);
  return TapeScalar::unary(std::asin(x), a, r, x * r * r * r);
}
inline TapeScalar acos(const TapeScalar& a) {
  const double x = a.value(), r = 1.0 / std::sqrt(1.0 - x * x);
  return TapeScalar::unary(std::acos(x), a, -r, -x * r * r * r);
}
inline TapeScalar abs(const TapeScalar& a) {
  return TapeScalar::unary(std::fabs(a.value()), a, a.value() < 0.0 ? -1.0 : 1.0, 0.0);
}
// atan2(y, x), r² = x² + y²: ∂/∂y = x / r², ∂/∂x = −y / r²; ∂²/∂y² = −2xy / r⁴,
// ∂²/∂y∂x = (y² − x²) / r⁴, ∂²/∂x² = 2xy / r⁴.
inline TapeScalar atan2(const TapeScalar& y, const TapeScalar& x) {
  const double yv = y.value(), xv = x.value(), ir2 = 1.0 / (xv * xv + yv * yv), ir4 = ir2 * ir2;
  return TapeScalar::binary(std::atan2(yv, xv), y, x, xv * ir2, -yv * ir2, -2.0 * xv * yv * ir4,
                            (yv * yv - xv * xv) * ir4, 2.0 * xv * yv * ir4);
}

// Records f(z) on the (cleared) tape for a functor F with `static constexpr int kN, kM` and
// `template <class S> void operator()(const S* z, S* f) const`: the inputs are nodes 1 … kN, ft the
// outputs.
template <class F>
void record_tape(const F& f, const double* z, TapeScalar* ft) {
  Tape& tape = ad_tape();
  tape.node.clear();
  tape.curvature.clear();
  tape.node.push_back({0, 0, 0.0, 0.0});  // node 0: the constant
  tape.curvature.push_back({0.0, 0.0, 0.0});
  TapeScalar zt[F::kN];
  for (int i = 0; i < F::kN; ++i) zt[i] = TapeScalar::input(z[i]);
  f(zt, ft);
}

// Scratch of at least n doubles, all zero. Every sweep that accumulates into it zeroes each entry
// once it has used it, so it is all zero again on return and never needs a separate clearing pass
// (which cost as much as a sweep).
inline double* zeroed_scratch(std::vector<double>& v, size_t n) {
  if (v.size() < n) v.resize(n, 0.0);
  return v.data();
}

// f(z) into fz and its dense Jacobian into J (kM × kN, row-major): one recording, then ⌈kM / K⌉
// reverse sweeps, each carrying the adjoints of K output rows at once (ā_a += ā_c ∂c/∂a per row).
// Reverse rather than forward: a block's rows are fewer than its inputs (the equations of motion:
// n_v + n_c rows of 3 n_v + n_c inputs).
template <int K, class F>
void value_and_jacobian(const F& f, const double* z, double* fz, double* J) {
  constexpr int kN = F::kN, kM = F::kM;
  TapeScalar ft[kM];
  record_tape(f, z, ft);
  const TapeNode* tape = ad_tape().node.data();
  const size_t T = ad_tape().node.size();
  for (int r = 0; r < kM; ++r) fz[r] = ft[r].value();
  static std::vector<double> bar_storage;
  double* bar = zeroed_scratch(bar_storage, T * K);
  for (int r0 = 0; r0 < kM; r0 += K) {
    const int count = std::min(K, kM - r0);
    for (int c = 0; c < count; ++c) bar[static_cast<size_t>(ft[r0 + c].node()) * K + static_cast<size_t>(c)] += 1.0;
    for (size_t i = T; i-- > static_cast<size_t>(kN) + 1;) {
      const TapeNode& n = tape[i];
      double* bi = &bar[i * K];
      double* ba = &bar[static_cast<size_t>(n.a) * K];
      double* bb = &bar[static_cast<size_t>(n.b) * K];
      for (int k = 0; k < K; ++k) {
        const double w = bi[k];
        bi[k] = 0.0;
        ba[k] += w * n.pa;
        bb[k] += w * n.pb;
      }
    }
    for (int c = 0; c < count; ++c) {
      for (int a = 0; a < kN; ++a) J[(r0 + c) * kN + a] = bar[static_cast<size_t>(1 + a) * K + static_cast<size_t>(c)];
    }
    std::fill(bar, bar + static_cast<size_t>(kN + 1) * K, 0.0);  // the inputs and the constant
  }
}

// Columns 0 … n_columns − 1 of H = ∇²(μᵀ f)(z), written to H[a · ld + j] for every input a
// (0 … kN − 1): one recording of f, then K columns per pair of sweeps.
template <int K, class F>
void hessian_columns(const F& f, const double* z, const double* mu, int n_columns, double* H, int ld) {
  constexpr int kN = F::kN, kM = F::kM;
  TapeScalar ft[kM];
  record_tape(f, z, ft);
  const TapeNode* tape = ad_tape().node.data();
  const TapeCurvature* curv = ad_tape().curvature.data();
  const size_t T = ad_tape().node.size();

  // 1. Adjoints ā (the gradient of φ with respect to every node), read by every group below.
  static std::vector<double> bar_storage;
  if (bar_storage.size() < T) bar_storage.resize(T);
  double* bar = bar_storage.data();
  std::fill(bar, bar + T, 0.0);
  for (int r = 0; r < kM; ++r) bar[static_cast<size_t>(ft[r].node())] += mu[r];
  bar[0] = 0.0;
  for (size_t i = T; i-- > static_cast<size_t>(kN) + 1;) {
    const TapeNode& n = tape[i];
    bar[static_cast<size_t>(n.a)] += bar[i] * n.pa;
    bar[static_cast<size_t>(n.b)] += bar[i] * n.pb;
  }

  // 2. Per group of K columns: tangents forward (every non-input node is written before it is read,
  // so only the constant and the inputs are set), their adjoints backward (accumulated, zeroed as
  // used).
  static std::vector<double> dot_storage, bar_dot_storage;
  if (dot_storage.size() < T * K) dot_storage.resize(T * K);
  double* dot = dot_storage.data();
  double* bar_dot = zeroed_scratch(bar_dot_storage, T * K);
  for (int j0 = 0; j0 < n_columns; j0 += K) {
    const int count = std::min(K, n_columns - j0);
    std::fill(dot, dot + static_cast<size_t>(kN + 1) * K, 0.0);
    for (int c = 0; c < count; ++c) dot[static_cast<size_t>(1 + j0 + c) * K + static_cast<size_t>(c)] = 1.0;
    for (size_t i = static_cast<size_t>(kN) + 1; i < T; ++i) {
      const TapeNode& n = tape[i];
      const double* da = &dot[static_cast<size_t>(n.a) * K];
      const double* db = &dot[static_cast<size_t>(n.b) * K];
      double* di = &dot[i * K];
      for (int k = 0; k < K; ++k) di[k] = n.pa * da[k] + n.pb * db[k];
    }
    for (size_t i = T; i-- > static_cast<size_t>(kN) + 1;) {
      const TapeNode& n = tape[i];
      const TapeCurvature& h = curv[i];
      const double w = bar[i];
      double* bi = &bar_dot[i * K];
      const double* da = &dot[static_cast<size_t>(n.a) * K];
      const double* db = &dot[static_cast<size_t>(n.b) * K];
      double* ba = &bar_dot[static_cast<size_t>(n.a) * K];
      double* bb = &bar_dot[static_cast<size_t>(n.b) * K];
      for (int k = 0; k < K; ++k) {
        const double b_i = bi[k];
        bi[k] = 0.0;
        ba[k] += b_i * n.pa + w * (h.paa * da[k] + h.pab * db[k]);
        bb[k] += b_i * n.pb + w * (h.pab * da[k] + h.pbb * db[k]);
      }
    }
    for (int a = 0; a < kN; ++a) {
      for (int c = 0; c < count; ++c) H[a * ld + j0 + c] = bar_dot[static_cast<size_t>(1 + a) * K + static_cast<size_t>(c)];
    }
    std::fill(bar_dot, bar_dot + static_cast<size_t>(kN + 1) * K, 0.0);
  }
}

}  // namespace gaits::opt

namespace Eigen {

template <>
struct NumTraits<gaits::opt::TapeScalar> : NumTraits<double> {
  using Real = gaits::opt::TapeScalar;
  using NonInteger = gaits::opt::TapeScalar;
  using Nested = gaits::opt::TapeScalar;
  using Literal = gaits::opt::TapeScalar;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 4, MulCost = 8 };
};

template <typename BinaryOp>
struct ScalarBinaryOpTraits<gaits::opt::TapeScalar, double, BinaryOp> {
  using ReturnType = gaits::opt::TapeScalar;
};
template <typename BinaryOp>
struct ScalarBinaryOpTraits<double, gaits::opt::TapeScalar, BinaryOp> {
  using ReturnType = gaits::opt::TapeScalar;
};

}  // namespace Eigen
