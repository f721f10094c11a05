#include "gaits/optimizer/active_rank.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gaits::opt {

ActiveRankReport active_constraint_rank(const BlockNlp& nlp, const std::vector<double>& z, double active_tol,
                                        double rank_threshold) {
  ActiveRankReport r;
  const int n = nlp.num_vars;
  r.num_vars = n;
  std::vector<double> g(static_cast<size_t>(nlp.num_rows));
  nlp.constraints(z.data(), g.data());
  std::vector<double> jac(nlp.jac_row.size());
  nlp.jacobian_values(z.data(), jac.data());

  std::vector<int> column_of_row(static_cast<size_t>(nlp.num_rows), -1);
  std::vector<std::string> labels;
  for (int i = 0; i < nlp.num_rows; ++i) {
    const size_t k = static_cast<size_t>(i);
    const double tol = active_tol * std::max(1.0, std::fabs(g[k]));
    const bool active = nlp.g_lo[k] == nlp.g_hi[k] || std::fabs(g[k] - nlp.g_lo[k]) <= tol ||
                        std::fabs(g[k] - nlp.g_hi[k]) <= tol;
    if (!active) continue;
    column_of_row[k] = static_cast<int>(labels.size());
    labels.push_back(nlp.row_label[k]);
  }
  const int rows_active = static_cast<int>(labels.size());
  std::vector<int> bound_vars;
  for (int j = 0; j < n; ++j) {
    const size_t k = static_cast<size_t>(j);
    const bool at_lo = std::fabs(z[k] - nlp.x_lo[k]) <= active_tol * std::max(1.0, std::fabs(nlp.x_lo[k]));
    const bool at_hi = std::fabs(z[k] - nlp.x_hi[k]) <= active_tol * std::max(1.0, std::fabs(nlp.x_hi[k]));
    if (!at_lo && !at_hi) continue;
    bound_vars.push_back(j);
    labels.push_back("bound of variable " + std::to_string(j));
  }
  const int m = static_cast<int>(labels.size());
  r.num_active = m;

  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, m);  // column c: scaled gradient of active item c
  for (size_t e = 0; e < jac.size(); ++e) {
    const int row = nlp.jac_row[e], col = nlp.jac_col[e];
    const int c = column_of_row[static_cast<size_t>(row)];
    if (c < 0) continue;
    A(col, c) += jac[e] * nlp.row_scale[static_cast<size_t>(row)] / nlp.var_scale[static_cast<size_t>(col)];
  }
  for (size_t b = 0; b < bound_vars.size(); ++b) A(bound_vars[b], rows_active + static_cast<int>(b)) = 1.0;

  Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(A);
  qr.setThreshold(rank_threshold);
  r.rank = static_cast<int>(qr.rank());
  const Eigen::VectorXd diag = qr.matrixQR().diagonal().cwiseAbs();
  r.largest_pivot = diag.size() > 0 ? diag(0) : 0.0;
  const auto& perm = qr.colsPermutation().indices();
  // A P = Q R: a column beyond the rank is Σ_j w_j (basis column j) with R11 w = R12's column.
  const auto R11 = qr.matrixQR().topLeftCorner(r.rank, r.rank).triangularView<Eigen::Upper>();
  for (int i = r.rank; i < m; ++i) {
    r.dependent.push_back(labels[static_cast<size_t>(perm(i))]);
    const Eigen::VectorXd w = R11.solve(qr.matrixQR().col(i).head(r.rank));
    std::vector<int> order(static_cast<size_t>(r.rank));
    for (int j = 0; j < r.rank; ++j) order[static_cast<size_t>(j)] = j;
    std::sort(order.begin(), order.end(), [&](int a, int b) { return std::fabs(w(a)) > std::fabs(w(b)); });
    std::vector<std::string> terms;
    const double w_max = r.rank > 0 ? std::fabs(w(order[0])) : 0.0;
    for (int j = 0; j < std::min(r.rank, ActiveRankReport::kMaxTerms); ++j) {
      const int c = order[static_cast<size_t>(j)];
      if (!(std::fabs(w(c)) >= 1e-6 * w_max) || w_max == 0.0) break;
      char buf[32];
      std::snprintf(buf, sizeof buf, " (%+.3g)", w(c));
      terms.push_back(labels[static_cast<size_t>(perm(c))] + buf);
    }
    r.combination.push_back(terms);
  }
  for (int i = std::max(0, r.rank - 5); i < std::min<int>(static_cast<int>(diag.size()), r.rank + 5); ++i) {
    r.smallest_pivots.push_back(diag(i));
  }
  return r;
}

void print_active_rank(const ActiveRankReport& r, int max_labels) {
  std::printf("active constraints: %d (variables %d), numerical rank %d: %d dependent\n", r.num_active, r.num_vars,
              r.rank, r.num_active - r.rank);
  std::printf("  pivots around the cut (largest %.3e):", r.largest_pivot);
  for (double p : r.smallest_pivots) std::printf(" %.2e", p);
  std::printf("\n");
  const int shown = std::min<int>(max_labels, static_cast<int>(r.dependent.size()));
  for (int i = 0; i < shown; ++i) {
    std::printf("  dependent: %s =", r.dependent[static_cast<size_t>(i)].c_str());
    for (const std::string& t : r.combination[static_cast<size_t>(i)]) std::printf(" %s", t.c_str());
    std::printf("\n");
  }
  if (shown < static_cast<int>(r.dependent.size())) {
    std::printf("  ... %zu more\n", r.dependent.size() - static_cast<size_t>(shown));
  }
}

}  // namespace gaits::opt
