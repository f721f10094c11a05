#include "gaits/optimizer/nlp_blocks.hpp"

#include <chrono>
#include <random>

namespace gaits::opt {

namespace {
struct Timer {
  double& acc;
  long& calls;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  Timer(double& a, long& c) : acc(a), calls(c) {}
  ~Timer() {
    acc += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++calls;
  }
};
}  // namespace

void BlockNlp::finalize() {
  std::map<std::pair<int, int>, int> jac, hess;
  auto jac_slot = [&](int r, int c) {
    auto it = jac.find({r, c});
    if (it != jac.end()) return it->second;
    const int k = static_cast<int>(jac_row.size());
    jac.emplace(std::make_pair(r, c), k);
    jac_row.push_back(r);
    jac_col.push_back(c);
    return k;
  };
  auto hess_slot = [&](int r, int c) {
    if (r < c) std::swap(r, c);
    auto it = hess.find({r, c});
    if (it != hess.end()) return it->second;
    const int k = static_cast<int>(hess_row.size());
    hess.emplace(std::make_pair(r, c), k);
    hess_row.push_back(r);
    hess_col.push_back(c);
    return k;
  };
  objective_hess_index.assign(num_vars, -1);
  for (int i = 0; i < num_vars; ++i) {
    if (objective_weight[i] > 0.0) objective_hess_index[i] = hess_slot(i, i);
  }
  block_jac_index_.clear();
  block_hess_index_.clear();
  std::mt19937_64 rng(20190516);  // fixed seed: the structure (and so IPOPT's run) is deterministic
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<double> z, f, J;
  for (const auto& b : blocks) {
    const int n = static_cast<int>(b->vars.size()), m = static_cast<int>(b->rows.size());
    std::vector<char> used(static_cast<size_t>(m * n), 0);
    z.resize(static_cast<size_t>(n));
    f.resize(static_cast<size_t>(m));
    J.resize(static_cast<size_t>(m * n));
    for (int probe = 0; probe < kSparsityProbes; ++probe) {
      for (int i = 0; i < n; ++i) {
        const double v = x0[static_cast<size_t>(b->vars[i])];
        z[static_cast<size_t>(i)] = v + 0.05 * (1.0 + std::fabs(v)) * unit(rng);
      }
      b->evaluate(z.data(), f.data(), J.data());
      for (int e = 0; e < m * n; ++e) used[static_cast<size_t>(e)] |= J[static_cast<size_t>(e)] != 0.0;
    }
    std::vector<int> ji(static_cast<size_t>(m * n), -1);
    for (int r = 0; r < m; ++r) {
      for (int c = 0; c < n; ++c) {
        if (used[static_cast<size_t>(r * n + c)]) ji[static_cast<size_t>(r * n + c)] = jac_slot(b->rows[r], b->vars[c]);
      }
    }
    block_jac_index_.push_back(std::move(ji));
    const int nl = b->n_nonlinear;
    std::vector<int> hi(static_cast<size_t>(n * nl), -1);
    for (int j = 0; j < nl; ++j) {
      for (int a = 0; a < n; ++a) {
        if (a < nl && a < j) continue;  // pair (a, j) with a < j handled as (j, a)
        bool coupled = false;
        for (int r = 0; r < m && !coupled; ++r) {
          coupled = used[static_cast<size_t>(r * n + a)] && used[static_cast<size_t>(r * n + j)];
        }
        if (coupled) hi[static_cast<size_t>(a * nl + j)] = hess_slot(b->vars[a], b->vars[j]);
      }
    }
    block_hess_index_.push_back(std::move(hi));
  }
}

double BlockNlp::objective(const double* x) const {
  double f = 0.0;
  for (int i = 0; i < num_vars; ++i) f += 0.5 * objective_weight[i] * x[i] * x[i];
  return f;
}

void BlockNlp::objective_gradient(const double* x, double* grad) const {
  for (int i = 0; i < num_vars; ++i) grad[i] = objective_weight[i] * x[i];
}

void BlockNlp::constraints(const double* x, double* g) const {
  Timer t(eval_seconds, eval_calls);
  std::fill(g, g + num_rows, 0.0);
  std::vector<double> z, f;
  for (const auto& b : blocks) {
    const size_t n = b->vars.size(), m = b->rows.size();
    z.resize(n);
    f.resize(m);
    for (size_t i = 0; i < n; ++i) z[i] = x[b->vars[i]];
    b->evaluate(z.data(), f.data(), nullptr);
    for (size_t r = 0; r < m; ++r) g[b->rows[r]] += f[r];
  }
}

void BlockNlp::jacobian_values(const double* x, double* values) const {
  Timer t(eval_seconds, eval_calls);
  std::fill(values, values + jac_row.size(), 0.0);
  std::vector<double> z, f, J;
  for (size_t k = 0; k < blocks.size(); ++k) {
    const Block& b = *blocks[k];
    const size_t n = b.vars.size(), m = b.rows.size();
    z.resize(n);
    f.resize(m);
    J.resize(m * n);
    for (size_t i = 0; i < n; ++i) z[i] = x[b.vars[i]];
    b.evaluate(z.data(), f.data(), J.data());
    const std::vector<int>& idx = block_jac_index_[k];
    for (size_t e = 0; e < m * n; ++e) {
      if (idx[e] >= 0) values[idx[e]] += J[e];
    }
  }
}

void Block::hessian_columns(const double* z_in, const double* mu, double* H) const {
  const int n = static_cast<int>(vars.size()), m = static_cast<int>(rows.size()), nl = n_nonlinear;
  std::vector<double> z(z_in, z_in + n), f(m), J(static_cast<size_t>(m * n)), gp(n), gm(n);
  auto gradient = [&](std::vector<double>& g) {
    evaluate(z.data(), f.data(), J.data());
    for (int c = 0; c < n; ++c) {
      double s = 0.0;
      for (int r = 0; r < m; ++r) s += mu[r] * J[r * n + c];
      g[c] = s;
    }
  };
  for (int j = 0; j < nl; ++j) {
    const double zj = z[j];
    const double eps = kHessianStep * std::max(1.0, std::fabs(zj));
    z[j] = zj + eps;
    gradient(gp);
    z[j] = zj - eps;
    gradient(gm);
    z[j] = zj;
    for (int a = 0; a < n; ++a) H[a * nl + j] = (gp[a] - gm[a]) / (2.0 * eps);
  }
}

void BlockNlp::hessian_values(const double* x, double sigma, const double* mu, double* values) const {
  Timer t(eval_seconds, eval_calls);
  std::fill(values, values + hess_row.size(), 0.0);
  for (int i = 0; i < num_vars; ++i) {
    if (objective_hess_index[i] >= 0) values[objective_hess_index[i]] += sigma * objective_weight[i];
  }
  std::vector<double> z, mu_b, H;
  for (size_t k = 0; k < blocks.size(); ++k) {
    const Block& b = *blocks[k];
    const int nl = b.n_nonlinear;
    if (nl == 0) continue;
    const int n = static_cast<int>(b.vars.size()), m = static_cast<int>(b.rows.size());
    bool any = false;
    mu_b.resize(m);
    for (int r = 0; r < m; ++r) {
      mu_b[r] = mu[b.rows[r]];
      any = any || mu_b[r] != 0.0;
    }
    if (!any) continue;
    z.resize(n);
    for (int i = 0; i < n; ++i) z[i] = x[b.vars[i]];
    H.assign(static_cast<size_t>(n * nl), 0.0);
    b.hessian_columns(z.data(), mu_b.data(), H.data());
    const std::vector<int>& idx = block_hess_index_[k];
    for (int j = 0; j < nl; ++j) {
      for (int a = 0; a < n; ++a) {
        const int slot = idx[a * nl + j];
        if (slot < 0) continue;
        const double v = a < nl ? 0.5 * (H[a * nl + j] + H[j * nl + a]) : H[a * nl + j];
        values[slot] += v;
      }
    }
  }
}

}  // namespace gaits::opt
