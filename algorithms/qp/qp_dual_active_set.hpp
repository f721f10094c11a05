#pragma once
// Dense convex QP by the dual active-set method of Goldfarb and Idnani (Math. Programming 27,
// 1983), with box constraints handled without dense rows and hot start from a previous active set.
// Problem, multiplier signs and result types: qp_problem.hpp. The estimator uses it for the
// constrained measurement update of the seed paper (Sec. III-A, eq. contactcons: a box on the six
// contact coordinates of the EKF state); the controller may use it too.
//
// Everything is fixed-size: the caller owns a QpWorkspace<N, M> (≈ 3N² + NM doubles) so nothing
// big lives on the stack; no heap, no exceptions; every loop has a fixed bound. The hot path uses
// explicit loops, dot products and axpys only (no Eigen matrix products: their blocked kernels
// need kilobytes of stack).
#include <cmath>
#include <limits>

#include "algorithms/qp/qp_problem.hpp"

namespace qp {

// Scratch for one solve. Contents between calls are meaningless; one workspace may serve any
// number of problems of its size, one at a time.
template <int N, int M>
struct QpWorkspace {
  static constexpr int kRowStorage = M > 0 ? M : 1;  // Eigen's column blocks need ≥ 1 column
  Eigen::Matrix<double, N, N> Lt;  // H (permuted) = Ltᵀ Lt, Lt lower triangular
  Eigen::Matrix<double, N, N> J;   // Lt⁻¹ Q: the first q columns span the active normals' image
  Eigen::Matrix<double, N, N> R;   // leading q×q block: upper triangular, J₁ᵀ N_active = R
  Eigen::Matrix<double, N, kRowStorage> At;  // column j = row j of A, variables in internal order
  Eigen::Matrix<double, kRowStorage, 1> row_inv_norm;  // 1/‖A_j‖ (1 for a zero row)
  Eigen::Matrix<double, N, 1> g, lower, upper;  // internal order
  Eigen::Matrix<double, N, 1> x;     // current iterate, internal order
  Eigen::Matrix<double, N, 1> u;     // multipliers of the active constraints, in active order
  Eigen::Matrix<double, N, 1> d;     // Jᵀ n of the constraint being added
  Eigen::Matrix<double, N, 1> z;     // primal step direction (and scratch)
  Eigen::Matrix<double, N, 1> r;     // dual step direction (and scratch)
  Eigen::Matrix<double, N, 1> work;  // scratch
  int first_row[N];  // J(i, j) = 0 for i < first_row[j] (exact zeros, tracked through rotations)
  int perm[N];      // internal variable k is the caller's variable perm[k]
  int inv_perm[N];  // and the caller's variable i is internal variable inv_perm[i]
  int active[N];    // internal constraint ids 2k + side (k < N: bound of variable k; else row k−N)
  int active_count = 0;
  int bounded_count = 0;  // variables with a finite bound: internal 0 .. bounded_count−1
  QpConstraintId warm[N];
  int warm_count = 0;
};

namespace detail {

constexpr double kInf = std::numeric_limits<double>::infinity();
// A dual step component r_j counts as positive (constraint j can block) when r_j·|R_jj| exceeds
// this fraction of ‖d‖: below it, r_j is rounding noise of an exact zero.
constexpr double kDualStepTolerance = 1e-13;

inline int constraint_index(int id) { return id >> 1; }
inline bool is_upper_side(int id) { return (id & 1) != 0; }
inline double side_sign(int id) { return is_upper_side(id) ? -1.0 : 1.0; }

// Right-hand side c of the constraint written as nᵀx ≥ c (n = ±e_k or ±A_j).
template <int N, int M>
double constraint_rhs(const QpProblem<N, M>& p, const QpWorkspace<N, M>& w, int id) {
  const int k = constraint_index(id);
  if (k < N) return is_upper_side(id) ? -w.upper(k) : w.lower(k);
  return is_upper_side(id) ? -p.b_upper(k - N) : p.b_lower(k - N);
}

// nᵀx − c at the current iterate (≥ 0 when the constraint holds).
template <int N, int M>
double constraint_residual(const QpProblem<N, M>& p, const QpWorkspace<N, M>& w, int id) {
  const int k = constraint_index(id);
  const double nx = k < N ? w.x(k) : w.At.col(k - N).dot(w.x);
  return side_sign(id) * nx - constraint_rhs(p, w, id);
}

// d = Jᵀ n. For a bound, n = ±e_k and d is ± row k of J: O(N) instead of O(N²).
template <int N, int M>
void compute_d(QpWorkspace<N, M>& w, int id) {
  const int k = constraint_index(id);
  const double sign = side_sign(id);
  if (k < N) {
    for (int j = 0; j < N; ++j) w.d(j) = sign * w.J(k, j);
  } else {
    for (int j = 0; j < N; ++j) {
      const int n = N - w.first_row[j];
      w.d(j) = sign * w.J.col(j).tail(n).dot(w.At.col(k - N).tail(n));
    }
  }
}

// Plane rotation of columns a and b of J: (J_a, J_b) ← (c J_a + s J_b, −s J_a + c J_b). Rows
// above both columns' first nonzero stay zero and are skipped: J starts lower triangular, so
// while rotations act on high-numbered columns they touch only the lower rows.
template <int N, int M>
void rotate_j_columns(QpWorkspace<N, M>& w, int a, int b, double c, double s) {
  const int from = w.first_row[a] < w.first_row[b] ? w.first_row[a] : w.first_row[b];
  w.first_row[a] = from;
  w.first_row[b] = from;
  for (int i = from; i < N; ++i) {
    const double ja = w.J(i, a);
    const double jb = w.J(i, b);
    w.J(i, a) = c * ja + s * jb;
    w.J(i, b) = -s * ja + c * jb;
  }
}

// Appends constraint `id` (whose d = Jᵀn is in w.d, with no nonzero beyond index `last`) to the
// active set with multiplier `multiplier`: rotations zero d_{q+1..last} into d_q, applied to the
// columns of J, and d_{0..q} becomes the new column of R.
template <int N, int M>
void add_active(QpWorkspace<N, M>& w, int id, int last, double multiplier) {
  const int q = w.active_count;
  for (int j = last; j > q; --j) {
    const double a = w.d(j - 1);
    const double b = w.d(j);
    if (b == 0.0) continue;
    const double h = std::sqrt(a * a + b * b);
    const double c = a / h;
    const double s = b / h;
    w.d(j - 1) = h;
    w.d(j) = 0.0;
    rotate_j_columns(w, j - 1, j, c, s);
  }
  for (int i = 0; i <= q; ++i) w.R(i, q) = w.d(i);
  for (int i = q + 1; i < N; ++i) w.R(i, q) = 0.0;
  w.active[q] = id;
  w.u(q) = multiplier;
  w.active_count = q + 1;
}

// Removes the active constraint at position `pos`: its column of R goes, the later columns shift
// left, and rotations of rows (j, j+1) of R — and of columns (j, j+1) of J, so that J₁ᵀN = R
// still holds — restore the triangle.
template <int N, int M>
void drop_active(QpWorkspace<N, M>& w, int pos) {
  const int q = w.active_count;
  for (int j = pos; j < q - 1; ++j) {
    w.active[j] = w.active[j + 1];
    w.u(j) = w.u(j + 1);
    for (int i = 0; i <= j + 1; ++i) w.R(i, j) = w.R(i, j + 1);
  }
  for (int i = 0; i < N; ++i) w.R(i, q - 1) = 0.0;
  for (int j = pos; j < q - 1; ++j) {
    const double a = w.R(j, j);
    const double b = w.R(j + 1, j);
    const double h = std::sqrt(a * a + b * b);
    if (h == 0.0) continue;
    const double c = a / h;
    const double s = b / h;
    for (int l = j; l < q - 1; ++l) {
      const double ra = w.R(j, l);
      const double rb = w.R(j + 1, l);
      w.R(j, l) = c * ra + s * rb;
      w.R(j + 1, l) = -s * ra + c * rb;
    }
    w.R(j + 1, j) = 0.0;
    rotate_j_columns(w, j, j + 1, c, s);
  }
  w.u(q - 1) = 0.0;
  w.active_count = q - 1;
}

// Minimiser of the objective with the active constraints as equalities, and their multipliers.
// With H = LLᵀ (here L = Ltᵀ), J = L⁻ᵀQ, L⁻¹N = Q₁R: substituting y = Lᵀx, the constraints read
// Rᵀ(Q₁ᵀy) = c and the objective ½‖y‖² + (L⁻¹g)ᵀy, so Q₁ᵀy = R⁻ᵀc, Q₂ᵀy = −Q₂ᵀL⁻¹g and
//     x = J₁ R⁻ᵀ c − J₂ J₂ᵀ g,      u = R⁻¹ (R⁻ᵀ c + J₁ᵀ g)   (from Hx + g = N u, times J₁ᵀ).
// With no active constraint this is the unconstrained minimiser −H⁻¹g = −J Jᵀ g.
template <int N, int M>
void solve_on_active_set(const QpProblem<N, M>& p, QpWorkspace<N, M>& w) {
  const int q = w.active_count;
  for (int j = 0; j < N; ++j) {  // Jᵀg
    const int n = N - w.first_row[j];
    w.work(j) = w.J.col(j).tail(n).dot(w.g.tail(n));
  }
  for (int i = 0; i < q; ++i) {                                  // R⁻ᵀc, forward substitution
    double s = constraint_rhs(p, w, w.active[i]);
    for (int l = 0; l < i; ++l) s -= w.R(l, i) * w.z(l);
    w.z(i) = s / w.R(i, i);
  }
  w.x.setZero();
  for (int j = 0; j < N; ++j) {
    const int n = N - w.first_row[j];
    w.x.tail(n) += (j < q ? w.z(j) : -w.work(j)) * w.J.col(j).tail(n);
  }
  for (int i = q - 1; i >= 0; --i) {  // u = R⁻¹(R⁻ᵀc + J₁ᵀg), back substitution
    double s = w.z(i) + w.work(i);
    for (int l = i + 1; l < q; ++l) s -= w.R(i, l) * w.u(l);
    w.u(i) = s / w.R(i, i);
  }
}

// Checks the data; fills the internal (bounded-first) copies of g, the bounds and Aᵀ.
template <int N, int M>
bool load_problem(const QpProblem<N, M>& p, QpWorkspace<N, M>& w) {
  for (int j = 0; j < N; ++j) {
    if (!std::isfinite(p.g(j))) return false;
    for (int i = 0; i < N; ++i) {
      if (!std::isfinite(p.H(i, j))) return false;
    }
    for (int i = 0; i < M; ++i) {
      if (!std::isfinite(p.A(i, j))) return false;
    }
  }
  const auto bad_pair = [](double lo, double hi) {
    return std::isnan(lo) || std::isnan(hi) || lo == kInf || hi == -kInf || lo > hi;
  };
  for (int i = 0; i < N; ++i) {
    if (bad_pair(p.lower(i), p.upper(i))) return false;
  }
  for (int i = 0; i < M; ++i) {
    if (bad_pair(p.b_lower(i), p.b_upper(i))) return false;
  }
  // Internal order: the variables whose bounds the warm start names (in its order), the other
  // bounded variables, the free ones. See factorise() for why.
  for (int i = 0; i < N; ++i) w.inv_perm[i] = -1;
  int next = 0;
  const auto place = [&](int i) {
    w.perm[next] = i;
    w.inv_perm[i] = next++;
  };
  for (int a = 0; a < w.warm_count; ++a) {
    const QpConstraintId& c = w.warm[a];
    if (c.kind != QpConstraintId::Kind::kBound || c.index < 0 || c.index >= N) continue;
    const double bound = c.side == QpConstraintId::Side::kUpper ? p.upper(c.index) : p.lower(c.index);
    if (w.inv_perm[c.index] < 0 && std::isfinite(bound)) place(c.index);
  }
  for (int i = 0; i < N; ++i) {
    if (w.inv_perm[i] < 0 && (std::isfinite(p.lower(i)) || std::isfinite(p.upper(i)))) place(i);
  }
  w.bounded_count = next;
  for (int i = 0; i < N; ++i) {
    if (w.inv_perm[i] < 0) place(i);
  }
  for (int k = 0; k < N; ++k) {
    w.g(k) = p.g(w.perm[k]);
    w.lower(k) = p.lower(w.perm[k]);
    w.upper(k) = p.upper(w.perm[k]);
  }
  for (int j = 0; j < M; ++j) {
    double sq = 0.0;
    for (int k = 0; k < N; ++k) {
      w.At(k, j) = p.A(j, w.perm[k]);
      sq += w.At(k, j) * w.At(k, j);
    }
    w.row_inv_norm(j) = sq > 0.0 ? 1.0 / std::sqrt(sq) : 1.0;
  }
  return true;
}

// Factorises the internal-order H as Ltᵀ Lt with Lt lower triangular (a Cholesky run from the last
// variable to the first), then J = Lt⁻¹, also lower triangular, so that J Jᵀ = H⁻¹.
//
// Why backwards: row k of J then has nonzeros in columns 0..k only. The bounded variables come
// first in the internal order, so for a bound of variable k < K (K = bounded_count) the vector
// d = Jᵀ(±e_k) vanishes beyond index K−1, and adding the bound needs at most K−q−1 rotations, all
// among the first K columns of J — which keeps that structure. While only bounds are active each
// add or drop costs O(K·N) instead of O(N²); once a general row is active the structure fades and
// add_active falls back to rotating everything (it skips exact zeros of d, which is what detects
// the structure).
template <int N, int M>
bool factorise(const QpProblem<N, M>& p, const QpConfig& config, QpWorkspace<N, M>& w) {
  double max_diag = 0.0;
  for (int a = 0; a < N; ++a) {
    for (int b = 0; b <= a; ++b) {
      const int pa = w.perm[a];
      const int pb = w.perm[b];
      w.Lt(a, b) = 0.5 * (p.H(pa, pb) + p.H(pb, pa));
      if (b < a) w.Lt(b, a) = 0.0;
    }
    max_diag = std::fmax(max_diag, w.Lt(a, a));
  }
  const double min_pivot = config.pivot_tolerance * max_diag;
  for (int j = N - 1; j >= 0; --j) {
    const int tail = N - 1 - j;
    double s = w.Lt(j, j) - w.Lt.col(j).tail(tail).squaredNorm();
    if (!(s > min_pivot) || !(max_diag > 0.0)) return false;
    const double pivot = std::sqrt(s);
    w.Lt(j, j) = pivot;
    for (int i = 0; i < j; ++i) {
      w.Lt(j, i) = (w.Lt(j, i) - w.Lt.col(i).tail(tail).dot(w.Lt.col(j).tail(tail))) / pivot;
    }
  }
  w.J.setZero();
  for (int c = 0; c < N; ++c) {  // column c of Lt⁻¹ by column-oriented forward substitution
    w.first_row[c] = c;
    w.J(c, c) = 1.0;
    for (int k = c; k < N; ++k) {
      const double v = w.J(k, c) / w.Lt(k, k);
      w.J(k, c) = v;
      const int below = N - 1 - k;
      w.J.col(c).tail(below) -= v * w.Lt.col(k).tail(below);
    }
  }
  return true;
}

// Internal id of a caller's constraint id, or −1 if it does not name a finite bound.
template <int N, int M>
int internal_id(const QpProblem<N, M>& p, const QpWorkspace<N, M>& w, const QpConstraintId& c) {
  const bool upper = c.side == QpConstraintId::Side::kUpper;
  if (c.kind == QpConstraintId::Kind::kBound) {
    if (c.index < 0 || c.index >= N) return -1;
    const int k = w.inv_perm[c.index];
    if (!std::isfinite(upper ? w.upper(k) : w.lower(k))) return -1;
    return 2 * k + (upper ? 1 : 0);
  }
  if (c.index < 0 || c.index >= M) return -1;
  if (!std::isfinite(upper ? p.b_upper(c.index) : p.b_lower(c.index))) return -1;
  return 2 * (N + c.index) + (upper ? 1 : 0);
}

template <int N, int M>
QpConstraintId external_id(const QpWorkspace<N, M>& w, int id) {
  QpConstraintId c;
  const int k = constraint_index(id);
  c.side = is_upper_side(id) ? QpConstraintId::Side::kUpper : QpConstraintId::Side::kLower;
  c.kind = k < N ? QpConstraintId::Kind::kBound : QpConstraintId::Kind::kRow;
  c.index = static_cast<int16_t>(k < N ? w.perm[k] : k - N);
  return c;
}

// The last index ≥ q where d is nonzero (−1 if none); and whether the constraint is dependent on
// the active ones (the part of d beyond q, i.e. of L⁻¹n outside their span, is negligible).
template <int N, int M>
int last_nonzero_and_norms(const QpWorkspace<N, M>& w, double* d2_sq, double* d_sq) {
  const int q = w.active_count;
  int last = -1;
  for (int j = N - 1; j >= q; --j) {
    if (w.d(j) != 0.0) {
      last = j;
      break;
    }
  }
  double tail = 0.0;
  for (int j = q; j <= last; ++j) tail += w.d(j) * w.d(j);
  double head = 0.0;
  for (int j = 0; j < q; ++j) head += w.d(j) * w.d(j);
  *d2_sq = tail;
  *d_sq = head + tail;
  return last;
}

template <int N, int M>
void write_solution(const QpProblem<N, M>& p, const QpWorkspace<N, M>& w, QpStatus status,
                    int pending, double u_pending, QpSolution<N, M>& out) {
  out.status = status;
  for (int k = 0; k < N; ++k) out.x(w.perm[k]) = w.x(k);
  out.bound_multiplier.setZero();
  out.row_multiplier.setZero();
  const auto credit = [&](int id, double multiplier) {
    const int k = constraint_index(id);
    const double signed_multiplier = side_sign(id) * multiplier;
    if (k < N) {
      out.bound_multiplier(w.perm[k]) += signed_multiplier;
    } else {
      out.row_multiplier(k - N) += signed_multiplier;
    }
  };
  for (int i = 0; i < w.active_count; ++i) credit(w.active[i], w.u(i));
  if (pending >= 0) credit(pending, u_pending);
  out.active_set.count = w.active_count;
  for (int i = 0; i < w.active_count; ++i) out.active_set.ids[i] = external_id(w, w.active[i]);
  double objective = 0.0;
  for (int j = 0; j < N; ++j) {
    double hx = 0.0;
    for (int i = 0; i < N; ++i) hx += p.H(i, j) * out.x(i);
    objective += out.x(j) * (0.5 * hx + p.g(j));
  }
  out.objective = objective;
}

}  // namespace detail

// Solves the QP of qp_problem.hpp by the dual active-set method of Goldfarb and Idnani.
//
// The method. H = LLᵀ; let N be the matrix of the q active constraint normals (each constraint
// written nᵀx ≥ c: a lower bound has n = e_k, an upper bound n = −e_k, c = −upper; rows alike)
// and L⁻¹N = Q₁R its QR factorisation, Q = [Q₁ Q₂] orthogonal. The solver keeps J = L⁻ᵀQ = [J₁ J₂]
// and R. Then J₁ᵀN = R, J₂ᵀN = 0 and J Jᵀ = H⁻¹, so J₂J₂ᵀ is the inverse of H restricted to the
// null space of the active normals. The iterate is always an "S-pair": x minimises the objective
// subject to the active constraints as equalities, their multipliers u are ≥ 0 — x is dual
// feasible, and the method works towards primal feasibility:
//  1. Start: x = −H⁻¹g, nothing active (or the hot-start set, below).
//  2. Pick the most violated constraint p (residual nᵀx − c, scaled by 1/‖n‖). None: optimal.
//  3. With d = Jᵀn_p = [d₁; d₂]: the primal direction z = J₂d₂ (moves x in the null space of the
//     active normals, Hz = n_p − N r), the dual direction r = R⁻¹d₁. Moving x ← x + t z,
//     u ← u − t r, u_p ← u_p + t keeps Hx + g = N u + u_p n_p (stationarity) for every t and
//     raises p's residual at the rate zᵀn_p = ‖d₂‖².
//  4. Step length: the full step t₂ = −s_p/‖d₂‖² makes p's residual zero; the partial step t₁ =
//     min over r_j > 0 of u_j/r_j is where an active multiplier reaches zero. If d₂ = 0 (n_p depends
//     on the active normals) there is no primal step: only the dual step t₁, and if no r_j > 0
//     either, no multiple of the active constraints can be relaxed to satisfy p: infeasible.
//  5. t = min(t₁, t₂): if t = t₂, add p (rotations zero d₂ below its first entry, applied to J's
//     columns; d₁ and that entry become R's new column) and go to 2; otherwise drop the blocking
//     constraint (delete its column of R, re-triangularise by rotations applied to R's rows and J's
//     columns) and go to 3 with the same p.
// In exact arithmetic every full step strictly raises the objective and at most q drops separate
// two full steps, so the method terminates; zero-length (degenerate) steps and rounding could in
// principle cycle, hence the bound config.max_iterations on the number of adds + drops.
// Bounds cost no dense row: nᵀx is a coordinate, d = ±(row of J), and with the variable order
// explained at detail::factorise, while no general row is active, their adds and drops rotate
// only the first K columns of J (K = number of bounded variables), O(K·N) each instead of O(N²).
//
// Hot start. `warm_start` (may be null; may alias &solution.active_set) lists a previous active
// set. Its constraints are added, bounds first (their variables are placed first in the internal
// order, which makes each such add rotation-free: O(N)), then rows, each in the given order,
// skipping any that does not name a finite bound, repeats a variable or row already added, or is
// dependent on those added (so any garbage is harmless).
// The S-pair conditions are then restored: x and u are computed on that set (solve_on_active_set)
// and while some u_j < 0 the most negative is dropped and they are recomputed. The dual iteration
// then starts from this S-pair. If the set was the previous optimum and the problem moved little,
// it is often already optimal: 0 iterations.
//
// Result (solution.status is also returned):
//  kOptimal         x, multipliers (signed as in qp_problem.hpp) and objective at the optimum; x
//                   and the multipliers are recomputed from the final active set (a cheap polish).
//  kIterationLimit  the current dual iterate: stationarity and dual feasibility hold exactly as at
//                   the optimum (a constraint that was being added carries its partial multiplier)
//                   and the active constraints hold with equality, but some constraint is
//                   violated. By weak duality (multipliers ≥ 0, stationarity) the objective is a
//                   lower bound on the optimum. active_set is where the iteration stopped:
//                   passing it back as the next warm start resumes the work. A caller that needs
//                   a feasible point keeps its previous one (the estimator: the unconstrained or
//                   previous update) — this x is not one.
//  kInfeasible      as kIterationLimit, at the point where infeasibility was proven.
//  kNotConvex, kInvalidInput   x = 0, multipliers 0, objective 0, empty active set.
// iterations counts adds + drops of the dual iteration; warm_start_changes those of the hot start.
template <int N, int M>
QpStatus solve_qp(const QpProblem<N, M>& problem, const QpConfig& config,
                  const QpActiveSet<N, M>* warm_start, QpWorkspace<N, M>& w,
                  QpSolution<N, M>& solution) {
  w.warm_count = 0;
  if (warm_start != nullptr) {
    const int count = warm_start->count < 0 ? 0 : (warm_start->count > N ? N : warm_start->count);
    for (int i = 0; i < count; ++i) w.warm[i] = warm_start->ids[i];
    w.warm_count = count;
  }
  solution.iterations = 0;
  solution.warm_start_changes = 0;
  w.active_count = 0;
  const auto fail = [&](QpStatus status) {
    solution.status = status;
    solution.x.setZero();
    solution.bound_multiplier.setZero();
    solution.row_multiplier.setZero();
    solution.objective = 0.0;
    solution.active_set.count = 0;
    return status;
  };
  const auto bad_tolerance = [](double t) { return !(t >= 0.0) || !std::isfinite(t); };
  if (bad_tolerance(config.feasibility_tolerance) || bad_tolerance(config.dependence_tolerance) ||
      bad_tolerance(config.pivot_tolerance)) {
    return fail(QpStatus::kInvalidInput);
  }
  if (!detail::load_problem(problem, w)) return fail(QpStatus::kInvalidInput);
  if (!detail::factorise(problem, config, w)) return fail(QpStatus::kNotConvex);

  const double dep_tol_sq = config.dependence_tolerance * config.dependence_tolerance;
  // Bounds first: their variables lead the internal order, so each add is a copy of a row of J
  // with no rotation at all (d = Jᵀe_q vanishes beyond q). Rows after them.
  for (int i = 0; i < 2 * w.warm_count; ++i) {
    const QpConstraintId& c = w.warm[i % w.warm_count];
    if ((c.kind == QpConstraintId::Kind::kBound) != (i < w.warm_count)) continue;
    const int id = detail::internal_id(problem, w, c);
    if (id < 0) continue;
    bool repeated = false;
    for (int a = 0; a < w.active_count; ++a) {
      repeated = repeated || detail::constraint_index(w.active[a]) == detail::constraint_index(id);
    }
    if (repeated) continue;
    detail::compute_d(w, id);
    double d2_sq = 0.0;
    double d_sq = 0.0;
    const int last = detail::last_nonzero_and_norms(w, &d2_sq, &d_sq);
    if (!(d2_sq > dep_tol_sq * d_sq)) continue;
    detail::add_active(w, id, last, 0.0);
    ++solution.warm_start_changes;
  }
  detail::solve_on_active_set(problem, w);
  for (int pass = 0; pass < N && w.active_count > 0; ++pass) {
    int most_negative = -1;
    for (int a = 0; a < w.active_count; ++a) {
      if (w.u(a) < 0.0 && (most_negative < 0 || w.u(a) < w.u(most_negative))) most_negative = a;
    }
    if (most_negative < 0) break;
    detail::drop_active(w, most_negative);
    ++solution.warm_start_changes;
    detail::solve_on_active_set(problem, w);
  }

  const double tol = config.feasibility_tolerance;
  QpStatus status = QpStatus::kIterationLimit;
  int pending = -1;  // constraint being added (internal id), −1 between adds
  double u_pending = 0.0;
  const int max_iterations = config.max_iterations < 0 ? 0 : config.max_iterations;
  for (int pass = 0; pass <= max_iterations; ++pass) {
    if (pending < 0) {
      double worst = 0.0;
      for (int k = 0; k < w.bounded_count; ++k) {
        const double below = w.lower(k) - w.x(k);  // = −residual of the lower side
        if (below > tol * (1.0 + std::fabs(w.lower(k))) && below > worst) {
          worst = below;
          pending = 2 * k;
        }
        const double above = w.x(k) - w.upper(k);
        if (above > tol * (1.0 + std::fabs(w.upper(k))) && above > worst) {
          worst = above;
          pending = 2 * k + 1;
        }
      }
      for (int j = 0; j < M; ++j) {
        const double scale = w.row_inv_norm(j);
        const double ax = w.At.col(j).dot(w.x);
        const double lo = problem.b_lower(j);
        const double hi = problem.b_upper(j);
        const double below = (lo - ax) * scale;  // −inf − ax = −inf: never violated
        if (below > tol * (1.0 + std::fabs(lo) * scale) && below > worst) {
          worst = below;
          pending = 2 * (N + j);
        }
        const double above = (ax - hi) * scale;
        if (above > tol * (1.0 + std::fabs(hi) * scale) && above > worst) {
          worst = above;
          pending = 2 * (N + j) + 1;
        }
      }
      if (pending < 0) {
        status = QpStatus::kOptimal;
        break;
      }
      u_pending = 0.0;
    }
    if (solution.iterations >= max_iterations) break;

    const int q = w.active_count;
    detail::compute_d(w, pending);
    double d2_sq = 0.0;
    double d_sq = 0.0;
    const int last = detail::last_nonzero_and_norms(w, &d2_sq, &d_sq);
    const bool dependent = !(d2_sq > dep_tol_sq * d_sq);
    const double d_norm = std::sqrt(d_sq);
    for (int i = q - 1; i >= 0; --i) {  // r = R⁻¹ d₁
      double s = w.d(i);
      for (int l = i + 1; l < q; ++l) s -= w.R(i, l) * w.r(l);
      w.r(i) = s / w.R(i, i);
    }
    double t1 = detail::kInf;
    int blocking = -1;
    for (int i = 0; i < q; ++i) {
      if (w.r(i) * std::fabs(w.R(i, i)) > detail::kDualStepTolerance * d_norm) {
        const double ratio = w.u(i) / w.r(i);
        if (ratio < t1) {
          t1 = ratio;
          blocking = i;
        }
      }
    }
    double t2 = detail::kInf;
    if (!dependent) {
      const double s_p = detail::constraint_residual(problem, w, pending);
      t2 = s_p < 0.0 ? -s_p / d2_sq : 0.0;
      w.z.setZero();
      for (int j = q; j <= last; ++j) {
        const int n = N - w.first_row[j];
        w.z.tail(n) += w.d(j) * w.J.col(j).tail(n);
      }
    } else if (blocking < 0) {
      status = QpStatus::kInfeasible;
      break;
    }
    const double t = t2 <= t1 ? t2 : t1;
    if (!dependent) w.x += t * w.z;
    for (int i = 0; i < q; ++i) w.u(i) -= t * w.r(i);
    u_pending += t;
    ++solution.iterations;
    if (t2 <= t1) {
      detail::add_active(w, pending, last, u_pending);
      pending = -1;
    } else {
      detail::drop_active(w, blocking);
    }
  }

  if (status == QpStatus::kOptimal) detail::solve_on_active_set(problem, w);
  detail::write_solution(problem, w, status, pending, u_pending, solution);
  return status;
}

// Cold start: solve_qp with no warm-start active set.
template <int N, int M>
QpStatus solve_qp(const QpProblem<N, M>& problem, const QpConfig& config, QpWorkspace<N, M>& w,
                  QpSolution<N, M>& solution) {
  return solve_qp(problem, config, static_cast<const QpActiveSet<N, M>*>(nullptr), w, solution);
}

}  // namespace qp
