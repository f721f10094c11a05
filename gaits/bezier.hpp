#pragma once
// Bézier polynomials of the desired outputs (paper eq. fcl: B_α(t), 6th order), firmware-grade:
// header-only, no heap, templated on the scalar (double, or the optimizer's TapeScalar).
//
// With phase s = t / T ∈ [0, 1] and M = kDegree:
//   B(s)   = Σ_{k=0}^{M}   α_k                     b_{k,M}(s),      b_{k,M} = C(M,k) s^k (1−s)^{M−k}
//   B'(s)  = M Σ_{k=0}^{M−1}   (α_{k+1} − α_k)         b_{k,M−1}(s)
//   B''(s) = M(M−1) Σ_{k=0}^{M−2} (α_{k+2} − 2α_{k+1} + α_k) b_{k,M−2}(s)
// (derivatives with respect to the phase s; divide by T and T² for time derivatives). The second
// derivative uses the second differences of α with the degree-(M−2) basis. A known defect of public
// code evaluates B'' with the first-derivative routine (first differences on the M−1 basis, i.e.
// B' again); tests/gaits/test_bezier.cpp checks B'' against finite differences and closed forms.
// s outside [0, 1] is clamped to [0, 1] (the controller holds the end of a step until impact).
namespace gaits {

constexpr int kBezierDegree = 6;
constexpr int kBezierCoefficients = kBezierDegree + 1;

// Binomial coefficient C(n, k) for the small n used here (n ≤ 20).
constexpr double binomial(int n, int k) {
  double c = 1.0;
  for (int i = 1; i <= k && i <= 20; ++i) c = c * static_cast<double>(n - k + i) / static_cast<double>(i);
  return c;
}

// C(n, k) for n, k ≤ kBezierDegree.
struct BinomialTable {
  double c[kBezierDegree + 1][kBezierDegree + 1];
  constexpr BinomialTable() : c{} {
    for (int n = 0; n <= kBezierDegree; ++n) {
      for (int k = 0; k <= n; ++k) c[n][k] = binomial(n, k);
    }
  }
  constexpr const double* operator[](int n) const { return c[n]; }
};
constexpr BinomialTable kBinomial{};

template <typename S>
S clamp_phase(const S& s) {
  if (s < S(0.0)) return S(0.0);
  if (s > S(1.0)) return S(1.0);
  return s;
}

// Σ_{k=0}^{n} c_k b_{k,n}(s) for coefficients c[0..n] (n ≤ kBezierDegree), s already clamped.
// The binomials come from a table (the 2 kHz controller evaluates 9 outputs and their rates every
// tick); each term's products are formed in the same order as C(n, k) s^k (1 − s)^(n−k) written
// out, so that the values are those of the plain formula to the last bit.
template <typename S, typename C>
S bernstein_sum(const C* c, int n, const S& s) {
  if (n > kBezierDegree) n = kBezierDegree;
  S result = S(0.0);
  const S one_minus = S(1.0) - s;
  for (int k = 0; k <= n; ++k) {
    S term = S(kBinomial[n][k]);
    for (int i = 0; i < k; ++i) term = term * s;
    for (int i = 0; i < n - k; ++i) term = term * one_minus;
    result = result + term * c[k];
  }
  return result;
}

// B(s) for the 7 coefficients alpha[0..6].
template <typename S, typename C>
S bezier_value(const C* alpha, const S& s_in) {
  return bernstein_sum(alpha, kBezierDegree, clamp_phase(s_in));
}

// dB/ds.
template <typename S, typename C>
S bezier_d1(const C* alpha, const S& s_in) {
  C d[kBezierDegree];
  for (int k = 0; k < kBezierDegree; ++k) d[k] = alpha[k + 1] - alpha[k];
  return S(static_cast<double>(kBezierDegree)) * bernstein_sum(d, kBezierDegree - 1, clamp_phase(s_in));
}

// d²B/ds² (second differences on the degree-(M−2) basis — not the first-derivative routine).
template <typename S, typename C>
S bezier_d2(const C* alpha, const S& s_in) {
  C d[kBezierDegree - 1];
  for (int k = 0; k < kBezierDegree - 1; ++k) d[k] = alpha[k + 2] - alpha[k + 1] - alpha[k + 1] + alpha[k];
  return S(static_cast<double>(kBezierDegree * (kBezierDegree - 1))) *
         bernstein_sum(d, kBezierDegree - 2, clamp_phase(s_in));
}

// Basis weights b_{k,M}(s), b'_{k}(s), b''_{k}(s) such that B = Σ w_k α_k etc. (B is linear in α;
// the optimizer uses these as constant Jacobian rows).
inline void bezier_weights(double s_in, double w0[kBezierCoefficients], double w1[kBezierCoefficients],
                           double w2[kBezierCoefficients]) {
  for (int j = 0; j < kBezierCoefficients; ++j) {
    double e[kBezierCoefficients] = {0, 0, 0, 0, 0, 0, 0};
    e[j] = 1.0;
    w0[j] = bezier_value(e, s_in);
    w1[j] = bezier_d1(e, s_in);
    w2[j] = bezier_d2(e, s_in);
  }
}

}  // namespace gaits
