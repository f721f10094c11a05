#pragma once
// Headless rendering of the simulation with MuJoCo's own OpenGL renderer (mjr_*) into an OSMesa
// (Mesa software) context: no display, no GPU. libOSMesa is loaded at run time (dlopen) so that
// programs that do not render need neither the library nor a link flag; MuJoCo 2.2's GL loader
// finds the current OSMesa context through OSMesaGetProcAddress.
//
// The camera tracks the pelvis (look-at point above its ground position). Robot geoms are
// coloured per leg in the scene only (the model is not changed).
#include <mujoco/mujoco.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace host_sim {

struct CameraView {
  double distance_m = 3.2;
  double azimuth_deg = 140.0;
  double elevation_deg = -12.0;
  double lookat_height_m = 0.6;
};

class OffscreenRenderer {
 public:
  // Needs `model` to outlive the renderer; raises the model's offscreen buffer size if smaller
  // than width × height. Returns nullptr and `error` if OSMesa or the GL context is unavailable.
  static std::unique_ptr<OffscreenRenderer> create(mjModel* model, int width, int height, std::string* error);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders `data` with the camera tracking body `track_body`; `rgb` gets width × height × 3
  // bytes, top row first.
  void render(const mjData* data, int track_body, const CameraView& view, std::vector<uint8_t>* rgb);

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  OffscreenRenderer() = default;
  mjModel* model_ = nullptr;
  int width_ = 0, height_ = 0;
  void* library_ = nullptr;
  void* context_ = nullptr;
  void (*destroy_context_)(void*) = nullptr;
  unsigned char (*make_current_)(void*, void*, unsigned, int, int) = nullptr;
  std::vector<uint8_t> color_buffer_;  // OSMesa's default framebuffer (unused: we draw offscreen)
  std::vector<uint8_t> flipped_;
  std::vector<float> geom_rgba_;       // per model geom, the colour used in renders
  mjvScene scene_;
  mjvCamera camera_;
  mjvOption option_;
  mjrContext context_gl_;
  bool scene_made_ = false, context_made_ = false;
};

}  // namespace host_sim
