#pragma once
// Terrain of a scenario, applied to the generated simulation MJCF before it is compiled:
//   flat   the generated floor plane;
//   slope  the floor plane tilted about world y (uphill towards +x), still through the origin so
//          the robot starts with its feet where they were;
//   rough  a heightfield (10 m × 10 m, 10 cm cells) of smooth random bumps of the given amplitude,
//          flat within 0.4 m of the origin (the start), the plane lowered 2 cm beneath it; the
//          heights are written into the compiled model by fill_terrain_heightfield();
//   step   a box of the given height whose edge is at x (it extends 5 m towards +x);
// and a floor friction (low-friction floors): every ground geom gets the sliding friction and
// priority 1, so MuJoCo uses the ground's friction for its contacts instead of the larger of the
// two geoms'.
// Visual-only additions (a checker floor material, a sky, a headlight, an offscreen buffer size)
// make rendered frames readable; they do not change the dynamics.
#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>

#include "host_sim/scenario/scenario.hpp"

namespace host_sim {

constexpr const char* kRoughTerrainName = "terrain-rough";  // hfield asset and geom
constexpr const char* kStepTerrainName = "terrain-step";    // box geom
constexpr double kRoughHalfSize_m = 5.0;
constexpr int kRoughSamples = 101;                          // per side: 10 cm cells
constexpr double kRoughFlatRadius_m = 0.4;
constexpr double kRoughBumpSpacing_m = 0.25;

// Returns `mjcf` with the terrain applied, or "" and `error` if the MJCF lacks the floor.
std::string apply_terrain_to_mjcf(const std::string& mjcf, const Terrain& terrain, std::string* error);

// Writes the rough terrain's heights (normalised to [0, 1]; MuJoCo scales by the amplitude) into
// a model compiled from apply_terrain_to_mjcf(). Deterministic for a given seed. Returns false if
// the terrain is rough and the model has no matching heightfield; true (and does nothing) for
// other terrains.
bool fill_terrain_heightfield(mjModel* model, const Terrain& terrain, uint64_t scenario_seed);

// Height of the rough terrain's surface above its base at (x, y) [m], the function sampled into
// the heightfield (for tests and plots).
double rough_terrain_height_m(double x_m, double y_m, double amplitude_m, uint64_t seed);

}  // namespace host_sim
