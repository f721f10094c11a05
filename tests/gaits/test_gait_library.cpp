// gaits/gait_library.hpp: interpolate_gait against hand-computed blends (of a synthetic library
// with closed-form coefficients, and of the baked entries), its clamping and non-finite statuses,
// library validation; the baked library (gaits/gait_library_table.cpp): order, vx = 0, vy = 0,
// durations inside the NLP's bounds, continuity in vx of the Bézier start coefficients, flash size.
#include <cmath>
#include <cstring>
#include <limits>

#include "gaits/gait_library.hpp"
#include "gaits/gait_tables.hpp"

#include "CppUTest/TestHarness.h"

namespace {

using gaits::GaitInterpolationStatus;
using gaits::GaitLibrary;
using gaits::GaitLibraryEntry;
using gaits::kBezierCoefficients;
using gaits::kDsOutputs;
using gaits::kSsOutputs;

// A coefficient that is affine in vx with a per-slot slope, so the exact blend is known in closed
// form: c(vx, o, k) = 0.01 (o + 1) + 0.001 k + vx · (0.1 + 0.01 o − 0.003 k).
double synthetic(double vx, int o, int k) { return 0.01 * (o + 1) + 0.001 * k + vx * (0.1 + 0.01 * o - 0.003 * k); }

GaitLibraryEntry make_entry(double vx, double slope_break) {
  GaitLibraryEntry e{};
  e.vx_mps = vx;
  e.vy_mps = 0.0;
  e.ds_duration_s = 0.05 + 0.01 * vx;
  e.ss_duration_s = 0.4 + slope_break;
  for (int o = 0; o < kDsOutputs; ++o)
    for (int k = 0; k < kBezierCoefficients; ++k) e.alpha_ds[o][k] = synthetic(vx, o, k);
  for (int o = 0; o < kSsOutputs; ++o)
    for (int k = 0; k < kBezierCoefficients; ++k) e.alpha_ss[o][k] = -synthetic(vx, o + 10, k);
  return e;
}

// Grid −0.5, 0, 0.5, 1.5 (uneven, to catch a uniform-step assumption).
const GaitLibraryEntry kSynthetic[] = {make_entry(-0.5, 0.0), make_entry(0.0, 0.0), make_entry(0.5, 0.0),
                                       make_entry(1.5, 0.0)};
const GaitLibrary kSyntheticLibrary = {gaits::GaitModel::kSimple, 4, kSynthetic};

// Without vx = 0: the non-finite fallback must pick the smallest |vx| (here 0.3).
const GaitLibraryEntry kNoZero[] = {make_entry(-0.6, 0.0), make_entry(0.3, 0.0), make_entry(0.9, 0.0)};
const GaitLibrary kNoZeroLibrary = {gaits::GaitModel::kSimple, 3, kNoZero};

bool same_bits(const GaitLibraryEntry& a, const GaitLibraryEntry& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

GaitLibraryEntry poisoned() {
  GaitLibraryEntry e;
  std::memset(&e, 0x5a, sizeof e);
  return e;
}

// Checks every duration and coefficient of `out` against (1 − w) a + w b computed here.
void check_blend(const GaitLibraryEntry& a, const GaitLibraryEntry& b, double w, const GaitLibraryEntry& out,
                 double tol) {
  DOUBLES_EQUAL((1 - w) * a.ds_duration_s + w * b.ds_duration_s, out.ds_duration_s, tol);
  DOUBLES_EQUAL((1 - w) * a.ss_duration_s + w * b.ss_duration_s, out.ss_duration_s, tol);
  DOUBLES_EQUAL((1 - w) * a.vy_mps + w * b.vy_mps, out.vy_mps, tol);
  for (int o = 0; o < kDsOutputs; ++o)
    for (int k = 0; k < kBezierCoefficients; ++k)
      DOUBLES_EQUAL((1 - w) * a.alpha_ds[o][k] + w * b.alpha_ds[o][k], out.alpha_ds[o][k], tol);
  for (int o = 0; o < kSsOutputs; ++o)
    for (int k = 0; k < kBezierCoefficients; ++k)
      DOUBLES_EQUAL((1 - w) * a.alpha_ss[o][k] + w * b.alpha_ss[o][k], out.alpha_ss[o][k], tol);
}

const GaitLibraryEntry* baked_zero() {
  for (int i = 0; i < gaits::kGaitLibrary.num_entries; ++i)
    if (gaits::kGaitLibrary.entries[i].vx_mps == 0.0) return &gaits::kGaitLibrary.entries[i];
  return nullptr;
}

}  // namespace

TEST_GROUP(GaitLibrary){};

TEST(GaitLibrary, ReturnsTheGridEntryBitForBitAtEveryGridSpeed) {
  for (int i = 0; i < 4; ++i) {
    GaitLibraryEntry out = poisoned();
    CHECK(gaits::interpolate_gait(kSyntheticLibrary, kSynthetic[i].vx_mps, out) == GaitInterpolationStatus::kOk);
    CHECK(same_bits(kSynthetic[i], out));
  }
  const GaitLibrary& lib = gaits::kGaitLibrary;
  for (int i = 0; i < lib.num_entries; ++i) {
    GaitLibraryEntry out = poisoned();
    CHECK(gaits::interpolate_gait(lib, lib.entries[i].vx_mps, out) == GaitInterpolationStatus::kOk);
    CHECK(same_bits(lib.entries[i], out));
  }
}

TEST(GaitLibrary, MatchesTheClosedFormOfAnAffineSyntheticLibrary) {
  // Every coefficient of kSynthetic is affine in vx, so linear interpolation reproduces it exactly
  // (up to rounding) anywhere in the grid, including the uneven last interval.
  const double speeds[] = {-0.37, -0.25, 0.1, 0.25, 0.5 + 1e-9, 1.0, 1.49};
  for (double vx : speeds) {
    GaitLibraryEntry out = poisoned();
    CHECK(gaits::interpolate_gait(kSyntheticLibrary, vx, out) == GaitInterpolationStatus::kOk);
    DOUBLES_EQUAL(vx, out.vx_mps, 0.0);
    DOUBLES_EQUAL(0.05 + 0.01 * vx, out.ds_duration_s, 1e-15);
    DOUBLES_EQUAL(0.4, out.ss_duration_s, 1e-15);
    for (int o = 0; o < kDsOutputs; ++o)
      for (int k = 0; k < kBezierCoefficients; ++k) DOUBLES_EQUAL(synthetic(vx, o, k), out.alpha_ds[o][k], 1e-15);
    for (int o = 0; o < kSsOutputs; ++o)
      for (int k = 0; k < kBezierCoefficients; ++k) DOUBLES_EQUAL(-synthetic(vx, o + 10, k), out.alpha_ss[o][k], 1e-15);
  }
}

TEST(GaitLibrary, IsTheHandComputedBlendOfNeighbouringBakedEntries) {
  const GaitLibrary& lib = gaits::kGaitLibrary;
  CHECK(lib.num_entries >= 2);
  const double weights[] = {0.5, 0.25, 0.9};
  for (int i = 0; i + 1 < lib.num_entries; ++i) {
    const GaitLibraryEntry& a = lib.entries[i];
    const GaitLibraryEntry& b = lib.entries[i + 1];
    for (double w : weights) {
      const double vx = a.vx_mps + w * (b.vx_mps - a.vx_mps);
      const double w_exact = (vx - a.vx_mps) / (b.vx_mps - a.vx_mps);  // vx is rounded: blend at its own weight
      GaitLibraryEntry out = poisoned();
      CHECK(gaits::interpolate_gait(lib, vx, out) == GaitInterpolationStatus::kOk);
      DOUBLES_EQUAL(vx, out.vx_mps, 0.0);
      check_blend(a, b, w_exact, out, 1e-15);
    }
  }
}

TEST(GaitLibrary, ClampsBeyondTheGridAndSaysSo) {
  GaitLibraryEntry out = poisoned();
  CHECK(gaits::interpolate_gait(kSyntheticLibrary, -0.5000001, out) == GaitInterpolationStatus::kClampedLow);
  CHECK(same_bits(kSynthetic[0], out));
  out = poisoned();
  CHECK(gaits::interpolate_gait(kSyntheticLibrary, 7.0, out) == GaitInterpolationStatus::kClampedHigh);
  CHECK(same_bits(kSynthetic[3], out));
  const GaitLibrary& lib = gaits::kGaitLibrary;
  out = poisoned();
  CHECK(gaits::interpolate_gait(lib, lib.entries[0].vx_mps - 0.3, out) == GaitInterpolationStatus::kClampedLow);
  CHECK(same_bits(lib.entries[0], out));
  out = poisoned();
  CHECK(gaits::interpolate_gait(lib, lib.entries[lib.num_entries - 1].vx_mps + 0.3, out) ==
        GaitInterpolationStatus::kClampedHigh);
  CHECK(same_bits(lib.entries[lib.num_entries - 1], out));
}

TEST(GaitLibrary, RejectsNonFiniteCommandsWithTheStandingStillEntry) {
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                        -std::numeric_limits<double>::infinity()};
  const GaitLibraryEntry* zero = baked_zero();
  CHECK(zero != nullptr);
  for (double vx : bad) {
    GaitLibraryEntry out = poisoned();
    CHECK(gaits::interpolate_gait(gaits::kGaitLibrary, vx, out) == GaitInterpolationStatus::kNonFiniteCommand);
    CHECK(same_bits(*zero, out));
    out = poisoned();
    CHECK(gaits::interpolate_gait(kSyntheticLibrary, vx, out) == GaitInterpolationStatus::kNonFiniteCommand);
    CHECK(same_bits(kSynthetic[1], out));
    out = poisoned();
    CHECK(gaits::interpolate_gait(kNoZeroLibrary, vx, out) == GaitInterpolationStatus::kNonFiniteCommand);
    CHECK(same_bits(kNoZero[1], out));
  }
}

TEST(GaitLibrary, RejectsInvalidLibrariesAndLeavesTheOutputUntouched) {
  const GaitLibraryEntry unsorted[] = {make_entry(0.0, 0.0), make_entry(0.5, 0.0), make_entry(0.2, 0.0)};
  const GaitLibraryEntry repeated[] = {make_entry(0.0, 0.0), make_entry(0.0, 0.0)};
  GaitLibraryEntry nan_speed[] = {make_entry(0.0, 0.0), make_entry(0.5, 0.0)};
  nan_speed[1].vx_mps = std::numeric_limits<double>::quiet_NaN();
  const GaitLibrary bad[] = {
      {gaits::GaitModel::kSimple, 3, unsorted},
      {gaits::GaitModel::kSimple, 2, repeated},
      {gaits::GaitModel::kSimple, 2, nan_speed},
      {gaits::GaitModel::kSimple, 0, kSynthetic},
      {gaits::GaitModel::kSimple, -1, kSynthetic},
      {gaits::GaitModel::kSimple, gaits::kMaxGaitLibraryEntries + 1, kSynthetic},
      {gaits::GaitModel::kSimple, 2, nullptr},
  };
  for (const GaitLibrary& lib : bad) {
    CHECK_FALSE(gaits::gait_library_is_valid(lib));
    const GaitLibraryEntry before = poisoned();
    GaitLibraryEntry out = before;
    CHECK(gaits::interpolate_gait(lib, 0.1, out) == GaitInterpolationStatus::kInvalidLibrary);
    CHECK(same_bits(before, out));
  }
  CHECK(gaits::gait_library_is_valid(kSyntheticLibrary));
}

TEST(GaitLibrary, OneEntryLibraryReturnsItsEntryForEveryFiniteCommand) {
  const GaitLibrary one = {gaits::GaitModel::kSimple, 1, &kSynthetic[2]};
  GaitLibraryEntry out = poisoned();
  CHECK(gaits::interpolate_gait(one, 0.5, out) == GaitInterpolationStatus::kOk);
  CHECK(same_bits(kSynthetic[2], out));
  CHECK(gaits::interpolate_gait(one, 0.0, out) == GaitInterpolationStatus::kClampedLow);
  CHECK(same_bits(kSynthetic[2], out));
  CHECK(gaits::interpolate_gait(one, 0.7, out) == GaitInterpolationStatus::kClampedHigh);
  CHECK(same_bits(kSynthetic[2], out));
}

TEST(GaitLibrary, BakedLibraryIsSortedHasStandingStillAndNoLateralSpeed) {
  const GaitLibrary& lib = gaits::kGaitLibrary;
  CHECK(gaits::gait_library_is_valid(lib));
  CHECK(lib.model == gaits::GaitModel::kSimple);
  CHECK(baked_zero() != nullptr);
  for (int i = 0; i < lib.num_entries; ++i) {
    const GaitLibraryEntry& e = lib.entries[i];
    if (i > 0) CHECK(e.vx_mps > lib.entries[i - 1].vx_mps);
    DOUBLES_EQUAL(0.0, e.vy_mps, 0.0);
    // GaitSettings: T_ss fixed at 0.40 s, T_ds free in [0.03, 0.08] s (IPOPT may sit 1e-8 outside).
    DOUBLES_EQUAL(0.40, e.ss_duration_s, 1e-9);
    CHECK(e.ds_duration_s >= 0.03 - 1e-8 && e.ds_duration_s <= 0.08 + 1e-8);
  }
}

// The compact entries and the full tables (what the checker checks) come from the same solves:
// every entry must be its table's speed, durations and coefficients bit for bit.
TEST(GaitLibrary, EveryEntryIsItsCheckedTable) {
  const GaitLibrary& lib = gaits::kGaitLibrary;
  LONGS_EQUAL(lib.num_entries, gaits::kGaitLibraryPlans.num_tables);
  for (int i = 0; i < lib.num_entries; ++i) {
    const GaitLibraryEntry& e = lib.entries[i];
    const gaits::GaitTable& t = *gaits::kGaitLibraryPlans.tables[i];
    CHECK(t.model == lib.model);
    CHECK(same_bits(e.vx_mps, t.vx_mps) && same_bits(e.vy_mps, t.vy_mps));
    CHECK(same_bits(e.ds_duration_s, t.ds_duration_s) && same_bits(e.ss_duration_s, t.ss_duration_s));
    for (int o = 0; o < kDsOutputs; ++o)
      for (int k = 0; k < kBezierCoefficients; ++k) CHECK(same_bits(e.alpha_ds[o][k], t.alpha_ds[o][k]));
    for (int o = 0; o < kSsOutputs; ++o)
      for (int k = 0; k < kBezierCoefficients; ++k) CHECK(same_bits(e.alpha_ss[o][k], t.alpha_ss[o][k]));
  }
}

// The stepping-in-place gait is the simple library's vx = 0 entry (`make gaits` writes both from
// one solve: gait-library --stepping-table), and its plan is that very table; with
// EveryEntryIsItsCheckedTable, the entry the firmware blends at vx = 0 is the checked stepping gait.
TEST(GaitLibrary, SteppingSimpleGaitIsTheLibraryPlanAtZeroSpeed) {
  const GaitLibrary& lib = gaits::kGaitLibrary;
  CHECK(lib.model == gaits::GaitModel::kSimple);
  int at_zero = -1;
  for (int i = 0; i < lib.num_entries; ++i) {
    if (lib.entries[i].vx_mps == 0.0) at_zero = i;
  }
  CHECK(at_zero >= 0);
  CHECK(gaits::kGaitLibraryPlans.tables[at_zero] == &gaits::kGaitSteppingSimple);
}

TEST(GaitLibrary, BakedStartCoefficientsAreContinuousInVx) {
  // α_·[0] is the output at the start of each domain. Between neighbouring solved speeds it must
  // change by a physically small amount, or the blend of the two is not near an orbit (and a warm
  // start jumped to another branch). Measured on the baked simple-model grid (0 … 0.4 m/s, step
  // 0.2), largest change between neighbours, per 0.2 m/s:
  //   forward offsets (DS row 0, SS rows 0, 4)    0.0568 m  (swing row 4, 0.2 → 0.4)
  //   lateral, vertical (DS 1–2, SS 1–2, 5–6)     0.0004 m
  //   angles (DS rows 3–5, SS rows 3, 7)          0.0255 rad (stance hip yaw, 0 → 0.2)
  //   swing sole pitch sine (SS row 8)            1.4e-4;   T_ds 3e-12 s (at its 0.03 s bound)
  // (−0.2 m/s is not in the grid because its DS pelvis pitch starts 0.11 rad from vx = 0's:
  // gaits/optimizer/apps/gait-library.cpp.)
  // Bounds, with margin and why: forward 0.075 m — the step length changes by Δv_x (T_ds + T_ss)
  // ≈ 0.2 · 0.43 = 0.086 m per 0.2 m/s, which the stance and swing offsets share, so neither may
  // move by the whole of it; lateral/vertical 0.01 m — step width and pelvis height do not depend on
  // v_x; angles 0.1 rad — the torso pitch band is [−0.05, 0.10] rad, a larger change would cross
  // most of it; sole pitch 0.01; T_ds 0.01 s (its band is 0.05 s wide).
  const GaitLibrary& lib = gaits::kGaitLibrary;
  double worst_fwd_m = 0, worst_lat_vert_m = 0, worst_ang_rad = 0, worst_pitch = 0, worst_tds_s = 0;
  for (int i = 0; i + 1 < lib.num_entries; ++i) {
    const GaitLibraryEntry& a = lib.entries[i];
    const GaitLibraryEntry& b = lib.entries[i + 1];
    const double per_step = 0.2 / (b.vx_mps - a.vx_mps);  // bounds are stated per 0.2 m/s of command
    for (int o = 0; o < kDsOutputs; ++o) {
      const double d = std::fabs(b.alpha_ds[o][0] - a.alpha_ds[o][0]) * per_step;
      if (o == 0) worst_fwd_m = std::fmax(worst_fwd_m, d);
      else if (o < 3) worst_lat_vert_m = std::fmax(worst_lat_vert_m, d);
      else worst_ang_rad = std::fmax(worst_ang_rad, d);
    }
    for (int o = 0; o < kSsOutputs; ++o) {
      const double d = std::fabs(b.alpha_ss[o][0] - a.alpha_ss[o][0]) * per_step;
      if (o == 0 || o == 4) worst_fwd_m = std::fmax(worst_fwd_m, d);
      else if (o == 1 || o == 2 || o == 5 || o == 6) worst_lat_vert_m = std::fmax(worst_lat_vert_m, d);
      else if (o == 8) worst_pitch = std::fmax(worst_pitch, d);
      else worst_ang_rad = std::fmax(worst_ang_rad, d);
    }
    worst_tds_s = std::fmax(worst_tds_s, std::fabs(b.ds_duration_s - a.ds_duration_s) * per_step);
    // Faster forward ⇒ the landing (stance) foot further ahead of the COM and the lifting (swing)
    // foot further behind it: the forward offsets are monotone in v_x.
    CHECK(b.alpha_ds[0][0] < a.alpha_ds[0][0]);
    CHECK(b.alpha_ss[0][0] < a.alpha_ss[0][0]);
    CHECK(b.alpha_ss[4][0] > a.alpha_ss[4][0]);
  }
  UT_PRINT(StringFromFormat("worst change of start coefficients per 0.2 m/s: forward %.4g m, lateral/vertical "
                            "%.4g m, angle %.4g rad, sole pitch %.4g, T_ds %.4g s",
                            worst_fwd_m, worst_lat_vert_m, worst_ang_rad, worst_pitch, worst_tds_s)
               .asCharString());
  CHECK(worst_fwd_m < 0.075);
  CHECK(worst_lat_vert_m < 0.01);
  CHECK(worst_ang_rad < 0.1);
  CHECK(worst_pitch < 0.01);
  CHECK(worst_tds_s < 0.01);
}

TEST(GaitLibrary, FitsItsFlashBudget) {
  // 4 doubles + (6 + 9) × 7 Bézier coefficients = 109 doubles.
  LONGS_EQUAL(109 * 8, sizeof(GaitLibraryEntry));
  CHECK(sizeof(GaitLibraryEntry) * 10 < sizeof(gaits::GaitTable));
  const std::size_t bytes = gaits::gait_library_flash_bytes(gaits::kGaitLibrary.num_entries);
  LONGS_EQUAL(gaits::kGaitLibrary.num_entries * 872 + sizeof(GaitLibrary), bytes);
  CHECK(bytes <= gaits::kGaitLibraryFlashBudget_bytes);
  CHECK(gaits::kGaitLibraryFlashBudget_bytes <= 2048u * 1024u);  // linker/cortex_m7_mps2_an500.ld FLASH
}
