#pragma once
// Rank of the active constraints at a point (host-only diagnostic, `gait-opt --rank`).
//
// IPOPT's multipliers blow up, and its inertia correction with them, when the gradients of the
// active constraints are (nearly) linearly dependent (LICQ fails): equality rows, inequality rows
// within `active_tol` of a bound, and variable bounds within `active_tol` (relative). The gradients
// are taken in IPOPT's user-scaled space (row_scale ∂g/∂x / var_scale) and factorised by a
// column-pivoted QR of their n × m matrix; columns the pivoting leaves beyond the numerical rank
// are combinations of the earlier ones, i.e. dependent rows of the NLP.
#include <string>
#include <vector>

#include "gaits/optimizer/nlp_blocks.hpp"

namespace gaits::opt {

struct ActiveRankReport {
  int num_vars = 0;
  int num_active = 0;  // active rows + active variable bounds
  int rank = 0;
  std::vector<std::string> dependent;  // labels of the num_active − rank items beyond the rank (pivot order)
  // Per dependent item: the items of the rank's basis it is a combination of, largest weight first
  // (at most kMaxTerms, weights |w| ≥ 1e-6 of the largest), as "label (weight)".
  static constexpr int kMaxTerms = 8;
  std::vector<std::vector<std::string>> combination;
  std::vector<double> smallest_pivots;  // |R_ii| around the rank cut, largest first
  double largest_pivot = 0.0;
};

ActiveRankReport active_constraint_rank(const BlockNlp& nlp, const std::vector<double>& z, double active_tol,
                                        double rank_threshold);

void print_active_rank(const ActiveRankReport& r, int max_labels);

}  // namespace gaits::opt
