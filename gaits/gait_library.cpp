#include "gaits/gait_library.hpp"

#include <cmath>

namespace gaits {

namespace {

// (1 − w) a + w b: exact at w = 0 and w = 1 (a + w (b − a) is not at w = 1).
double blend(double a, double b, double w) { return (1.0 - w) * a + w * b; }

// Where a command falls on one axis of the grid: between grid speeds lo and hi = lo + 1 at weight
// w ∈ (0, 1), or on a grid speed (lo = hi = that index: that grid line is used directly, no blend),
// after clamping.
struct AxisBracket {
  int lo;
  int hi;
  double w;
  bool clamped;     // the command was beyond the grid on this axis
  double speed_mps; // the command clamped to the grid (the grid's own double when on a grid speed)
};

// Grid speed i of one axis: v_x of entry (i, 0) (row 0) or v_y of entry (0, i) (column 0); the grid
// is rectangular (gait_library_is_valid), so every row and column has the same speeds.
double grid_speed(const GaitLibrary& library, bool lateral, int i) {
  return lateral ? library.entries[i * library.num_vx].vy_mps : library.entries[i].vx_mps;
}

// Brackets a finite command on one axis of a valid library with n ≥ 1 speeds (linear search: at most
// kMaxGaitLibraryEntries speeds).
AxisBracket bracket_axis(const GaitLibrary& library, bool lateral, double command_mps) {
  const int n = lateral ? library.num_vy : library.num_vx;
  AxisBracket b{0, 0, 0.0, false, 0.0};
  if (!(command_mps > grid_speed(library, lateral, 0))) {
    b.clamped = command_mps < grid_speed(library, lateral, 0);
    b.speed_mps = grid_speed(library, lateral, 0);
    return b;
  }
  if (!(command_mps < grid_speed(library, lateral, n - 1))) {
    b.lo = b.hi = n - 1;
    b.clamped = command_mps > grid_speed(library, lateral, n - 1);
    b.speed_mps = grid_speed(library, lateral, n - 1);
    return b;
  }
  // Here speed(0) < command < speed(n − 1), so n ≥ 2: find the first hi with command ≤ speed(hi).
  int hi = 1;
  while (hi < n - 1 && hi < kMaxGaitLibraryEntries - 1 && command_mps > grid_speed(library, lateral, hi)) ++hi;
  const double s_hi = grid_speed(library, lateral, hi);
  if (command_mps == s_hi) {
    b.lo = b.hi = hi;
    b.speed_mps = s_hi;
    return b;
  }
  const double s_lo = grid_speed(library, lateral, hi - 1);
  b.lo = hi - 1;
  b.hi = hi;
  b.w = (command_mps - s_lo) / (s_hi - s_lo);
  b.speed_mps = command_mps;
  return b;
}

// One scalar of the bilinear blend of the header: a00 = e(lo_x, lo_y), a10 = e(hi_x, lo_y),
// a01 = e(lo_x, hi_y), a11 = e(hi_x, hi_y); an axis on a grid speed (lo = hi) takes its lo line as is.
double blend2(double a00, double a10, double a01, double a11, const AxisBracket& x, const AxisBracket& y) {
  const bool blend_x = x.lo != x.hi;
  const double lo_row = blend_x ? blend(a00, a10, x.w) : a00;
  if (y.lo == y.hi) return lo_row;
  const double hi_row = blend_x ? blend(a01, a11, x.w) : a01;
  return blend(lo_row, hi_row, y.w);
}

}  // namespace

// Validity as stated in the header. One pass in storage order, entry i = (i mod num_vx, i div num_vx),
// after the counts are bounded (each ≤ kMax first, so their product cannot overflow).
bool gait_library_is_valid(const GaitLibrary& library) {
  const int nx = library.num_vx;
  const int ny = library.num_vy;
  if (library.entries == nullptr || nx < 1 || ny < 1 || nx > kMaxGaitLibraryEntries ||
      ny > kMaxGaitLibraryEntries || nx * ny > kMaxGaitLibraryEntries)
    return false;
  const GaitLibraryEntry* e = library.entries;
  const int n = nx * ny;
  for (int i = 0; i < n && i < kMaxGaitLibraryEntries; ++i) {
    const int ix = i % nx;
    const int iy = i / nx;
    if (!std::isfinite(e[i].vx_mps) || !std::isfinite(e[i].vy_mps)) return false;
    // Rectangular: row 0 holds the v_x grid and column 0 the v_y grid (both already checked finite,
    // since storage order visits them first).
    if (!(e[i].vx_mps == e[ix].vx_mps) || !(e[i].vy_mps == e[iy * nx].vy_mps)) return false;
    if (iy == 0 && ix > 0 && !(e[ix].vx_mps > e[ix - 1].vx_mps)) return false;
    if (ix == 0 && iy > 0 && !(e[iy * nx].vy_mps > e[(iy - 1) * nx].vy_mps)) return false;
  }
  for (int iy = 0; iy < ny && iy < kMaxGaitLibraryEntries; ++iy)
    if (!(e[iy * nx].vy_mps == -e[(ny - 1 - iy) * nx].vy_mps)) return false;
  return true;
}

// Per-axis bracketing, then the bilinear blend of the header written field by field into `out`.
GaitInterpolationStatus interpolate_gait(const GaitLibrary& library, double vx_mps, double vy_mps,
                                         GaitLibraryEntry& out) {
  if (!gait_library_is_valid(library)) return GaitInterpolationStatus::kInvalidLibrary;
  const GaitLibraryEntry* e = library.entries;
  const int nx = library.num_vx;
  if (!std::isfinite(vx_mps) || !std::isfinite(vy_mps)) {
    const int n = nx * library.num_vy;
    int nearest = 0;
    double nearest_sq = e[0].vx_mps * e[0].vx_mps + e[0].vy_mps * e[0].vy_mps;
    for (int i = 1; i < n && i < kMaxGaitLibraryEntries; ++i) {
      const double sq = e[i].vx_mps * e[i].vx_mps + e[i].vy_mps * e[i].vy_mps;
      if (sq < nearest_sq) {
        nearest = i;
        nearest_sq = sq;
      }
    }
    out = e[nearest];
    return GaitInterpolationStatus::kNonFiniteCommand;
  }
  const AxisBracket x = bracket_axis(library, false, vx_mps);
  const AxisBracket y = bracket_axis(library, true, vy_mps);
  const GaitLibraryEntry& a00 = e[y.lo * nx + x.lo];
  const GaitLibraryEntry& a10 = e[y.lo * nx + x.hi];
  const GaitLibraryEntry& a01 = e[y.hi * nx + x.lo];
  const GaitLibraryEntry& a11 = e[y.hi * nx + x.hi];
  out.vx_mps = x.speed_mps;
  out.vy_mps = y.speed_mps;
  out.ds_duration_s = blend2(a00.ds_duration_s, a10.ds_duration_s, a01.ds_duration_s, a11.ds_duration_s, x, y);
  out.ss_duration_s = blend2(a00.ss_duration_s, a10.ss_duration_s, a01.ss_duration_s, a11.ss_duration_s, x, y);
  for (int o = 0; o < kDsOutputs; ++o)
    for (int k = 0; k < kBezierCoefficients; ++k)
      out.alpha_ds[o][k] = blend2(a00.alpha_ds[o][k], a10.alpha_ds[o][k], a01.alpha_ds[o][k], a11.alpha_ds[o][k], x, y);
  for (int o = 0; o < kSsOutputs; ++o)
    for (int k = 0; k < kBezierCoefficients; ++k)
      out.alpha_ss[o][k] = blend2(a00.alpha_ss[o][k], a10.alpha_ss[o][k], a01.alpha_ss[o][k], a11.alpha_ss[o][k], x, y);
  return x.clamped || y.clamped ? GaitInterpolationStatus::kClamped : GaitInterpolationStatus::kOk;
}

}  // namespace gaits
