#pragma once
// A sparse NLP assembled from small dense blocks (host-only).
//
// Every constraint row (and nothing else) is a sum of block contributions. A block reads a fixed
// list of global variables z_b and adds f_b(z_b) (M rows) to a fixed list of global rows. Its dense
// Jacobian ∂f_b/∂z_b is exact, by reverse-mode automatic differentiation on a tape
// (gaits/optimizer/ad_tape.hpp): one recording of the functor, then ⌈M / K⌉ reverse sweeps of
// K rows each. (Forward-mode Eigen::AutoDiffScalar with 24-wide derivative vectors, used before,
// made the Jacobian half of the full model's solve time.) The Jacobian structure of the NLP is the
// union of the blocks' dense (row, variable) pairs, de-duplicated.
//
// Sparsity: a block's dense Jacobian is mostly structurally zero (a left-leg row of the equations
// of motion does not see the right leg's accelerations, a contact row sees one leg). finalize()
// probes every block's Jacobian at kSparsityProbes random points near x0 and keeps the entries
// that are non-zero at any of them; the tape returns exact zeros for entries that do not
// depend on a variable, and an analytic entry that vanishes at several random points is zero
// everywhere (with probability one). The Hessian of block b can only be non-zero at (a, j) if some
// row uses both z_a and z_j, so its structure follows from the Jacobian's. Fewer non-zeros make
// the KKT factorisation cheaper (less fill), not only the scatter.
//
// Exact Hessian of the Lagrangian: for block b with multipliers μ_b, H_b = ∇²(μ_bᵀ f_b). Each block
// lists its variables with the NONLINEAR ones first (n_nonlinear of them); the remaining ones enter
// affinely once the nonlinear ones are fixed (e.g. q̈, u, λ in the equations of motion), so every
// non-zero of H_b has at least one nonlinear index. The columns H_b[:, j], j < n_nonlinear, are
// central differences of the gradient g(z) = J_b(z)ᵀ μ_b:
//     H_b[:, j] ≈ (g(z + ε_j e_j) − g(z − ε_j e_j)) / (2 ε_j),   ε_j = kHessianStep·max(1, |z_j|),
// whose error is O(ε²·f''') + O(ulp·|g|/ε) ≈ 1e-10 relative. That is the generic fallback
// (Block::hessian_columns); AD blocks compute the same columns exactly and far cheaper by
// second-order reverse AD on a tape (gaits/optimizer/ad_tape.hpp): one recording of the
// functor, then K = kHessianDirections columns per pair of sweeps over the tape, against two
// Jacobians per column. The symmetric pairs within the nonlinear set are averaged. tests/gaits/optimizer/test_ad_tape.cpp
// checks the tape against the differences on every block of both models' NLPs.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "gaits/optimizer/ad_tape.hpp"

namespace gaits::opt {

constexpr double kHessianStep = 1e-5;
constexpr int kHessianDirections = 8;
constexpr int kJacobianRows = 8;  // adjoint rows per reverse sweep
constexpr int kSparsityProbes = 3;

class Block {
 public:
  virtual ~Block() = default;
  std::vector<int> vars;  // global variable indices, nonlinear first
  std::vector<int> rows;  // global constraint rows
  int n_nonlinear = 0;
  // f (M) and, if J != nullptr, the dense Jacobian (M × N, row-major).
  virtual void evaluate(const double* z, double* f, double* J) const = 0;
  // Columns 0 … n_nonlinear − 1 of ∇²(μᵀ f)(z), μ the multipliers of `rows`, into H (N × n_nonlinear,
  // row-major). This one: central differences of the Jacobian (any block).
  virtual void hessian_columns(const double* z, const double* mu, double* H) const;
};

// Block from a functor F with `static constexpr int kN, kM` and
// `template <class S> void operator()(const S* z, S* f) const`.
template <class F>
class AdBlock final : public Block {
 public:
  AdBlock(F f, std::vector<int> v, std::vector<int> r, int nonlinear) : f_(std::move(f)) {
    vars = std::move(v);
    rows = std::move(r);
    n_nonlinear = nonlinear;
  }

  void evaluate(const double* z, double* f, double* J) const override {
    if (J == nullptr) {
      f_(z, f);
      return;
    }
    value_and_jacobian<kJacobianRows>(f_, z, f, J);
  }

  // Exact columns by second-order reverse AD: one recording, kHessianDirections per sweep pair.
  void hessian_columns(const double* z, const double* mu, double* H) const override {
    gaits::opt::hessian_columns<kHessianDirections>(f_, z, mu, n_nonlinear, H, n_nonlinear);
  }

 private:
  F f_;
};

// f = A z with constant A (dense M × N, row-major); no Hessian.
class LinearBlock final : public Block {
 public:
  LinearBlock(std::vector<int> v, std::vector<int> r, std::vector<double> a) : a_(std::move(a)) {
    vars = std::move(v);
    rows = std::move(r);
  }
  void evaluate(const double* z, double* f, double* J) const override {
    const int n = static_cast<int>(vars.size()), m = static_cast<int>(rows.size());
    for (int r = 0; r < m; ++r) {
      double s = 0.0;
      for (int c = 0; c < n; ++c) s += a_[r * n + c] * z[c];
      f[r] = s;
      if (J != nullptr) {
        for (int c = 0; c < n; ++c) J[r * n + c] = a_[r * n + c];
      }
    }
  }

 private:
  std::vector<double> a_;
};

// The assembled NLP: variables with bounds, rows with bounds, blocks, and a separable quadratic
// objective ½ Σ w_i (z_i)² (w ≥ 0) — the gait objective is of this form.
class BlockNlp {
 public:
  int num_vars = 0;
  int num_rows = 0;
  std::vector<double> x_lo, x_hi, x0;
  std::vector<double> g_lo, g_hi;
  std::vector<double> objective_weight;  // per variable, objective = ½ Σ w z²
  // IPOPT user scaling (x̃ = s_x x, g̃ = s_g g): 1 / the typical magnitude of a variable or row, so
  // that forces [N], torques [N·m] and accelerations enter the KKT system with comparable size.
  std::vector<double> var_scale, row_scale;
  std::vector<std::unique_ptr<Block>> blocks;

  int add_vars(int n, double lo, double hi, double init, double scale = 1.0) {
    const int first = num_vars;
    num_vars += n;
    x_lo.resize(num_vars, lo);
    x_hi.resize(num_vars, hi);
    x0.resize(num_vars, init);
    objective_weight.resize(num_vars, 0.0);
    var_scale.resize(num_vars, scale);
    return first;
  }
  int add_rows(int n, double lo, double hi, const std::string& label = "", double scale = 1.0) {
    const int first = num_rows;
    num_rows += n;
    g_lo.resize(num_rows, lo);
    g_hi.resize(num_rows, hi);
    row_scale.resize(num_rows, scale);
    for (int i = 0; i < n; ++i) row_label.push_back(label + "[" + std::to_string(i) + "]");
    return first;
  }
  std::vector<std::string> row_label;  // for diagnostics
  void add_block(std::unique_ptr<Block> b) { blocks.push_back(std::move(b)); }

  // Builds the de-duplicated Jacobian and Hessian structures and each block's scatter map.
  void finalize();

  double objective(const double* x) const;
  void objective_gradient(const double* x, double* grad) const;
  void constraints(const double* x, double* g) const;
  void jacobian_values(const double* x, double* values) const;
  // Lower triangle of σ ∇²f + Σ μ ∇²g.
  void hessian_values(const double* x, double sigma, const double* mu, double* values) const;

  std::vector<int> jac_row, jac_col;    // triplets
  std::vector<int> hess_row, hess_col;  // triplets, row ≥ col
  std::vector<int> objective_hess_index;  // per variable with w > 0, else −1

  // Counters for the benchmark (seconds spent inside function evaluations).
  mutable double eval_seconds = 0.0;
  mutable long eval_calls = 0;

 private:
  std::vector<std::vector<int>> block_jac_index_;   // per block, M × N (−1: structurally zero)
  std::vector<std::vector<int>> block_hess_index_;  // per block, N × n_nonlinear (−1: zero/upper/dup)
};

}  // namespace gaits::opt
