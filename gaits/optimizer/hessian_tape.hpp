#pragma once
// Hessian columns of a block's Lagrangian term φ(z) = μᵀ f(z) by reverse-over-forward automatic
// differentiation on a tape (host-only; the optimizer's exact Hessian, gaits/optimizer/nlp_blocks.hpp).
//
// Why: with an exact Hessian IPOPT solves the simple model in far fewer iterations than with
// L-BFGS, but the Hessian by central differences of the forward-mode gradient costs 2 · n_nonlinear
// gradients of ⌈n / 24⌉ 24-wide AD passes each per block: 2.1 s per evaluation on the simple model,
// 90 iterations and 200 s in all. Forward mode pays O(n) per gradient, reverse mode O(1); with this
// tape the same solve takes 34 iterations and 9.2 s (docs/gaits.md, "Table 1").
//
// How: TapeScalar<K> carries a value and K directional derivatives (tangents) along seeded input
// directions ż_1 … ż_K, and records every operation c = op(a, b) on a tape together with its local
// partials ∂c/∂a, ∂c/∂b — each partial as a value AND its own K tangents (the directional
// derivatives of the partial, e.g. ∂(a·b)/∂a = b with tangents ḃ). Sweeping the tape backwards from
// the outputs with adjoints seeded (μ_r, 0) and propagated in the same value-plus-tangents
// arithmetic,
//     ā_a += ā_c · ∂c/∂a,    (ā_a)˙_k += (ā_c)˙_k · ∂c/∂a + ā_c · (∂c/∂a)˙_k,
// gives at each input z_j the gradient ∂φ/∂z_j (the values) and (H ż_k)_j (the tangents): the
// derivative along ż_k of the reverse-mode gradient. With ż_k = e_{j_k}, one recording yields K
// exact Hessian columns; no step size, no truncation error.
//
// Constants (TapeScalar built from a double) are not recorded; an operation on constants only is
// a constant. The tape is a process-wide buffer per K, reused between recordings (not thread-safe:
// the optimizer evaluates blocks sequentially).
#include <Eigen/Core>
#include <cmath>
#include <vector>

namespace gaits::opt {

template <int K>
struct TapeNode {
  int a, b;                 // argument nodes (−1: none or constant)
  double pa, pb;            // ∂c/∂a, ∂c/∂b
  double pa_dot[K], pb_dot[K];  // their tangents
};

template <int K>
std::vector<TapeNode<K>>& hessian_tape() {
  static std::vector<TapeNode<K>> tape;
  return tape;
}

template <int K>
class TapeScalar {
 public:
  TapeScalar() : TapeScalar(0.0) {}
  TapeScalar(double c) : v_(c), node_(-1) {  // NOLINT: implicit, constants mix with variables
    for (int k = 0; k < K; ++k) dot_[k] = 0.0;
  }
  double value() const { return v_; }
  double tangent(int k) const { return dot_[k]; }
  int node() const { return node_; }

  // A new independent input on the tape, value v, tangents `dot` (the seed directions' entries).
  static TapeScalar input(double v, const double* dot) {
    TapeScalar x(v);
    for (int k = 0; k < K; ++k) x.dot_[k] = dot[k];
    x.node_ = push(-1, 0.0, nullptr, -1, 0.0, nullptr);
    return x;
  }

  // c = op(a) with ∂c/∂a = p (tangents p_dot): value c_v.
  static TapeScalar unary(double c_v, const TapeScalar& a, double p, const double* p_dot) {
    if (a.node_ < 0) return TapeScalar(c_v);
    TapeScalar c(c_v);
    for (int k = 0; k < K; ++k) c.dot_[k] = p * a.dot_[k];
    c.node_ = push(a.node_, p, p_dot, -1, 0.0, nullptr);
    return c;
  }
  // c = op(a, b) with partials pa, pb (tangents pa_dot, pb_dot; nullptr: zero).
  static TapeScalar binary(double c_v, const TapeScalar& a, double pa, const double* pa_dot, const TapeScalar& b,
                           double pb, const double* pb_dot) {
    if (a.node_ < 0 && b.node_ < 0) return TapeScalar(c_v);
    TapeScalar c(c_v);
    for (int k = 0; k < K; ++k) c.dot_[k] = pa * a.dot_[k] + pb * b.dot_[k];
    c.node_ = push(a.node_, pa, pa_dot, b.node_, pb, pb_dot);
    return c;
  }

  TapeScalar& operator+=(const TapeScalar& o) { return *this = *this + o; }
  TapeScalar& operator-=(const TapeScalar& o) { return *this = *this - o; }
  TapeScalar& operator*=(const TapeScalar& o) { return *this = *this * o; }
  TapeScalar& operator/=(const TapeScalar& o) { return *this = *this / o; }

  double v_;
  double dot_[K];
  int node_;

 private:
  static int push(int a, double pa, const double* pa_dot, int b, double pb, const double* pb_dot) {
    std::vector<TapeNode<K>>& tape = hessian_tape<K>();
    TapeNode<K> n;
    n.a = a;
    n.b = b;
    n.pa = pa;
    n.pb = pb;
    for (int k = 0; k < K; ++k) {
      n.pa_dot[k] = pa_dot != nullptr ? pa_dot[k] : 0.0;
      n.pb_dot[k] = pb_dot != nullptr ? pb_dot[k] : 0.0;
    }
    tape.push_back(n);
    return static_cast<int>(tape.size()) - 1;
  }
};

// --- Arithmetic (partials and their tangents written out per operation) ---------------------------
template <int K>
TapeScalar<K> operator+(const TapeScalar<K>& a, const TapeScalar<K>& b) {
  return TapeScalar<K>::binary(a.v_ + b.v_, a, 1.0, nullptr, b, 1.0, nullptr);
}
template <int K>
TapeScalar<K> operator-(const TapeScalar<K>& a, const TapeScalar<K>& b) {
  return TapeScalar<K>::binary(a.v_ - b.v_, a, 1.0, nullptr, b, -1.0, nullptr);
}
template <int K>
TapeScalar<K> operator-(const TapeScalar<K>& a) {
  return TapeScalar<K>::unary(-a.v_, a, -1.0, nullptr);
}
template <int K>
TapeScalar<K> operator+(const TapeScalar<K>& a) {
  return a;
}
// ∂(ab)/∂a = b (tangent ḃ), ∂(ab)/∂b = a (tangent ȧ).
template <int K>
TapeScalar<K> operator*(const TapeScalar<K>& a, const TapeScalar<K>& b) {
  return TapeScalar<K>::binary(a.v_ * b.v_, a, b.v_, b.dot_, b, a.v_, a.dot_);
}
// ∂(a/b)/∂a = 1/b (tangent −ḃ/b²), ∂(a/b)/∂b = −a/b² (tangent −ȧ/b² + 2aḃ/b³).
template <int K>
TapeScalar<K> operator/(const TapeScalar<K>& a, const TapeScalar<K>& b) {
  const double ib = 1.0 / b.v_, ib2 = ib * ib;
  double pa_dot[K], pb_dot[K];
  for (int k = 0; k < K; ++k) {
    pa_dot[k] = -b.dot_[k] * ib2;
    pb_dot[k] = -a.dot_[k] * ib2 + 2.0 * a.v_ * b.dot_[k] * ib2 * ib;
  }
  return TapeScalar<K>::binary(a.v_ * ib, a, ib, pa_dot, b, -a.v_ * ib2, pb_dot);
}
template <int K>
TapeScalar<K> operator+(const TapeScalar<K>& a, double b) { return a + TapeScalar<K>(b); }
template <int K>
TapeScalar<K> operator+(double a, const TapeScalar<K>& b) { return TapeScalar<K>(a) + b; }
template <int K>
TapeScalar<K> operator-(const TapeScalar<K>& a, double b) { return a - TapeScalar<K>(b); }
template <int K>
TapeScalar<K> operator-(double a, const TapeScalar<K>& b) { return TapeScalar<K>(a) - b; }
template <int K>
TapeScalar<K> operator*(const TapeScalar<K>& a, double b) { return TapeScalar<K>::unary(a.v_ * b, a, b, nullptr); }
template <int K>
TapeScalar<K> operator*(double a, const TapeScalar<K>& b) { return TapeScalar<K>::unary(a * b.v_, b, a, nullptr); }
template <int K>
TapeScalar<K> operator/(const TapeScalar<K>& a, double b) { return TapeScalar<K>::unary(a.v_ / b, a, 1.0 / b, nullptr); }
template <int K>
TapeScalar<K> operator/(double a, const TapeScalar<K>& b) { return TapeScalar<K>(a) / b; }

// --- Comparisons (on values: branches see the point of evaluation) --------------------------------
#define GAITS_TAPE_COMPARE(OP)                                                                            \
  template <int K>                                                                                        \
  bool operator OP(const TapeScalar<K>& a, const TapeScalar<K>& b) { return a.v_ OP b.v_; }              \
  template <int K>                                                                                        \
  bool operator OP(const TapeScalar<K>& a, double b) { return a.v_ OP b; }                               \
  template <int K>                                                                                        \
  bool operator OP(double a, const TapeScalar<K>& b) { return a OP b.v_; }
GAITS_TAPE_COMPARE(<)
GAITS_TAPE_COMPARE(>)
GAITS_TAPE_COMPARE(<=)
GAITS_TAPE_COMPARE(>=)
GAITS_TAPE_COMPARE(==)
GAITS_TAPE_COMPARE(!=)
#undef GAITS_TAPE_COMPARE

// --- Functions: c = g(a), ∂c/∂a = g'(a), its tangent g''(a) ȧ --------------------------------------
template <int K>
TapeScalar<K> unary_with_second(double c_v, const TapeScalar<K>& a, double d1, double d2) {
  double p_dot[K];
  for (int k = 0; k < K; ++k) p_dot[k] = d2 * a.dot_[k];
  return TapeScalar<K>::unary(c_v, a, d1, p_dot);
}
template <int K>
TapeScalar<K> sqrt(const TapeScalar<K>& a) {
  const double s = std::sqrt(a.v_);
  return unary_with_second(s, a, 0.5 / s, -0.25 / (s * s * s));
}
template <int K>
TapeScalar<K> sin(const TapeScalar<K>& a) {
  const double s = std::sin(a.v_), c = std::cos(a.v_);
  return unary_with_second(s, a, c, -s);
}
template <int K>
TapeScalar<K> cos(const TapeScalar<K>& a) {
  const double s = std::sin(a.v_), c = std::cos(a.v_);
  return unary_with_second(c, a, -s, -c);
}
template <int K>
TapeScalar<K> exp(const TapeScalar<K>& a) {
  const double e = std::exp(a.v_);
  return unary_with_second(e, a, e, e);
}
template <int K>
TapeScalar<K> log(const TapeScalar<K>& a) {
  return unary_with_second(std::log(a.v_), a, 1.0 / a.v_, -1.0 / (a.v_ * a.v_));
}
// asin' = (1 − a²)^(−1/2), asin'' = a (1 − a²)^(−3/2); acos the negatives.
template <int K>
TapeScalar<K> asin(const TapeScalar<K>& a) {
  const double r = 1.0 / std::sqrt(1.0 - a.v_ * a.v_);
  return unary_with_second(std::asin(a.v_), a, r, a.v_ * r * r * r);
}
template <int K>
TapeScalar<K> acos(const TapeScalar<K>& a) {
  const double r = 1.0 / std::sqrt(1.0 - a.v_ * a.v_);
  return unary_with_second(std::acos(a.v_), a, -r, -a.v_ * r * r * r);
}
template <int K>
TapeScalar<K> abs(const TapeScalar<K>& a) {
  return unary_with_second(std::fabs(a.v_), a, a.v_ < 0.0 ? -1.0 : 1.0, 0.0);
}
// atan2(y, x): ∂/∂y = x / r², ∂/∂x = −y / r², r² = x² + y², with (r²)˙ = 2 (x ẋ + y ẏ).
template <int K>
TapeScalar<K> atan2(const TapeScalar<K>& y, const TapeScalar<K>& x) {
  const double r2 = x.v_ * x.v_ + y.v_ * y.v_, ir2 = 1.0 / r2;
  double py_dot[K], px_dot[K];
  for (int k = 0; k < K; ++k) {
    const double r2_dot = 2.0 * (x.v_ * x.dot_[k] + y.v_ * y.dot_[k]);
    py_dot[k] = (x.dot_[k] - x.v_ * r2_dot * ir2) * ir2;
    px_dot[k] = -(y.dot_[k] - y.v_ * r2_dot * ir2) * ir2;
  }
  return TapeScalar<K>::binary(std::atan2(y.v_, x.v_), y, x.v_ * ir2, py_dot, x, -y.v_ * ir2, px_dot);
}

// Columns j_0 … j_0 + count − 1 (count ≤ K) of H = ∇²(μᵀ f)(z) for a functor F with
// `static constexpr int kN, kM` and `template <class S> void operator()(const S* z, S* f) const`,
// written to H[a · ld + j] for every input a (0 … kN − 1).
template <int K, class F>
void hessian_columns(const F& f, const double* z, const double* mu, int j0, int count, double* H, int ld) {
  constexpr int kN = F::kN, kM = F::kM;
  std::vector<TapeNode<K>>& tape = hessian_tape<K>();
  tape.clear();
  TapeScalar<K> zt[kN];
  TapeScalar<K> ft[kM];
  for (int i = 0; i < kN; ++i) {
    double seed[K] = {};
    if (i >= j0 && i < j0 + count) seed[i - j0] = 1.0;
    zt[i] = TapeScalar<K>::input(z[i], seed);  // inputs are nodes 0 … kN − 1
  }
  f(zt, ft);
  // Adjoints: value (gradient) and K tangents (Hessian-vector products), per node.
  static std::vector<double> adj;
  const size_t stride = K + 1;
  adj.assign(tape.size() * stride, 0.0);
  for (int r = 0; r < kM; ++r) {
    if (ft[r].node_ >= 0) adj[static_cast<size_t>(ft[r].node_) * stride] += mu[r];
  }
  for (size_t i = tape.size(); i-- > static_cast<size_t>(kN);) {
    const double* ai = &adj[i * stride];
    const double a_v = ai[0];
    bool zero = a_v == 0.0;
    for (int k = 0; k < K && zero; ++k) zero = ai[k + 1] == 0.0;
    if (zero) continue;
    const TapeNode<K>& n = tape[i];
    if (n.a >= 0) {
      double* aa = &adj[static_cast<size_t>(n.a) * stride];
      aa[0] += a_v * n.pa;
      for (int k = 0; k < K; ++k) aa[k + 1] += ai[k + 1] * n.pa + a_v * n.pa_dot[k];
    }
    if (n.b >= 0) {
      double* ab = &adj[static_cast<size_t>(n.b) * stride];
      ab[0] += a_v * n.pb;
      for (int k = 0; k < K; ++k) ab[k + 1] += ai[k + 1] * n.pb + a_v * n.pb_dot[k];
    }
  }
  for (int a = 0; a < kN; ++a) {
    for (int c = 0; c < count; ++c) H[a * ld + j0 + c] = adj[static_cast<size_t>(a) * stride + 1 + c];
  }
}

}  // namespace gaits::opt

namespace Eigen {

template <int K>
struct NumTraits<gaits::opt::TapeScalar<K>> : NumTraits<double> {
  using Real = gaits::opt::TapeScalar<K>;
  using NonInteger = gaits::opt::TapeScalar<K>;
  using Nested = gaits::opt::TapeScalar<K>;
  using Literal = gaits::opt::TapeScalar<K>;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = 4, MulCost = 8 };
};

template <int K, typename BinaryOp>
struct ScalarBinaryOpTraits<gaits::opt::TapeScalar<K>, double, BinaryOp> {
  using ReturnType = gaits::opt::TapeScalar<K>;
};
template <int K, typename BinaryOp>
struct ScalarBinaryOpTraits<double, gaits::opt::TapeScalar<K>, BinaryOp> {
  using ReturnType = gaits::opt::TapeScalar<K>;
};

}  // namespace Eigen
