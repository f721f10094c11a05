// The PNG writer against an independent decoder: MuJoCo loads PNG textures with lodepng, so a
// texture read from our file must hold our pixels. Checksums against their published check values.
#include <mujoco/mujoco.h>

#include <cstdio>
#include <string>
#include <vector>

#include "host_sim/render/png_writer.hpp"

#include "CppUTest/TestHarness.h"

TEST_GROUP(PngWriter){};

TEST(PngWriter, ChecksumsMatchTheirStandardCheckValues) {
  const std::string check = "123456789";
  const auto* bytes = reinterpret_cast<const uint8_t*>(check.data());
  UNSIGNED_LONGS_EQUAL(0xCBF43926u, host_sim::crc32_png(bytes, check.size()));  // CRC-32/ISO-HDLC
  UNSIGNED_LONGS_EQUAL(0x091E01DEu, host_sim::adler32(bytes, check.size()));
}

TEST(PngWriter, MujocoDecodesOurFileToTheSamePixels) {
  // 300 × 230 RGB: more than one 64 KiB stored block, odd sizes.
  const int w = 300, h = 230;
  std::vector<uint8_t> rgb(static_cast<size_t>(w) * h * 3);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = &rgb[3 * (y * w + x)];
      p[0] = static_cast<uint8_t>(x);
      p[1] = static_cast<uint8_t>(y);
      p[2] = static_cast<uint8_t>((x * 7 + y * 13) & 0xFF);
    }
  }
  const std::string png = "/tmp/cassie_test_png_writer.png";
  std::string error;
  CHECK_TEXT(host_sim::write_png_rgb(png, w, h, rgb.data(), &error), error.c_str());
  const std::string xml_path = "/tmp/cassie_test_png_writer.xml";
  std::FILE* f = std::fopen(xml_path.c_str(), "w");
  std::fprintf(f, "<mujoco><asset><texture name=\"t\" type=\"2d\" file=\"%s\"/></asset><worldbody/></mujoco>", png.c_str());
  std::fclose(f);
  char message[1000] = {};
  mjModel* m = mj_loadXML(xml_path.c_str(), nullptr, message, sizeof message);
  CHECK_TEXT(m != nullptr, message);
  LONGS_EQUAL(w, m->tex_width[0]);
  LONGS_EQUAL(h, m->tex_height[0]);
  int mismatches = 0;
  for (size_t i = 0; i < rgb.size(); ++i) mismatches += m->tex_rgb[m->tex_adr[0] + i] != rgb[i];
  LONGS_EQUAL(0, mismatches);
  mj_deleteModel(m);
  std::remove(png.c_str());
  std::remove(xml_path.c_str());
}
