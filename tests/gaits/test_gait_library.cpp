// gaits/gait_library.hpp: interpolate_gait against closed forms (synthetic 2-D, 1 × N and N × 1
// grids whose coefficients are bilinear in (v_x, v_y)) and hand-computed blends of the baked
// entries, bit-for-bit grid points, per-axis clamping, non-finite commands, library validation
// (rectangular, increasing, symmetric v_y grid, bounded counts); the baked library
// (gaits/gait_library_{full,simple}_table.cpp, both), for any valid baked grid: validity, the (0, 0) entry and its plan,
// durations inside the NLP's bounds, entries equal to their checked tables, continuity of the Bézier
// start coefficients along every row (v_x) and every column (v_y), flash size.
#include <climits>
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

// A coefficient that is bilinear in (vx, vy) with per-slot slopes and a per-slot vx·vy term, so the
// exact bilinear blend is known in closed form (and a blend that is only piecewise affine, e.g. over
// triangles, would miss the vx·vy term):
//   c(vx, vy, o, k) = 0.01 (o + 1) + 0.001 k + vx (0.1 + 0.01 o − 0.003 k) + vy (−0.05 + 0.02 o + 0.004 k)
//                     + 0.03 (1 + 0.1 o) vx vy.
double synthetic(double vx, double vy, int o, int k) {
  return 0.01 * (o + 1) + 0.001 * k + vx * (0.1 + 0.01 * o - 0.003 * k) + vy * (-0.05 + 0.02 * o + 0.004 * k) +
         0.03 * (1 + 0.1 * o) * vx * vy;
}
double synthetic_ds_s(double vx, double vy) { return 0.05 + 0.01 * vx + 0.02 * vy + 0.005 * vx * vy; }
constexpr double kSyntheticSs_s = 0.4;

GaitLibraryEntry make_entry(double vx, double vy) {
  GaitLibraryEntry e{};
  e.vx_mps = vx;
  e.vy_mps = vy;
  e.ds_duration_s = synthetic_ds_s(vx, vy);
  e.ss_duration_s = kSyntheticSs_s;
  for (int o = 0; o < kDsOutputs; ++o)
    for (int k = 0; k < kBezierCoefficients; ++k) e.alpha_ds[o][k] = synthetic(vx, vy, o, k);
  for (int o = 0; o < kSsOutputs; ++o)
    for (int k = 0; k < kBezierCoefficients; ++k) e.alpha_ss[o][k] = -synthetic(vx, vy, o + 10, k);
  return e;
}

// Fills `out` with the nx × ny grid of synthetic entries, row iy = vy[iy], in the library's order.
void make_grid(const double* vx, int nx, const double* vy, int ny, GaitLibraryEntry* out) {
  for (int iy = 0; iy < ny; ++iy)
    for (int ix = 0; ix < nx; ++ix) out[iy * nx + ix] = make_entry(vx[ix], vy[iy]);
}

// 4 × 3: v_x −0.5, 0, 0.5, 1.5 (uneven, to catch a uniform-step assumption), v_y −0.2, 0, 0.2.
const double kGridVx[] = {-0.5, 0.0, 0.5, 1.5};
const double kGridVy[] = {-0.2, 0.0, 0.2};
constexpr int kNx = 4;
constexpr int kNy = 3;
GaitLibraryEntry g_synthetic[kNx * kNy];
const GaitLibrary kSyntheticLibrary = {gaits::GaitModel::kSimple, kNx, kNy, g_synthetic};
const GaitLibraryEntry& synthetic_at(int ix, int iy) { return g_synthetic[iy * kNx + ix]; }

// Without v_x = 0 (3 × 3, v_y −0.1, 0, 0.1): the non-finite fallback must pick (0.3, 0).
const double kNoZeroVx[] = {-0.6, 0.3, 0.9};
const double kNoZeroVy[] = {-0.1, 0.0, 0.1};
GaitLibraryEntry g_no_zero[9];
const GaitLibrary kNoZeroLibrary = {gaits::GaitModel::kSimple, 3, 3, g_no_zero};

// An even v_y grid (2 × 2, v_y ±0.15, no v_y = 0 row): the nearest entries to (0, 0) tie.
const double kEvenVx[] = {0.0, 0.4};
const double kEvenVy[] = {-0.15, 0.15};
GaitLibraryEntry g_even[4];
const GaitLibrary kEvenLibrary = {gaits::GaitModel::kSimple, 2, 2, g_even};

bool same_bits(const GaitLibraryEntry& a, const GaitLibraryEntry& b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

GaitLibraryEntry poisoned() {
  GaitLibraryEntry e;
  std::memset(&e, 0x5a, sizeof e);
  return e;
}

// Checks the speeds, every duration and coefficient of `out` against the closed form at (vx, vy).
void check_closed_form(double vx, double vy, const GaitLibraryEntry& out, double tol) {
  DOUBLES_EQUAL(vx, out.vx_mps, 0.0);
  DOUBLES_EQUAL(vy, out.vy_mps, 0.0);
  DOUBLES_EQUAL(synthetic_ds_s(vx, vy), out.ds_duration_s, tol);
  DOUBLES_EQUAL(kSyntheticSs_s, out.ss_duration_s, tol);
  for (int o = 0; o < kDsOutputs; ++o)
    for (int k = 0; k < kBezierCoefficients; ++k) DOUBLES_EQUAL(synthetic(vx, vy, o, k), out.alpha_ds[o][k], tol);
  for (int o = 0; o < kSsOutputs; ++o)
    for (int k = 0; k < kBezierCoefficients; ++k) DOUBLES_EQUAL(-synthetic(vx, vy, o + 10, k), out.alpha_ss[o][k], tol);
}

// (1 − wy) [(1 − wx) a00 + wx a10] + wy [(1 − wx) a01 + wx a11], computed here.
double bilinear(double a00, double a10, double a01, double a11, double wx, double wy) {
  return (1 - wy) * ((1 - wx) * a00 + wx * a10) + wy * ((1 - wx) * a01 + wx * a11);
}

// Checks every duration and coefficient of `out` against the bilinear blend of the four entries.
void check_bilinear(const GaitLibraryEntry& a00, const GaitLibraryEntry& a10, const GaitLibraryEntry& a01,
                    const GaitLibraryEntry& a11, double wx, double wy, const GaitLibraryEntry& out, double tol) {
  DOUBLES_EQUAL(bilinear(a00.ds_duration_s, a10.ds_duration_s, a01.ds_duration_s, a11.ds_duration_s, wx, wy),
                out.ds_duration_s, tol);
  DOUBLES_EQUAL(bilinear(a00.ss_duration_s, a10.ss_duration_s, a01.ss_duration_s, a11.ss_duration_s, wx, wy),
                out.ss_duration_s, tol);
  for (int o = 0; o < kDsOutputs; ++o)
    for (int k = 0; k < kBezierCoefficients; ++k)
      DOUBLES_EQUAL(bilinear(a00.alpha_ds[o][k], a10.alpha_ds[o][k], a01.alpha_ds[o][k], a11.alpha_ds[o][k], wx, wy),
                    out.alpha_ds[o][k], tol);
  for (int o = 0; o < kSsOutputs; ++o)
    for (int k = 0; k < kBezierCoefficients; ++k)
      DOUBLES_EQUAL(bilinear(a00.alpha_ss[o][k], a10.alpha_ss[o][k], a01.alpha_ss[o][k], a11.alpha_ss[o][k], wx, wy),
                    out.alpha_ss[o][k], tol);
}

// Both baked libraries (the firmware links one: GAIT_LIBRARY), each with its plans and the
// stepping-in-place table that is its (0, 0) entry.
struct Baked {
  const GaitLibrary* library;
  const gaits::GaitLibraryPlans* plans;
  const gaits::GaitTable* stepping;
  gaits::GaitModel model;
};
const Baked kBaked[] = {
    {&gaits::kGaitLibraryFull, &gaits::kGaitLibraryFullPlans, &gaits::kGaitSteppingFull, gaits::GaitModel::kFull},
    {&gaits::kGaitLibrarySimple, &gaits::kGaitLibrarySimplePlans, &gaits::kGaitSteppingSimple,
     gaits::GaitModel::kSimple},
};

int baked_count(const GaitLibrary& lib) { return lib.num_vx * lib.num_vy; }
const GaitLibraryEntry& baked_at(const GaitLibrary& lib, int ix, int iy) { return lib.entries[iy * lib.num_vx + ix]; }

// Index of the baked (0, 0) entry, or −1.
int baked_zero_index(const GaitLibrary& lib) {
  for (int i = 0; i < baked_count(lib); ++i)
    if (lib.entries[i].vx_mps == 0.0 && lib.entries[i].vy_mps == 0.0) return i;
  return -1;
}

}  // namespace

TEST_GROUP(GaitLibrary) {
  void setup() override {
    make_grid(kGridVx, kNx, kGridVy, kNy, g_synthetic);
    make_grid(kNoZeroVx, 3, kNoZeroVy, 3, g_no_zero);
    make_grid(kEvenVx, 2, kEvenVy, 2, g_even);
  }
};

TEST(GaitLibrary, ReturnsTheGridEntryBitForBitAtEveryGridPoint) {
  for (int iy = 0; iy < kNy; ++iy)
    for (int ix = 0; ix < kNx; ++ix) {
      GaitLibraryEntry out = poisoned();
      CHECK(gaits::interpolate_gait(kSyntheticLibrary, kGridVx[ix], kGridVy[iy], out) == GaitInterpolationStatus::kOk);
      CHECK(same_bits(synthetic_at(ix, iy), out));
    }
  // −0 is the grid speed 0: the entry (stored with +0) comes back as stored.
  GaitLibraryEntry out = poisoned();
  CHECK(gaits::interpolate_gait(kSyntheticLibrary, -0.0, -0.0, out) == GaitInterpolationStatus::kOk);
  CHECK(same_bits(synthetic_at(1, 1), out));
  for (const Baked& baked : kBaked) {
    const GaitLibrary& lib = *baked.library;
    for (int iy = 0; iy < lib.num_vy; ++iy)
      for (int ix = 0; ix < lib.num_vx; ++ix) {
        out = poisoned();
        CHECK(gaits::interpolate_gait(lib, baked_at(lib, ix, iy).vx_mps, baked_at(lib, ix, iy).vy_mps, out) ==
              GaitInterpolationStatus::kOk);
        CHECK(same_bits(baked_at(lib, ix, iy), out));
      }
  }
}

TEST(GaitLibrary, MatchesTheClosedFormOfABilinearSyntheticLibrary) {
  // Every coefficient of the synthetic grid is bilinear in (vx, vy), so bilinear interpolation
  // reproduces it exactly (up to rounding) anywhere in the grid: inside cells (including the uneven
  // last vx interval), on vx grid lines between vy rows, and on vy rows between vx grid speeds.
  const double vxs[] = {-0.37, -0.25, 0.0, 0.1, 0.5, 0.5 + 1e-9, 1.0, 1.49};
  const double vys[] = {-0.19, -0.2 + 1e-9, -0.05, 0.0, 0.03, 0.2 - 1e-12, 0.2};
  for (double vx : vxs)
    for (double vy : vys) {
      GaitLibraryEntry out = poisoned();
      CHECK(gaits::interpolate_gait(kSyntheticLibrary, vx, vy, out) == GaitInterpolationStatus::kOk);
      check_closed_form(vx, vy, out, 1e-15);
    }
}

TEST(GaitLibrary, IsTheHandComputedBlendOfNeighbouringBakedEntries) {
  // Along every row (vx), along every column (vy), and inside every cell: the blend computed here
  // from the entries. On a grid line the blend is the 1-D one (the other weight is 0).
  for (const Baked& baked : kBaked) {
    const GaitLibrary& lib = *baked.library;
    // The simple library is a grid; the full one is its (0, 0) entry alone for now (docs/gaits.md).
    CHECK(lib.num_vx >= (baked.model == gaits::GaitModel::kSimple ? 2 : 1));
    const double weights[] = {0.5, 0.25, 0.9};
    int blends = 0;
    for (int iy = 0; iy < lib.num_vy; ++iy)
      for (int ix = 0; ix < lib.num_vx; ++ix) {
        const int jx = ix + 1 < lib.num_vx ? ix + 1 : ix;  // the row neighbour, or none
        const int jy = iy + 1 < lib.num_vy ? iy + 1 : iy;  // the column neighbour, or none
        const GaitLibraryEntry& a00 = baked_at(lib, ix, iy);
        const GaitLibraryEntry& a10 = baked_at(lib, jx, iy);
        const GaitLibraryEntry& a01 = baked_at(lib, ix, jy);
        const GaitLibraryEntry& a11 = baked_at(lib, jx, jy);
        for (double w : weights) {
          // (blend in x, blend in y): row, column, cell; each only where the neighbours exist.
          const bool cases[3][2] = {{true, false}, {false, true}, {true, true}};
          for (const auto& c : cases) {
            if ((c[0] && jx == ix) || (c[1] && jy == iy)) continue;
            const double vx = c[0] ? a00.vx_mps + w * (a10.vx_mps - a00.vx_mps) : a00.vx_mps;
            const double vy = c[1] ? a00.vy_mps + w * (a01.vy_mps - a00.vy_mps) : a00.vy_mps;
            // vx, vy are rounded: blend at their own weights.
            const double wx = c[0] ? (vx - a00.vx_mps) / (a10.vx_mps - a00.vx_mps) : 0.0;
            const double wy = c[1] ? (vy - a00.vy_mps) / (a01.vy_mps - a00.vy_mps) : 0.0;
            GaitLibraryEntry out = poisoned();
            CHECK(gaits::interpolate_gait(lib, vx, vy, out) == GaitInterpolationStatus::kOk);
            DOUBLES_EQUAL(vx, out.vx_mps, 0.0);
            DOUBLES_EQUAL(vy, out.vy_mps, 0.0);
            check_bilinear(a00, a10, a01, a11, wx, wy, out, 1e-15);
            ++blends;
          }
        }
      }
    const int rows = (lib.num_vx - 1) * lib.num_vy, cols = lib.num_vx * (lib.num_vy - 1);
    const int cells = (lib.num_vx - 1) * (lib.num_vy - 1);
    LONGS_EQUAL(3 * (rows + cols + cells), blends);
  }
}

TEST(GaitLibrary, ClampsEachAxisToItsEdgeAndInterpolatesTheOther) {
  struct Case {
    double vx_cmd, vy_cmd;  // the command
    double vx, vy;          // the clamped command the closed form is evaluated at
  };
  const Case cases[] = {
      {-0.5000001, 0.1, -0.5, 0.1},  // vx below, vy inside
      {7.0, -0.13, 1.5, -0.13},      // vx above
      {0.25, -0.2000001, 0.25, -0.2},  // vy below, vx inside
      {1.1, 3.0, 1.1, 0.2},          // vy above
      {-2.0, 0.5, -0.5, 0.2},        // both: the corner
      {1e308, -1e308, 1.5, -0.2},    // huge but finite: clamped, not non-finite
      {0.5, 0.21, 0.5, 0.2},         // vx on a grid speed, vy above: that grid entry
  };
  for (const Case& c : cases) {
    GaitLibraryEntry out = poisoned();
    CHECK(gaits::interpolate_gait(kSyntheticLibrary, c.vx_cmd, c.vy_cmd, out) == GaitInterpolationStatus::kClamped);
    check_closed_form(c.vx, c.vy, out, 1e-15);
  }
  GaitLibraryEntry out = poisoned();
  CHECK(gaits::interpolate_gait(kSyntheticLibrary, -2.0, 0.5, out) == GaitInterpolationStatus::kClamped);
  CHECK(same_bits(synthetic_at(0, kNy - 1), out));
  out = poisoned();
  CHECK(gaits::interpolate_gait(kSyntheticLibrary, 0.5, 0.21, out) == GaitInterpolationStatus::kClamped);
  CHECK(same_bits(synthetic_at(2, kNy - 1), out));
  // The right-stance lookup at −vy clamps to exactly the negated edge (the v_y grid is symmetric).
  GaitLibraryEntry left = poisoned(), right = poisoned();
  CHECK(gaits::interpolate_gait(kSyntheticLibrary, 0.3, 0.45, left) == GaitInterpolationStatus::kClamped);
  CHECK(gaits::interpolate_gait(kSyntheticLibrary, 0.3, -0.45, right) == GaitInterpolationStatus::kClamped);
  CHECK(same_bits(-left.vy_mps, right.vy_mps));

  // The baked grid: beyond either end of every row and every column, the edge entry.
  for (const Baked& baked : kBaked) {
    const GaitLibrary& lib = *baked.library;
    for (int iy = 0; iy < lib.num_vy; ++iy) {
      const double vy = baked_at(lib, 0, iy).vy_mps;
      out = poisoned();
      CHECK(gaits::interpolate_gait(lib, baked_at(lib, 0, iy).vx_mps - 0.3, vy, out) == GaitInterpolationStatus::kClamped);
      CHECK(same_bits(baked_at(lib, 0, iy), out));
      out = poisoned();
      CHECK(gaits::interpolate_gait(lib, baked_at(lib, lib.num_vx - 1, iy).vx_mps + 0.3, vy, out) ==
            GaitInterpolationStatus::kClamped);
      CHECK(same_bits(baked_at(lib, lib.num_vx - 1, iy), out));
    }
    for (int ix = 0; ix < lib.num_vx; ++ix) {
      const double vx = baked_at(lib, ix, 0).vx_mps;
      out = poisoned();
      CHECK(gaits::interpolate_gait(lib, vx, baked_at(lib, ix, 0).vy_mps - 0.3, out) == GaitInterpolationStatus::kClamped);
      CHECK(same_bits(baked_at(lib, ix, 0), out));
      out = poisoned();
      CHECK(gaits::interpolate_gait(lib, vx, baked_at(lib, ix, lib.num_vy - 1).vy_mps + 0.3, out) ==
            GaitInterpolationStatus::kClamped);
      CHECK(same_bits(baked_at(lib, ix, lib.num_vy - 1), out));
    }
  }
}

TEST(GaitLibrary, RejectsNonFiniteCommandsOnEitherAxisWithTheEntryNearestStandingStill) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const double commands[][2] = {{nan, 0.0}, {inf, 0.0}, {-inf, 0.1}, {0.1, nan}, {0.0, inf},
                                {0.2, -inf}, {nan, nan}, {inf, -inf}};
  const int zero = baked_zero_index(gaits::kGaitLibrary);
  CHECK(zero >= 0);
  for (const auto& c : commands) {
    GaitLibraryEntry out = poisoned();
    CHECK(gaits::interpolate_gait(gaits::kGaitLibrary, c[0], c[1], out) == GaitInterpolationStatus::kNonFiniteCommand);
    CHECK(same_bits(gaits::kGaitLibrary.entries[zero], out));
    out = poisoned();
    CHECK(gaits::interpolate_gait(kSyntheticLibrary, c[0], c[1], out) == GaitInterpolationStatus::kNonFiniteCommand);
    CHECK(same_bits(synthetic_at(1, 1), out));
    out = poisoned();
    CHECK(gaits::interpolate_gait(kNoZeroLibrary, c[0], c[1], out) == GaitInterpolationStatus::kNonFiniteCommand);
    CHECK(same_bits(g_no_zero[1 * 3 + 1], out));  // (0.3, 0): smallest vx² + vy²
    out = poisoned();
    CHECK(gaits::interpolate_gait(kEvenLibrary, c[0], c[1], out) == GaitInterpolationStatus::kNonFiniteCommand);
    CHECK(same_bits(g_even[0], out));  // (0, ∓0.15) tie: the first in storage order, (0, −0.15)
  }
}

TEST(GaitLibrary, RejectsInvalidLibrariesAndLeavesTheOutputUntouched) {
  static GaitLibraryEntry non_rect_vx[kNx * kNy], non_rect_vy[kNx * kNy], vy_asym[kNx * kNy], vy_even_asym[4],
      vy_mid[3], vy_decreasing[3], vx_unsorted[3], vx_repeated[2], nan_vx[4], inf_vy[3], one_off_zero[1];
  make_grid(kGridVx, kNx, kGridVy, kNy, non_rect_vx);
  non_rect_vx[1 * kNx + 2].vx_mps = 0.49;  // entry (2, 1) off its column
  make_grid(kGridVx, kNx, kGridVy, kNy, non_rect_vy);
  non_rect_vy[2 * kNx + 3].vy_mps = 0.21;  // entry (3, 2) off its row
  const double vy_asym_grid[] = {-0.2, 0.0, 0.3};
  make_grid(kGridVx, kNx, vy_asym_grid, kNy, vy_asym);
  const double vy_even_asym_grid[] = {-0.2, 0.1};
  make_grid(kEvenVx, 2, vy_even_asym_grid, 2, vy_even_asym);
  const double vy_mid_grid[] = {-0.2, 0.05, 0.2};  // ends symmetric, middle row not at 0
  const double vx_one[] = {0.1};
  make_grid(vx_one, 1, vy_mid_grid, 3, vy_mid);
  const double vy_decreasing_grid[] = {0.2, 0.0, -0.2};  // symmetric but not increasing
  make_grid(vx_one, 1, vy_decreasing_grid, 3, vy_decreasing);
  const double vx_unsorted_grid[] = {0.0, 0.5, 0.2};
  const double vy_zero[] = {0.0};
  make_grid(vx_unsorted_grid, 3, vy_zero, 1, vx_unsorted);
  const double vx_repeated_grid[] = {0.0, 0.0};
  make_grid(vx_repeated_grid, 2, vy_zero, 1, vx_repeated);
  make_grid(kEvenVx, 2, kEvenVy, 2, nan_vx);
  nan_vx[3].vx_mps = std::numeric_limits<double>::quiet_NaN();
  make_grid(vx_one, 1, kNoZeroVy, 3, inf_vy);
  inf_vy[0].vy_mps = -std::numeric_limits<double>::infinity();
  inf_vy[2].vy_mps = std::numeric_limits<double>::infinity();  // symmetric and increasing, but not finite
  const double vy_off_zero[] = {0.1};
  make_grid(vx_one, 1, vy_off_zero, 1, one_off_zero);  // a one-row grid must be the v_y = 0 row
  constexpr int kMax = gaits::kMaxGaitLibraryEntries;
  const GaitLibrary bad[] = {
      {gaits::GaitModel::kSimple, kNx, kNy, non_rect_vx},
      {gaits::GaitModel::kSimple, kNx, kNy, non_rect_vy},
      {gaits::GaitModel::kSimple, kNx, kNy, vy_asym},
      {gaits::GaitModel::kSimple, 2, 2, vy_even_asym},
      {gaits::GaitModel::kSimple, 1, 3, vy_mid},
      {gaits::GaitModel::kSimple, 1, 3, vy_decreasing},
      {gaits::GaitModel::kSimple, 3, 1, vx_unsorted},
      {gaits::GaitModel::kSimple, 2, 1, vx_repeated},
      {gaits::GaitModel::kSimple, 2, 2, nan_vx},
      {gaits::GaitModel::kSimple, 1, 3, inf_vy},
      {gaits::GaitModel::kSimple, 1, 1, one_off_zero},
      {gaits::GaitModel::kSimple, kNx, 0, g_synthetic},
      {gaits::GaitModel::kSimple, 0, kNy, g_synthetic},
      {gaits::GaitModel::kSimple, -1, kNy, g_synthetic},
      {gaits::GaitModel::kSimple, kNx, -3, g_synthetic},
      {gaits::GaitModel::kSimple, kMax + 1, 1, g_synthetic},
      {gaits::GaitModel::kSimple, 1, kMax + 1, g_synthetic},
      {gaits::GaitModel::kSimple, kMax, 2, g_synthetic},
      {gaits::GaitModel::kSimple, 9, 9, g_synthetic},  // each ≤ 64, product 81 > 64
      {gaits::GaitModel::kSimple, INT_MAX, INT_MAX, g_synthetic},  // product overflows int
      {gaits::GaitModel::kSimple, 65536, 65536, g_synthetic},      // product wraps to 0 in 32 bits
      {gaits::GaitModel::kSimple, kNx, kNy, nullptr},
  };
  for (const GaitLibrary& lib : bad) {
    CHECK_FALSE(gaits::gait_library_is_valid(lib));
    const GaitLibraryEntry before = poisoned();
    GaitLibraryEntry out = before;
    CHECK(gaits::interpolate_gait(lib, 0.1, 0.0, out) == GaitInterpolationStatus::kInvalidLibrary);
    CHECK(same_bits(before, out));
    out = before;
    CHECK(gaits::interpolate_gait(lib, std::numeric_limits<double>::quiet_NaN(), 0.0, out) ==
          GaitInterpolationStatus::kInvalidLibrary);
    CHECK(same_bits(before, out));
  }
  // The valid ones, including the largest grids allowed.
  CHECK(gaits::gait_library_is_valid(kSyntheticLibrary));
  CHECK(gaits::gait_library_is_valid(kNoZeroLibrary));
  CHECK(gaits::gait_library_is_valid(kEvenLibrary));
  static GaitLibraryEntry full[gaits::kMaxGaitLibraryEntries];
  double vx_full[gaits::kMaxGaitLibraryEntries], vy_full[gaits::kMaxGaitLibraryEntries];
  for (int i = 0; i < kMax; ++i) vx_full[i] = 0.01 * i;
  for (int i = 0; i < kMax; ++i) vy_full[i] = 0.01 * (i - (kMax - 1) / 2.0);  // ±0.315 in 0.01 steps
  for (int i = 0; i < kMax; ++i) CHECK(vy_full[i] == -vy_full[kMax - 1 - i]);  // exactly symmetric
  make_grid(vx_full, kMax, vy_zero, 1, full);
  CHECK(gaits::gait_library_is_valid({gaits::GaitModel::kSimple, kMax, 1, full}));
  make_grid(vx_one, 1, vy_full, kMax, full);
  CHECK(gaits::gait_library_is_valid({gaits::GaitModel::kSimple, 1, kMax, full}));
  make_grid(vx_full, 8, vy_full + 28, 8, full);  // v_y ±0.035
  CHECK(gaits::gait_library_is_valid({gaits::GaitModel::kSimple, 8, 8, full}));
}

TEST(GaitLibrary, OneEntryLibraryReturnsItsEntryForEveryFiniteCommand) {
  const GaitLibrary one = {gaits::GaitModel::kSimple, 1, 1, &synthetic_at(2, 1)};  // (0.5, 0)
  CHECK(gaits::gait_library_is_valid(one));
  GaitLibraryEntry out = poisoned();
  CHECK(gaits::interpolate_gait(one, 0.5, 0.0, out) == GaitInterpolationStatus::kOk);
  CHECK(same_bits(synthetic_at(2, 1), out));
  out = poisoned();
  CHECK(gaits::interpolate_gait(one, 0.5, -0.0, out) == GaitInterpolationStatus::kOk);
  CHECK(same_bits(synthetic_at(2, 1), out));
  const double commands[][2] = {{0.0, 0.0}, {0.7, 0.0}, {0.5, 0.1}, {0.5, -0.1}, {-3.0, 2.0}};
  for (const auto& c : commands) {
    out = poisoned();
    CHECK(gaits::interpolate_gait(one, c[0], c[1], out) == GaitInterpolationStatus::kClamped);
    CHECK(same_bits(synthetic_at(2, 1), out));
  }
}

TEST(GaitLibrary, OneByNGridInterpolatesInVyOnly) {
  // One vx speed (0.2), five vy rows: vy blends, vx is that speed for every command.
  const double vx[] = {0.2};
  const double vy[] = {-0.3, -0.1, 0.0, 0.1, 0.3};
  GaitLibraryEntry grid[5];
  make_grid(vx, 1, vy, 5, grid);
  const GaitLibrary lib = {gaits::GaitModel::kSimple, 1, 5, grid};
  CHECK(gaits::gait_library_is_valid(lib));
  const double vys[] = {-0.29, -0.05, 0.0, 0.07, 0.3};
  for (double y : vys) {
    GaitLibraryEntry out = poisoned();
    CHECK(gaits::interpolate_gait(lib, 0.2, y, out) == GaitInterpolationStatus::kOk);
    check_closed_form(0.2, y, out, 1e-15);
    out = poisoned();
    CHECK(gaits::interpolate_gait(lib, 0.35, y, out) == GaitInterpolationStatus::kClamped);
    check_closed_form(0.2, y, out, 1e-15);
  }
  for (int i = 0; i < 5; ++i) {
    GaitLibraryEntry out = poisoned();
    CHECK(gaits::interpolate_gait(lib, 0.2, vy[i], out) == GaitInterpolationStatus::kOk);
    CHECK(same_bits(grid[i], out));
  }
}

TEST(GaitLibrary, NByOneGridInterpolatesInVxOnly) {
  // The 1-D library of before: four vx speeds on the vy = 0 row; any vy ≠ 0 is clamped to 0.
  GaitLibraryEntry grid[kNx];
  const double vy[] = {0.0};
  make_grid(kGridVx, kNx, vy, 1, grid);
  const GaitLibrary lib = {gaits::GaitModel::kSimple, kNx, 1, grid};
  CHECK(gaits::gait_library_is_valid(lib));
  const double vxs[] = {-0.37, -0.25, 0.1, 0.25, 0.5 + 1e-9, 1.0, 1.49};
  for (double x : vxs) {
    GaitLibraryEntry out = poisoned();
    CHECK(gaits::interpolate_gait(lib, x, 0.0, out) == GaitInterpolationStatus::kOk);
    check_closed_form(x, 0.0, out, 1e-15);
    out = poisoned();
    CHECK(gaits::interpolate_gait(lib, x, -0.2, out) == GaitInterpolationStatus::kClamped);
    check_closed_form(x, 0.0, out, 1e-15);
  }
  for (int i = 0; i < kNx; ++i) {
    GaitLibraryEntry out = poisoned();
    CHECK(gaits::interpolate_gait(lib, kGridVx[i], 0.0, out) == GaitInterpolationStatus::kOk);
    CHECK(same_bits(grid[i], out));
  }
}

TEST(GaitLibrary, BakedLibraryIsAValidGridWithStandingStill) {
  for (const Baked& baked : kBaked) {
    const GaitLibrary& lib = *baked.library;
    CHECK(gaits::gait_library_is_valid(lib));
    CHECK(lib.model == baked.model);
    CHECK(baked_zero_index(lib) >= 0);
    for (int i = 0; i < baked_count(lib); ++i) {
      const GaitLibraryEntry& e = lib.entries[i];
      // GaitSettings: T_ss fixed at 0.40 s, T_ds free in [0.03, 0.08] s (IPOPT may sit 1e-8 outside).
      DOUBLES_EQUAL(0.40, e.ss_duration_s, 1e-9);
      CHECK(e.ds_duration_s >= 0.03 - 1e-8 && e.ds_duration_s <= 0.08 + 1e-8);
    }
  }
}

// The compact entries and the full tables (what the checker checks) come from the same solves:
// every entry must be its table's speeds, durations and coefficients bit for bit.
TEST(GaitLibrary, EveryEntryIsItsCheckedTable) {
  for (const Baked& baked : kBaked) {
    const GaitLibrary& lib = *baked.library;
    LONGS_EQUAL(baked_count(lib), (*baked.plans).num_tables);
    for (int i = 0; i < baked_count(lib); ++i) {
      const GaitLibraryEntry& e = lib.entries[i];
      const gaits::GaitTable& t = *(*baked.plans).tables[i];
      CHECK(t.model == lib.model);
      CHECK(same_bits(e.vx_mps, t.vx_mps) && same_bits(e.vy_mps, t.vy_mps));
      CHECK(same_bits(e.ds_duration_s, t.ds_duration_s) && same_bits(e.ss_duration_s, t.ss_duration_s));
      for (int o = 0; o < kDsOutputs; ++o)
        for (int k = 0; k < kBezierCoefficients; ++k) CHECK(same_bits(e.alpha_ds[o][k], t.alpha_ds[o][k]));
      for (int o = 0; o < kSsOutputs; ++o)
        for (int k = 0; k < kBezierCoefficients; ++k) CHECK(same_bits(e.alpha_ss[o][k], t.alpha_ss[o][k]));
    }
  }
}

// The stepping-in-place gait is the simple library's (0, 0) entry (`make gaits` writes both from
// one solve: gait-library --stepping-table), and its plan is that very table; with
// EveryEntryIsItsCheckedTable, the entry the firmware blends at (0, 0) is the checked stepping gait.
TEST(GaitLibrary, SteppingSimpleGaitIsTheLibraryPlanAtZeroSpeed) {
  for (const Baked& baked : kBaked) {
    const GaitLibrary& lib = *baked.library;
    CHECK(lib.model == baked.model);
    const int at_zero = baked_zero_index(lib);
    CHECK(at_zero >= 0);
    CHECK(at_zero < (*baked.plans).num_tables);
    CHECK((*baked.plans).tables[at_zero] == baked.stepping);
  }
}

namespace {

// Largest change of the Bézier start coefficients α_·[0] between neighbouring baked entries,
// scaled to a stated step of command, by output kind (gaits/gait_table.hpp for the rows).
struct StartCoefficientChange {
  double fwd_m = 0, lat_m = 0, vert_m = 0, ang_rad = 0, pitch = 0, tds_s = 0;
  int pairs = 0;
  void add(const GaitLibraryEntry& a, const GaitLibraryEntry& b, double scale) {
    for (int o = 0; o < kDsOutputs; ++o) {
      const double d = std::fabs(b.alpha_ds[o][0] - a.alpha_ds[o][0]) * scale;
      if (o == 0) fwd_m = std::fmax(fwd_m, d);
      else if (o == 1) lat_m = std::fmax(lat_m, d);
      else if (o == 2) vert_m = std::fmax(vert_m, d);
      else ang_rad = std::fmax(ang_rad, d);
    }
    for (int o = 0; o < kSsOutputs; ++o) {
      const double d = std::fabs(b.alpha_ss[o][0] - a.alpha_ss[o][0]) * scale;
      if (o == 0 || o == 4) fwd_m = std::fmax(fwd_m, d);
      else if (o == 1 || o == 5) lat_m = std::fmax(lat_m, d);
      else if (o == 2 || o == 6) vert_m = std::fmax(vert_m, d);
      else if (o == 8) pitch = std::fmax(pitch, d);
      else ang_rad = std::fmax(ang_rad, d);
    }
    tds_s = std::fmax(tds_s, std::fabs(b.ds_duration_s - a.ds_duration_s) * scale);
    ++pairs;
  }
};

}  // namespace

TEST(GaitLibrary, BakedStartCoefficientsAreContinuousInVx) {
  // α_·[0] is the output at the start of each domain. Between neighbouring solved speeds along a
  // row it must change by a physically small amount, or the blend of the two is not near an orbit
  // (and a warm start jumped to another branch). Measured on the baked simple-model grid (v_x 0 …
  // 0.6 m/s, step 0.2; v_y −0.1, 0, 0.1; pelvis-rate weight 0.1), largest change between row
  // neighbours, per 0.2 m/s (this test's UT_PRINT): forward offsets (DS row 0, SS rows 0, 4)
  // 0.0529 m; lateral (DS 1, SS 1, 5) 0.0114 m; vertical (DS 2, SS 2, 6) 0.0002 m; angles (DS rows
  // 3–5, SS rows 3, 7) 0.081 rad; swing sole pitch sine (SS row 8) 3.4e-4; T_ds 4e-10 s (at its
  // 0.03 s bound).
  // Bounds, with margin and why: forward 0.075 m — the step length changes by Δv_x (T_ds + T_ss)
  // ≈ 0.2 · 0.43 = 0.086 m per 0.2 m/s, which the stance and swing offsets share, so neither may
  // move by the whole of it; vertical 0.01 m — pelvis height does not depend on v_x; lateral 0.02 m
  // — step width does not either, but on the v_y ≠ 0 rows the lateral offsets do a little (the
  // sideways drift per step is v_y (T_ds + T_ss) at every v_x, but the stepping posture changes):
  // 0.02 m is under half that drift at |v_y| = 0.1 (0.043 m); angles 0.1 rad — the torso pitch band is [−0.05, 0.10] rad, a
  // larger change would cross most of it; sole pitch 0.01; T_ds 0.01 s (its band is 0.05 s wide).
  // Every row of the grid is held to the same bounds.
  for (const Baked& baked : kBaked) {
    const GaitLibrary& lib = *baked.library;
    StartCoefficientChange worst;
    for (int iy = 0; iy < lib.num_vy; ++iy)
      for (int ix = 0; ix + 1 < lib.num_vx; ++ix) {
        const GaitLibraryEntry& a = baked_at(lib, ix, iy);
        const GaitLibraryEntry& b = baked_at(lib, ix + 1, iy);
        worst.add(a, b, 0.2 / (b.vx_mps - a.vx_mps));  // bounds are stated per 0.2 m/s of command
        // Faster forward ⇒ the landing (stance) foot further ahead of the COM and the lifting (swing)
        // foot further behind it: the forward offsets are monotone in v_x.
        CHECK(b.alpha_ds[0][0] < a.alpha_ds[0][0]);
        CHECK(b.alpha_ss[0][0] < a.alpha_ss[0][0]);
        CHECK(b.alpha_ss[4][0] > a.alpha_ss[4][0]);
      }
    UT_PRINT(StringFromFormat("%d pairs along rows; worst change of start coefficients per 0.2 m/s: forward %.4g m, "
                              "lateral %.4g m, vertical %.4g m, angle %.4g rad, sole pitch %.4g, T_ds %.4g s",
                              worst.pairs, worst.fwd_m, worst.lat_m, worst.vert_m, worst.ang_rad, worst.pitch,
                              worst.tds_s)
                 .asCharString());
    // The simple library is a grid; the full one is its (0, 0) entry alone for now (docs/gaits.md).
    CHECK(lib.num_vx >= (baked.model == gaits::GaitModel::kSimple ? 2 : 1));
    LONGS_EQUAL((lib.num_vx - 1) * lib.num_vy, worst.pairs);
    CHECK(worst.fwd_m < 0.075);
    CHECK(worst.lat_m < 0.02);
    CHECK(worst.vert_m < 0.01);
    CHECK(worst.ang_rad < 0.1);
    CHECK(worst.pitch < 0.01);
    CHECK(worst.tds_s < 0.01);
  }
}

TEST(GaitLibrary, BakedStartCoefficientsAreContinuousInVy) {
  // The companion of BakedStartCoefficientsAreContinuousInVx along every column (neighbouring v_y
  // rows at one v_x). Measured on the baked 4 × 3 grid (v_x 0 … 0.6, v_y −0.1, 0, 0.1; this test's
  // UT_PRINT), largest change between column neighbours, per 0.1 m/s: lateral offsets (DS row 1,
  // SS rows 1, 5) 0.0517 m; forward offsets (DS row 0, SS rows 0, 4) 0.0032 m; vertical (DS 2,
  // SS 2, 6) 2e-4 m; angles (DS rows 3–5, SS rows 3, 7) 0.044 rad; swing sole pitch sine (SS row 8)
  // 2.1e-4; T_ds 4e-10 s.
  // Bounds, stated per 0.1 m/s of lateral command, with margin and why:
  //   lateral 0.06 m — over a left-stance step the pelvis moves sideways by Δv_y (T_ds + T_ss)
  //     ≈ 0.1 · 0.43 = 0.043 m more per 0.1 m/s, and the stance and swing feet's lateral offsets
  //     absorb it; either may move by up to that (they need not share it: the two-step orbit can
  //     widen one step and narrow the other), plus 40 % margin;
  //   forward and vertical 0.02 m — by the mirror symmetry of the header a gait's step length and
  //     pelvis height are even in v_y, so they change only to second order (twice the v_x test's
  //     0.01 m for the lateral lean's effect on them);
  //   angles 0.1 rad — as in v_x (torso pitch band [−0.05, 0.10] rad; hip yaw, pelvis roll small);
  //   sole pitch 0.01; T_ds 0.01 s — as in v_x.
  // On a one-row grid (v_y = 0 only, as the library was first baked: 3 × 1) there is no column pair;
  // the test then checks that it compared none and that every bound holds trivially, so it comes
  // into force by itself when v_y rows are baked.
  for (const Baked& baked : kBaked) {
    const GaitLibrary& lib = *baked.library;
    StartCoefficientChange worst;
    for (int ix = 0; ix < lib.num_vx; ++ix)
      for (int iy = 0; iy + 1 < lib.num_vy; ++iy) {
        const GaitLibraryEntry& a = baked_at(lib, ix, iy);
        const GaitLibraryEntry& b = baked_at(lib, ix, iy + 1);
        worst.add(a, b, 0.1 / (b.vy_mps - a.vy_mps));  // bounds are stated per 0.1 m/s of command
      }
    UT_PRINT(StringFromFormat("%d pairs along columns; worst change of start coefficients per 0.1 m/s: lateral "
                              "%.4g m, forward %.4g m, vertical %.4g m, angle %.4g rad, sole pitch %.4g, T_ds %.4g s",
                              worst.pairs, worst.lat_m, worst.fwd_m, worst.vert_m, worst.ang_rad, worst.pitch,
                              worst.tds_s)
                 .asCharString());
    LONGS_EQUAL(lib.num_vx * (lib.num_vy - 1), worst.pairs);
    if (worst.pairs == 0) {
      LONGS_EQUAL(1, lib.num_vy);
      CHECK(worst.lat_m == 0 && worst.fwd_m == 0 && worst.vert_m == 0 && worst.ang_rad == 0 && worst.pitch == 0 &&
            worst.tds_s == 0);
    }
    CHECK(worst.lat_m < 0.06);
    CHECK(worst.fwd_m < 0.02);
    CHECK(worst.vert_m < 0.02);
    CHECK(worst.ang_rad < 0.1);
    CHECK(worst.pitch < 0.01);
    CHECK(worst.tds_s < 0.01);
  }
}

TEST(GaitLibrary, FitsItsFlashBudget) {
  // 4 doubles + (6 + 9) × 7 Bézier coefficients = 109 doubles.
  LONGS_EQUAL(109 * 8, sizeof(GaitLibraryEntry));
  CHECK(sizeof(GaitLibraryEntry) * 10 < sizeof(gaits::GaitTable));
  for (const Baked& baked : kBaked) {
    const std::size_t bytes = gaits::gait_library_flash_bytes(baked_count(*baked.library));
    LONGS_EQUAL(baked_count(*baked.library) * 872 + sizeof(GaitLibrary), bytes);
    CHECK(bytes <= gaits::kGaitLibraryFlashBudget_bytes);
  }
  CHECK(gaits::kGaitLibraryFlashBudget_bytes <= 2048u * 1024u);  // linker/cortex_m7_mps2_an500.ld FLASH
}

// The build's library (GAIT_LIBRARY, default simple for now) is one of the two, with its own plans.
TEST(GaitLibrary, TheFirmwaresLibraryIsOneOfTheBakedOnes) {
  const bool full = &gaits::kGaitLibrary == &gaits::kGaitLibraryFull;
  CHECK(full || &gaits::kGaitLibrary == &gaits::kGaitLibrarySimple);
  CHECK(&gaits::kGaitLibraryPlans == (full ? &gaits::kGaitLibraryFullPlans : &gaits::kGaitLibrarySimplePlans));
  CHECK(gaits::kGaitLibrary.model == (full ? gaits::GaitModel::kFull : gaits::GaitModel::kSimple));
}
