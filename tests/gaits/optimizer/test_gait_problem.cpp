// The two-step orbit of a lateral command (gaits/optimizer/gait_problem.hpp) against the one-step
// NLP it is built from: at z = [z₁, z₁] (both steps the same point z₁ of the one-step NLP) every
// row of the pair equals the one-step row it copies, except the base-y relabelling rows, which
// differ by each step's frame advance ∓v_y T exactly (closed form), and the lateral gauge, which
// holds. Also the per-step extract / warm-start round trip (no solve: structure only), and that
// the NLP states each fact once (GaitProblemRows: the active constraints' gradients at small-grid
// optima are independent, LICQ).
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "gaits/optimizer/active_rank.hpp"
#include "gaits/optimizer/gait_problem.hpp"
#include "gaits/optimizer/ipopt_solver.hpp"
#include "tests/support/test_harness_plugins.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using gaits::opt::CassieModelKind;
using gaits::opt::GaitProblem;
using gaits::opt::GaitSettings;

constexpr double kVx_mps = 0.1, kVy_mps = 0.05;

GaitSettings small_grid(double vy_mps) {
  GaitSettings st = gaits::opt::default_gait_settings(CassieModelKind::kSimple);
  st.ds_intervals = 2;
  st.ss_intervals = 2;
  // Without the touchdown rows: at SS 2 (and 3) the landing from the clearance nodes cannot meet
  // them (SS 2: 0.1 m in the last 0.2 s is −0.5 m/s, beyond the mean-rate bound; SS 3 did not
  // converge in 1000 iterations). Their independence on the real grid is make gait-selftest's
  // `gait-opt --model simple --rank`.
  st.touchdown_bounds = false;
  st.vx_mps = kVx_mps;
  st.vy_mps = vy_mps;
  return st;
}

// The first row whose label starts with `prefix` (−1 if none).
int first_row(const gaits::opt::BlockNlp& nlp, const std::string& prefix) {
  for (int r = 0; r < nlp.num_rows; ++r) {
    if (nlp.row_label[static_cast<size_t>(r)].rfind(prefix, 0) == 0) return r;
  }
  return -1;
}

}  // namespace

TEST_GROUP(GaitProblemPair){};

TEST(GaitProblemPair, IsTwoCopiesOfTheStepClosedIntoEachOtherWithTheLateralAdvance) {
  test_support::ScopedAllowEigenHeap allow;
  using Problem = GaitProblem<CassieModelKind::kSimple>;
  Problem one(small_grid(0.0));
  Problem pair(small_grid(kVy_mps));
  gaits::opt::BlockNlp& n1 = one.nlp();
  gaits::opt::BlockNlp& n2 = pair.nlp();
  constexpr int nv = Problem::kNv;
  LONGS_EQUAL(1, static_cast<long>(one.steps.size()));
  LONGS_EQUAL(2, static_cast<long>(pair.steps.size()));
  LONGS_EQUAL(2 * n1.num_vars, n2.num_vars);
  // Each step's rows, then the closures (impact nv + relabel kRelabelRows each), then the lateral
  // gauge.
  constexpr int relabel_rows = Problem::kRelabelRows;
  LONGS_EQUAL(nv - 1, relabel_rows);  // the simple model's right tarsus follows from its loop
  const int step_rows = n1.num_rows - nv - relabel_rows;
  LONGS_EQUAL(2 * n1.num_rows + 1, n2.num_rows);
  LONGS_EQUAL(0, pair.steps[0].first_var);
  LONGS_EQUAL(n1.num_vars, pair.steps[1].first_var);
  DOUBLES_EQUAL(kVy_mps, pair.steps[0].vy_mps, 0.0);
  DOUBLES_EQUAL(-kVy_mps, pair.steps[1].vy_mps, 0.0);

  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> z1 = n1.x0;
  for (double& zi : z1) zi += 0.02 * u(rng);
  std::vector<double> z2(z1);
  z2.insert(z2.end(), z1.begin(), z1.end());
  std::vector<double> g1(static_cast<size_t>(n1.num_rows)), g2(static_cast<size_t>(n2.num_rows));
  n1.constraints(z1.data(), g1.data());
  n2.constraints(z2.data(), g2.data());

  for (int s = 0; s < 2; ++s) {
    for (int r = 0; r < step_rows; ++r) {
      const size_t r2 = static_cast<size_t>(s * step_rows + r);
      STRCMP_EQUAL(n1.row_label[static_cast<size_t>(r)].c_str(), n2.row_label[r2].c_str());
      DOUBLES_EQUAL(g1[static_cast<size_t>(r)], g2[r2], 0.0);
    }
  }
  const double T = z1[static_cast<size_t>(one.steps[0].t_ds)] + z1[static_cast<size_t>(one.steps[0].t_ss)];
  const int impact1 = first_row(n1, "impact"), relabel1 = first_row(n1, "relabel");
  const char* closures[2][2] = {{"impact A->B", "relabel A->B"}, {"impact B->A", "relabel B->A"}};
  for (int c = 0; c < 2; ++c) {
    const int impact2 = first_row(n2, closures[c][0]), relabel2 = first_row(n2, closures[c][1]);
    CHECK(impact2 >= 0 && relabel2 >= 0);
    for (int i = 0; i < nv; ++i) {
      DOUBLES_EQUAL(g1[static_cast<size_t>(impact1 + i)], g2[static_cast<size_t>(impact2 + i)], 0.0);
    }
    for (int i = 0; i < relabel_rows; ++i) {
      // Row 1 (base y): b0_y + e_end,y − v_y,e T_e; step A's v_y,e = +v_y, step B's −v_y.
      const double advance = i == 1 ? (c == 0 ? -kVy_mps : kVy_mps) * T : 0.0;
      DOUBLES_EQUAL(g1[static_cast<size_t>(relabel1 + i)] + advance, g2[static_cast<size_t>(relabel2 + i)], 1e-15);
    }
  }
  // y_A0 − y_B0 = 0 at two equal steps.
  DOUBLES_EQUAL(0.0, g2[static_cast<size_t>(first_row(n2, "pair gauge"))], 0.0);
}

TEST(GaitProblemPair, ExtractsAndWarmStartsEachStepFromItsOwnBlock) {
  test_support::ScopedAllowEigenHeap allow;
  using Problem = GaitProblem<CassieModelKind::kSimple>;
  Problem pair(small_grid(kVy_mps));
  gaits::opt::BlockNlp& n2 = pair.nlp();
  std::vector<double> z(static_cast<size_t>(n2.num_vars));
  for (size_t i = 0; i < z.size(); ++i) z[i] = 1e-3 * static_cast<double>(i);
  gaits::opt::GaitSolution a, b;
  pair.extract(z, a, 0);
  pair.extract(z, b, 1);
  LONGS_EQUAL(pair.steps[1].num_vars, static_cast<long>(b.z.size()));
  DOUBLES_EQUAL(z[static_cast<size_t>(pair.steps[1].first_var)], b.z.front(), 0.0);
  DOUBLES_EQUAL(kVy_mps, a.vy_mps, 0.0);
  DOUBLES_EQUAL(-kVy_mps, b.vy_mps, 0.0);
  DOUBLES_EQUAL(-kVy_mps, b.settings.vy_mps, 0.0);
  // Step B's solution warms step A of another pair (and vice versa): each lands in its own block.
  Problem other(small_grid(kVy_mps));
  other.warm_start(b, 0);
  other.warm_start(a, 1);
  for (int i = 0; i < pair.steps[0].num_vars; ++i) {
    DOUBLES_EQUAL(b.z[static_cast<size_t>(i)], other.nlp().x0[static_cast<size_t>(i)], 0.0);
    DOUBLES_EQUAL(a.z[static_cast<size_t>(i)], other.nlp().x0[static_cast<size_t>(pair.steps[1].first_var + i)], 0.0);
  }
}

// Lateral foot placement: the opening step (A, v_y > 0) may land its foot wider by the lateral
// offset, so only its step-width row's upper bound moves out, by 2 v_y (T_ss + T_ds,hi); the
// closing step (B) keeps the one-step band [lo, hi].
TEST(GaitProblemPair, OnlyTheOpeningStepWidthBoundMovesOutByTheLateralOffset) {
  test_support::ScopedAllowEigenHeap allow;
  using Problem = GaitProblem<CassieModelKind::kSimple>;
  const GaitSettings st = small_grid(kVy_mps);
  Problem one(small_grid(0.0));
  Problem pair(st);
  // The step-width row: the last "ds start" row from the step's first row on.
  auto width_row = [](const gaits::opt::BlockNlp& nlp, int from) {
    auto is_start = [&nlp](int r) { return nlp.row_label[static_cast<size_t>(r)].rfind("ds start[", 0) == 0; };
    int r = from;
    while (r < nlp.num_rows && !is_start(r)) ++r;
    while (r + 1 < nlp.num_rows && is_start(r + 1)) ++r;
    return r;
  };
  const int w1 = width_row(one.nlp(), one.steps[0].first_row);
  const int wa = width_row(pair.nlp(), pair.steps[0].first_row);
  const int wb = width_row(pair.nlp(), pair.steps[1].first_row);
  CHECK(wa < pair.steps[1].first_row && wb < pair.steps[1].first_row + pair.steps[1].num_rows);
  STRCMP_EQUAL(one.nlp().row_label[static_cast<size_t>(w1)].c_str(), pair.nlp().row_label[static_cast<size_t>(wb)].c_str());
  DOUBLES_EQUAL(st.step_width_lo_m, one.nlp().g_lo[static_cast<size_t>(w1)], 0.0);
  DOUBLES_EQUAL(st.step_width_hi_m, one.nlp().g_hi[static_cast<size_t>(w1)], 0.0);
  DOUBLES_EQUAL(st.step_width_lo_m, pair.nlp().g_lo[static_cast<size_t>(wa)], 0.0);
  DOUBLES_EQUAL(st.step_width_hi_m + 2.0 * kVy_mps * (st.ss_duration_s + st.ds_duration_hi_s),
                pair.nlp().g_hi[static_cast<size_t>(wa)], 1e-15);
  DOUBLES_EQUAL(st.step_width_lo_m, pair.nlp().g_lo[static_cast<size_t>(wb)], 0.0);
  DOUBLES_EQUAL(st.step_width_hi_m, pair.nlp().g_hi[static_cast<size_t>(wb)], 0.0);
}

// The dual warm start: a one-step solution's multipliers (its step's variables and rows, and its
// closure's rows) fill each step of a pair in that step's own blocks; the pair's gauge starts at 0;
// a source without multipliers (or of another layout) gives no dual warm start at all.
TEST(GaitProblemPair, WarmsEachStepsMultipliersFromItsOwnRows) {
  test_support::ScopedAllowEigenHeap allow;
  using Problem = GaitProblem<CassieModelKind::kSimple>;
  Problem one(small_grid(0.0));
  Problem pair(small_grid(kVy_mps));
  const gaits::opt::BlockNlp& n1 = one.nlp();
  gaits::opt::SolveResult r;
  for (int i = 0; i < n1.num_vars; ++i) {
    r.bound_lo_mult.push_back(1.0 + i);
    r.bound_hi_mult.push_back(0.5 * i);
  }
  for (int i = 0; i < n1.num_rows; ++i) r.row_mult.push_back(-1.0 - i);
  gaits::opt::GaitSolution s;
  std::vector<double> z(n1.x0);
  one.extract(z, s, 0);
  one.extract_multipliers(r, s, 0);
  const gaits::opt::StepVars& S1 = one.steps[0];
  LONGS_EQUAL(S1.num_vars, static_cast<long>(s.bound_lo_mult.size()));
  LONGS_EQUAL(S1.num_rows, static_cast<long>(s.row_mult.size()));
  LONGS_EQUAL(S1.close_num_rows, static_cast<long>(s.close_row_mult.size()));
  LONGS_EQUAL(n1.num_rows, S1.num_rows + S1.close_num_rows);  // every row is a step's or its closure's

  gaits::opt::SolveResult duals;
  CHECK(pair.warm_start_multipliers({&s, &s}, duals));
  const gaits::opt::BlockNlp& n2 = pair.nlp();
  LONGS_EQUAL(n2.num_rows, static_cast<long>(duals.row_mult.size()));
  for (int step = 0; step < 2; ++step) {
    const gaits::opt::StepVars& S = pair.steps[static_cast<size_t>(step)];
    LONGS_EQUAL(S1.num_rows, S.num_rows);
    LONGS_EQUAL(S1.close_num_rows, S.close_num_rows);
    for (int i = 0; i < S.num_vars; ++i) {
      DOUBLES_EQUAL(r.bound_lo_mult[static_cast<size_t>(S1.first_var + i)],
                    duals.bound_lo_mult[static_cast<size_t>(S.first_var + i)], 0.0);
      DOUBLES_EQUAL(r.bound_hi_mult[static_cast<size_t>(S1.first_var + i)],
                    duals.bound_hi_mult[static_cast<size_t>(S.first_var + i)], 0.0);
    }
    for (int i = 0; i < S.num_rows; ++i) {
      DOUBLES_EQUAL(r.row_mult[static_cast<size_t>(S1.first_row + i)], duals.row_mult[static_cast<size_t>(S.first_row + i)],
                    0.0);
    }
    for (int i = 0; i < S.close_num_rows; ++i) {
      DOUBLES_EQUAL(r.row_mult[static_cast<size_t>(S1.close_first_row + i)],
                    duals.row_mult[static_cast<size_t>(S.close_first_row + i)], 0.0);
    }
  }
  DOUBLES_EQUAL(0.0, duals.row_mult[static_cast<size_t>(first_row(n2, "pair gauge"))], 0.0);
  gaits::opt::GaitSolution primal_only = s;
  primal_only.row_mult.clear();
  gaits::opt::SolveResult none;
  CHECK_FALSE(pair.warm_start_multipliers({&s, &primal_only}, none));
  CHECK_FALSE(pair.warm_start_multipliers({&s}, none));
  CHECK(none.row_mult.empty());
}

// LICQ by construction: rows that say what others already say make the active constraints'
// gradients dependent at every point where they hold, and IPOPT's last iterations then crawl on
// the multipliers' freedom (measured: 48 → 36 iterations on the simple model, full 52–78 → 39–46,
// when the three below were removed). Found with `gait-opt --rank`; these pin them down.
TEST_GROUP(GaitProblemRows){};

// At the optimum of the small grid, one step and the pair: before, the simple model's linear loop
// closures (carried from leg to leg by the relabelling twice) and the pelvis bounds at DS start
// (repeating those of SS end through the relabelling) were dependent here (`gait-opt --rank
// --ds 2 --ss 2`: 3 and 2 dependent).
TEST(GaitProblemRows, ActiveConstraintsAtTheOptimumAreIndependent) {
  test_support::ScopedAllowEigenHeap allow;
  gaits::opt::SolverOptions options;
  options.print_level = 0;
  for (const double vy_mps : {0.0, kVy_mps}) {
    GaitSettings st = small_grid(vy_mps);
    st.vx_mps = 0.0;
    GaitProblem<CassieModelKind::kSimple> p(st);
    const gaits::opt::SolveResult sol = gaits::opt::solve_with_ipopt(p.nlp(), options);
    CHECK_TEXT(sol.optimal, sol.status.c_str());
    const gaits::opt::ActiveRankReport r = gaits::opt::active_constraint_rank(p.nlp(), sol.z, 1e-6, 1e-9);
    CHECK(r.num_active > 0);
    if (!r.dependent.empty()) gaits::opt::print_active_rank(r, 5);
    CHECK_TEXT(r.dependent.empty(), r.dependent.empty() ? "" : r.dependent.front().c_str());
  }
}

// The lift (DS end): the trailing sole's whole wrench is fixed at zero and its friction rows are
// absent (with f_z = 0 they were four pairs of opposite active inequalities); the landing sole's
// height has no lower bound at the last SS node (the next DS's start row sets it to 0).
TEST(GaitProblemRows, TheLiftAndTheLandingAreEachSaidOnce) {
  test_support::ScopedAllowEigenHeap allow;
  const GaitSettings st = small_grid(0.0);
  GaitProblem<CassieModelKind::kSimple> p(st);
  const gaits::opt::BlockNlp& nlp = p.nlp();
  const gaits::opt::NodeVars& lift = p.steps[0].ds_nodes.back();
  for (int c = 5; c < 10; ++c) {
    DOUBLES_EQUAL(0.0, nlp.x_lo[static_cast<size_t>(lift.lambda + c)], 0.0);
    DOUBLES_EQUAL(0.0, nlp.x_hi[static_cast<size_t>(lift.lambda + c)], 0.0);
  }
  const std::string last_ds = "ds k" + std::to_string(st.ds_intervals);
  CHECK(first_row(nlp, "friction " + last_ds + " left") >= 0);
  LONGS_EQUAL(-1, first_row(nlp, "friction " + last_ds + " right"));
  CHECK(first_row(nlp, "friction ds k0 right") >= 0);
  const int landing = first_row(nlp, "swing k" + std::to_string(st.ss_intervals));
  const int lift_off = first_row(nlp, "swing k0");
  CHECK(landing >= 0 && lift_off >= 0);
  CHECK(nlp.g_lo[static_cast<size_t>(landing)] < -1e19);
  DOUBLES_EQUAL(0.0, nlp.g_lo[static_cast<size_t>(lift_off)], 0.0);
}
