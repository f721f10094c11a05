#include "host_sim/scenario/terrain.hpp"

#include <cmath>
#include <cstdio>

namespace host_sim {

namespace {

std::string num(double v) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// Inserts `attributes` (with a leading blank) before the closing "/>" of the element at `at`.
bool add_attributes(std::string& xml, size_t at, const std::string& attributes) {
  const size_t close = xml.find("/>", at);
  if (close == std::string::npos) return false;
  xml.insert(close, attributes);
  return true;
}

// Replaces the value of attribute `name` of the element starting at `at`, or adds it.
bool set_attribute(std::string& xml, size_t at, const std::string& name, const std::string& value) {
  const size_t close = xml.find("/>", at);
  if (close == std::string::npos) return false;
  const std::string key = " " + name + "=\"";
  const size_t found = xml.find(key, at);
  if (found != std::string::npos && found < close) {
    const size_t begin = found + key.size();
    const size_t end = xml.find('"', begin);
    xml.replace(begin, end - begin, value);
    return true;
  }
  return add_attributes(xml, at, key + value + "\"");
}

// Lattice value in [0, 1) from the seed and integer coordinates (splitmix64 of a mixed key), so
// the terrain does not depend on the standard library's random distributions.
double lattice_value(int64_t i, int64_t j, uint64_t seed) {
  uint64_t z = seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(i) * 0xBF58476D1CE4E5B9ull +
               static_cast<uint64_t>(j) * 0x94D049BB133111EBull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (1.0 / 9007199254740992.0);
}

double smoothstep(double t) { return t * t * (3.0 - 2.0 * t); }

}  // namespace

double rough_terrain_height_m(double x_m, double y_m, double amplitude_m, uint64_t seed) {
  // Value noise: random heights on a 25 cm lattice, smoothstep-interpolated between them.
  const double u = x_m / kRoughBumpSpacing_m;
  const double v = y_m / kRoughBumpSpacing_m;
  const double fu = std::floor(u);
  const double fv = std::floor(v);
  const int64_t i = static_cast<int64_t>(fu);
  const int64_t j = static_cast<int64_t>(fv);
  const double su = smoothstep(u - fu);
  const double sv = smoothstep(v - fv);
  const double h0 = lattice_value(i, j, seed) + su * (lattice_value(i + 1, j, seed) - lattice_value(i, j, seed));
  const double h1 = lattice_value(i, j + 1, seed) + su * (lattice_value(i + 1, j + 1, seed) - lattice_value(i, j + 1, seed));
  const double noise = h0 + sv * (h1 - h0);
  // Flat where the robot starts, blending into the bumps over 0.3 m.
  const double r = std::sqrt(x_m * x_m + y_m * y_m);
  const double blend = smoothstep(std::fmin(1.0, std::fmax(0.0, (r - kRoughFlatRadius_m) / 0.3)));
  return amplitude_m * blend * noise;
}

std::string apply_terrain_to_mjcf(const std::string& mjcf, const Terrain& terrain, std::string* error) {
  std::string xml = mjcf;
  const size_t floor = xml.find("<geom name=\"floor\"");
  const size_t worldbody = xml.find("<worldbody>");
  if (floor == std::string::npos || worldbody == std::string::npos || worldbody > floor) {
    if (error) *error = "terrain: the MJCF has no <geom name=\"floor\"> in its worldbody";
    return "";
  }
  const std::string ground_contact = " contype=\"0\" conaffinity=\"15\" condim=\"3\"";
  std::string friction;
  if (terrain.floor_friction > 0.0) {
    friction = " friction=\"" + num(terrain.floor_friction) + " 0.005 0.0001\" priority=\"1\"";
  }

  // Extra ground geoms after the floor line.
  std::string extra;
  std::string assets;
  switch (terrain.kind) {
    case TerrainKind::kFlat:
      break;
    case TerrainKind::kSlope: {
      const std::string zaxis = num(-std::sin(terrain.slope_rad)) + " 0 " + num(std::cos(terrain.slope_rad));
      set_attribute(xml, floor, "zaxis", zaxis);
      break;
    }
    case TerrainKind::kRough: {
      set_attribute(xml, floor, "pos", "0 0 -0.02");
      assets += "    <hfield name=\"" + std::string(kRoughTerrainName) + "\" nrow=\"" + std::to_string(kRoughSamples) +
                "\" ncol=\"" + std::to_string(kRoughSamples) + "\" size=\"" + num(kRoughHalfSize_m) + " " +
                num(kRoughHalfSize_m) + " " + num(terrain.rough_amplitude_m) + " 0.1\"/>\n";
      extra += "    <geom name=\"" + std::string(kRoughTerrainName) + "\" type=\"hfield\" hfield=\"" +
               kRoughTerrainName + "\" pos=\"0 0 0\"" + ground_contact + friction + " material=\"scenario-ground\"/>\n";
      break;
    }
    case TerrainKind::kStep: {
      const double length_m = 5.0;
      extra += "    <geom name=\"" + std::string(kStepTerrainName) + "\" type=\"box\" size=\"" + num(0.5 * length_m) +
               " 5 " + num(0.5 * terrain.step_height_m) + "\" pos=\"" + num(terrain.step_x_m + 0.5 * length_m) +
               " 0 " + num(0.5 * terrain.step_height_m) + "\"" + ground_contact + friction +
               " rgba=\"0.55 0.45 0.35 1\"/>\n";
      break;
    }
  }
  if (!friction.empty()) {
    set_attribute(xml, floor, "friction", num(terrain.floor_friction) + " 0.005 0.0001");
    set_attribute(xml, floor, "priority", "1");
  }
  set_attribute(xml, floor, "material", "scenario-ground");
  const size_t floor_end = xml.find('\n', floor);
  xml.insert(floor_end + 1, extra);

  // Visual-only assets, before the worldbody.
  const std::string visual =
      "  <visual>\n"
      "    <headlight ambient=\"0.35 0.35 0.35\" diffuse=\"0.55 0.55 0.55\" specular=\"0.1 0.1 0.1\"/>\n"
      "    <global offwidth=\"1920\" offheight=\"1080\"/>\n"
      "    <quality shadowsize=\"2048\"/>\n"
      "  </visual>\n"
      "  <asset>\n"
      "    <texture name=\"scenario-sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.55 0.7 0.9\" rgb2=\"0.1 0.15 0.25\" width=\"64\" height=\"64\"/>\n"
      "    <texture name=\"scenario-ground\" type=\"2d\" builtin=\"checker\" rgb1=\"0.32 0.36 0.4\" rgb2=\"0.22 0.25 0.28\" width=\"128\" height=\"128\"/>\n"
      "    <material name=\"scenario-ground\" texture=\"scenario-ground\" texrepeat=\"10 10\" reflectance=\"0.05\"/>\n" +
      assets + "  </asset>\n";
  xml.insert(worldbody, visual);
  const size_t body = xml.find("<body", xml.find("<worldbody>"));
  if (body != std::string::npos) {
    const size_t line = xml.rfind('\n', body);
    xml.insert(line + 1, "    <light name=\"scenario-sun\" directional=\"true\" castshadow=\"true\" pos=\"0 0 5\" dir=\"-0.3 0.3 -1\" diffuse=\"0.5 0.5 0.5\"/>\n");
  }
  return xml;
}

bool fill_terrain_heightfield(mjModel* model, const Terrain& terrain, uint64_t scenario_seed) {
  if (terrain.kind != TerrainKind::kRough) return true;
  const int hfield = mj_name2id(model, mjOBJ_HFIELD, kRoughTerrainName);
  if (hfield < 0) return false;
  const int rows = model->hfield_nrow[hfield];
  const int cols = model->hfield_ncol[hfield];
  const double rx = model->hfield_size[4 * hfield + 0];
  const double ry = model->hfield_size[4 * hfield + 1];
  const uint64_t seed = terrain.rough_seed != 0 ? terrain.rough_seed : scenario_seed;
  float* data = model->hfield_data + model->hfield_adr[hfield];
  // MuJoCo's layout: row r spans y from -ry (r = 0) to +ry, column c spans x from -rx to +rx.
  for (int r = 0; r < rows; ++r) {
    const double y = -ry + 2.0 * ry * r / (rows - 1);
    for (int c = 0; c < cols; ++c) {
      const double x = -rx + 2.0 * rx * c / (cols - 1);
      data[r * cols + c] = static_cast<float>(rough_terrain_height_m(x, y, 1.0, seed));
    }
  }
  return true;
}

}  // namespace host_sim
