// Headless rendering through OSMesa: a frame of the standing robot shows the robot (the left leg's
// orange) in front of the sky and floor, and the camera follows the pelvis.
#include <memory>
#include <string>
#include <vector>

#include "host_sim/render/offscreen_renderer.hpp"
#include "host_sim/scenario/scenario_setup.hpp"

#include "CppUTest/TestHarness.h"

namespace {
// Pixels of the right leg's orange (0.9, 0.5, 0.2) under lighting; sky and floor are blue/grey.
int orange_pixels(const std::vector<uint8_t>& rgb) {
  int n = 0;
  for (size_t i = 0; i + 2 < rgb.size(); i += 3) {
    const int r = rgb[i], g = rgb[i + 1], b = rgb[i + 2];
    if (r > 100 && r > g + 40 && g > b + 30) ++n;
  }
  return n;
}
}  // namespace

TEST_GROUP(OffscreenRenderer){};

// Mesa's OSMesa keeps its framebuffer objects after the context is destroyed (480 B per context
// in Debian's Mesa 22.3, inside libOSMesa), which LeakSanitizer reports at exit: the sanitised
// build skips this test; the plain build runs it.
#if defined(__SANITIZE_ADDRESS__)
IGNORE_TEST(OffscreenRenderer, RendersTheRobotHeadlessly) {
#else
TEST(OffscreenRenderer, RendersTheRobotHeadlessly) {
#endif
  host_sim::Scenario scenario;
  scenario.hold_pelvis = true;
  std::string error;
  auto sim = host_sim::create_scenario_sim(scenario, &error);
  CHECK_TEXT(sim != nullptr, error.c_str());
  auto renderer = host_sim::OffscreenRenderer::create(sim->model(), 160, 120, &error);
  CHECK_TEXT(renderer != nullptr, error.c_str());
  const int pelvis = mj_name2id(sim->model(), mjOBJ_BODY, "cassie-pelvis");
  std::vector<uint8_t> rgb;
  renderer->render(sim->data(), pelvis, host_sim::CameraView{}, &rgb);
  LONGS_EQUAL(160 * 120 * 3, rgb.size());
  const int robot = orange_pixels(rgb);
  CHECK_TEXT(robot > 20, ("right-leg pixels: " + std::to_string(robot)).c_str());
  // Sky at the top row is brighter than the floor at the bottom row.
  int top = 0, bottom = 0;
  for (int x = 0; x < 160; ++x) {
    top += rgb[3 * x + 2];
    bottom += rgb[3 * (119 * 160 + x) + 2];
  }
  CHECK(top > bottom);
  // Looking 20 m away from the robot shows no robot.
  host_sim::CameraView away;
  away.distance_m = 0.5;
  away.azimuth_deg = -40.0;  // camera between the robot and the horizon, looking away
  away.elevation_deg = 0.0;
  sim->data()->xpos[3 * pelvis] += 20.0;  // the tracked point only (no mj_forward)
  renderer->render(sim->data(), pelvis, away, &rgb);
  LONGS_EQUAL(0, orange_pixels(rgb));
}
