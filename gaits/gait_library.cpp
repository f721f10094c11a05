#include "gaits/gait_library.hpp"

#include <cmath>

namespace gaits {

namespace {

// (1 − w) a + w b: exact at w = 0 and w = 1 (a + w (b − a) is not at w = 1).
double blend(double a, double b, double w) { return (1.0 - w) * a + w * b; }

// out = (1 − w) a + w b for every duration and coefficient; vy blends like the rest (0 today).
void blend_entries(const GaitLibraryEntry& a, const GaitLibraryEntry& b, double w, GaitLibraryEntry& out) {
  out.vx_mps = blend(a.vx_mps, b.vx_mps, w);
  out.vy_mps = blend(a.vy_mps, b.vy_mps, w);
  out.ds_duration_s = blend(a.ds_duration_s, b.ds_duration_s, w);
  out.ss_duration_s = blend(a.ss_duration_s, b.ss_duration_s, w);
  for (int o = 0; o < kDsOutputs; ++o)
    for (int k = 0; k < kBezierCoefficients; ++k) out.alpha_ds[o][k] = blend(a.alpha_ds[o][k], b.alpha_ds[o][k], w);
  for (int o = 0; o < kSsOutputs; ++o)
    for (int k = 0; k < kBezierCoefficients; ++k) out.alpha_ss[o][k] = blend(a.alpha_ss[o][k], b.alpha_ss[o][k], w);
}

}  // namespace

// Validity as stated in the header: bounded count, storage present, speeds finite and strictly
// increasing (so every bracket of interpolate_gait has a positive width).
bool gait_library_is_valid(const GaitLibrary& library) {
  if (library.entries == nullptr || library.num_entries < 1 || library.num_entries > kMaxGaitLibraryEntries)
    return false;
  for (int i = 0; i < library.num_entries && i < kMaxGaitLibraryEntries; ++i) {
    if (!std::isfinite(library.entries[i].vx_mps)) return false;
    if (i > 0 && !(library.entries[i].vx_mps > library.entries[i - 1].vx_mps)) return false;
  }
  return true;
}

// Bracketing search (linear: at most kMaxGaitLibraryEntries speeds) then the blend of the header.
GaitInterpolationStatus interpolate_gait(const GaitLibrary& library, double vx_mps, GaitLibraryEntry& out) {
  if (!gait_library_is_valid(library)) return GaitInterpolationStatus::kInvalidLibrary;
  const int n = library.num_entries;
  const GaitLibraryEntry* e = library.entries;
  if (!std::isfinite(vx_mps)) {
    int nearest = 0;
    for (int i = 1; i < n && i < kMaxGaitLibraryEntries; ++i)
      if (std::fabs(e[i].vx_mps) < std::fabs(e[nearest].vx_mps)) nearest = i;
    out = e[nearest];
    return GaitInterpolationStatus::kNonFiniteCommand;
  }
  if (vx_mps < e[0].vx_mps) {
    out = e[0];
    return GaitInterpolationStatus::kClampedLow;
  }
  if (vx_mps > e[n - 1].vx_mps) {
    out = e[n - 1];
    return GaitInterpolationStatus::kClampedHigh;
  }
  // Here e[0].vx ≤ vx ≤ e[n−1].vx: find the first i with vx ≤ e[i].vx.
  int hi = 0;
  while (hi < n - 1 && hi < kMaxGaitLibraryEntries - 1 && vx_mps > e[hi].vx_mps) ++hi;
  if (vx_mps == e[hi].vx_mps) {
    out = e[hi];
    return GaitInterpolationStatus::kOk;
  }
  const GaitLibraryEntry& a = e[hi - 1];
  const GaitLibraryEntry& b = e[hi];
  const double w = (vx_mps - a.vx_mps) / (b.vx_mps - a.vx_mps);
  blend_entries(a, b, w, out);
  out.vx_mps = vx_mps;
  return GaitInterpolationStatus::kOk;
}

}  // namespace gaits
