// gait-opt --rank (gaits/optimizer/active_rank.hpp) on NLPs whose active set is known by hand.
#include <memory>
#include <string>

#include "gaits/optimizer/active_rank.hpp"
#include "tests/support/test_harness_plugins.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using gaits::opt::BlockNlp;
using gaits::opt::LinearBlock;

// Three variables at z = (0.5, 0.5, 0); x2 ≥ 0 is active. Rows:
//   "sum"    x0 + x1 = 1            (equality)
//   "twice"  2 x0 + 2 x1 = 2        (equality, dependent on "sum") — only if `dependent`
//   "order"  x0 − x1 ≤ 0            (active: 0)
//   "slack"  x0 + x2 ≤ 3            (inactive: 0.5)
std::unique_ptr<BlockNlp> make_nlp(bool dependent) {
  auto nlp = std::make_unique<BlockNlp>();
  nlp->add_vars(2, -10.0, 10.0, 0.5);
  nlp->add_vars(1, 0.0, 10.0, 0.0);
  const int sum = nlp->add_rows(1, 1.0, 1.0, "sum");
  nlp->add_block(std::make_unique<LinearBlock>(std::vector<int>{0, 1}, std::vector<int>{sum}, std::vector<double>{1, 1}));
  if (dependent) {
    const int twice = nlp->add_rows(1, 2.0, 2.0, "twice");
    nlp->add_block(
        std::make_unique<LinearBlock>(std::vector<int>{0, 1}, std::vector<int>{twice}, std::vector<double>{2, 2}));
  }
  const int order = nlp->add_rows(1, -1e20, 0.0, "order");
  nlp->add_block(std::make_unique<LinearBlock>(std::vector<int>{0, 1}, std::vector<int>{order}, std::vector<double>{1, -1}));
  const int slack = nlp->add_rows(1, -1e20, 3.0, "slack");
  nlp->add_block(std::make_unique<LinearBlock>(std::vector<int>{0, 2}, std::vector<int>{slack}, std::vector<double>{1, 1}));
  nlp->finalize();
  return nlp;
}

const std::vector<double> kPoint = {0.5, 0.5, 0.0};

}  // namespace

TEST_GROUP(ActiveRank){};

// The rank factorisation is host-only code on dynamic Eigen matrices.
TEST(ActiveRank, FullRankActiveSetHasNoDependentRows) {
  test_support::ScopedAllowEigenHeap heap;
  const auto nlp = make_nlp(false);
  const gaits::opt::ActiveRankReport r = gaits::opt::active_constraint_rank(*nlp, kPoint, 1e-9, 1e-9);
  CHECK_EQUAL(3, r.num_vars);
  CHECK_EQUAL(3, r.num_active);  // sum, order, the bound of x2; not slack
  CHECK_EQUAL(3, r.rank);
  CHECK(r.dependent.empty());
}

TEST(ActiveRank, ARowThatRepeatsAnotherIsReportedDependent) {
  test_support::ScopedAllowEigenHeap heap;
  const auto nlp = make_nlp(true);
  const gaits::opt::ActiveRankReport r = gaits::opt::active_constraint_rank(*nlp, kPoint, 1e-9, 1e-9);
  CHECK_EQUAL(4, r.num_active);
  CHECK_EQUAL(3, r.rank);
  CHECK_EQUAL(1, static_cast<int>(r.dependent.size()));
  CHECK_TEXT(r.dependent[0] == "sum[0]" || r.dependent[0] == "twice[0]", r.dependent[0].c_str());
  // ... as the combination of the basis it is: twice = 2 sum, or sum = 0.5 twice.
  LONGS_EQUAL(1, static_cast<long>(r.combination.size()));
  LONGS_EQUAL(1, static_cast<long>(r.combination[0].size()));
  const std::string expected = r.dependent[0] == "twice[0]" ? "sum[0] (+2)" : "twice[0] (+0.5)";
  STRCMP_EQUAL(expected.c_str(), r.combination[0][0].c_str());
}
