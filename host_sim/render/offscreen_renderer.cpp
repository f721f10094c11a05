#include "host_sim/render/offscreen_renderer.hpp"

#include <dlfcn.h>

#include <cstring>

namespace host_sim {

namespace {

// From GL/osmesa.h and GL/gl.h (not included: the library is loaded at run time).
constexpr unsigned kOsmesaRgba = 0x1908;       // OSMESA_RGBA = GL_RGBA
constexpr unsigned kGlUnsignedByte = 0x1401;   // GL_UNSIGNED_BYTE
using CreateContextExt = void* (*)(unsigned format, int depth_bits, int stencil_bits, int accum_bits, void* share);
using MakeCurrent = unsigned char (*)(void* context, void* buffer, unsigned type, int width, int height);
using DestroyContext = void (*)(void* context);

}  // namespace

std::unique_ptr<OffscreenRenderer> OffscreenRenderer::create(mjModel* model, int width, int height, std::string* error) {
  std::unique_ptr<OffscreenRenderer> r(new OffscreenRenderer());
  r->model_ = model;
  r->width_ = width;
  r->height_ = height;
  const char* names[] = {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"};
  for (const char* name : names) {
    r->library_ = dlopen(name, RTLD_NOW | RTLD_GLOBAL);
    if (r->library_ != nullptr) break;
  }
  if (r->library_ == nullptr) {
    if (error) *error = std::string("render: cannot load libOSMesa (Debian libosmesa6): ") + dlerror();
    return nullptr;
  }
  auto create_context = reinterpret_cast<CreateContextExt>(dlsym(r->library_, "OSMesaCreateContextExt"));
  auto make_current = reinterpret_cast<MakeCurrent>(dlsym(r->library_, "OSMesaMakeCurrent"));
  r->destroy_context_ = reinterpret_cast<DestroyContext>(dlsym(r->library_, "OSMesaDestroyContext"));
  r->make_current_ = make_current;
  if (create_context == nullptr || make_current == nullptr || r->destroy_context_ == nullptr) {
    if (error) *error = "render: libOSMesa lacks OSMesaCreateContextExt/MakeCurrent/DestroyContext";
    return nullptr;
  }
  r->context_ = create_context(kOsmesaRgba, 24, 8, 0, nullptr);
  if (r->context_ == nullptr) {
    if (error) *error = "render: OSMesaCreateContextExt failed";
    return nullptr;
  }
  r->color_buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
  if (!make_current(r->context_, r->color_buffer_.data(), kGlUnsignedByte, width, height)) {
    if (error) *error = "render: OSMesaMakeCurrent failed";
    return nullptr;
  }
  if (model->vis.global.offwidth < width) model->vis.global.offwidth = width;
  if (model->vis.global.offheight < height) model->vis.global.offheight = height;

  mjv_defaultScene(&r->scene_);
  mjv_defaultCamera(&r->camera_);
  mjv_defaultOption(&r->option_);
  mjr_defaultContext(&r->context_gl_);
  mjv_makeScene(model, &r->scene_, 2000);
  r->scene_made_ = true;
  mjr_makeContext(model, &r->context_gl_, mjFONTSCALE_100);
  r->context_made_ = true;
  if (r->context_gl_.offFBO == 0) {
    if (error) *error = "render: MuJoCo could not create its offscreen framebuffer in the OSMesa context";
    return nullptr;
  }
  mjr_setBuffer(mjFB_OFFSCREEN, &r->context_gl_);
  if (r->context_gl_.currentBuffer != mjFB_OFFSCREEN) {
    if (error) *error = "render: offscreen buffer not available";
    return nullptr;
  }

  // Left leg blue, right leg orange, pelvis grey; ground geoms keep their material.
  r->geom_rgba_.assign(static_cast<size_t>(model->ngeom) * 4, 0.0f);
  for (int g = 0; g < model->ngeom; ++g) {
    float* c = &r->geom_rgba_[4 * g];
    for (int k = 0; k < 4; ++k) c[k] = model->geom_rgba[4 * g + k];
    const int body = model->geom_bodyid[g];
    if (body == 0) continue;
    const char* name = mj_id2name(model, mjOBJ_BODY, body);
    const float left[4] = {0.25f, 0.45f, 0.8f, 1.0f};
    const float right[4] = {0.9f, 0.5f, 0.2f, 1.0f};
    const float pelvis[4] = {0.7f, 0.7f, 0.72f, 1.0f};
    const float* pick = pelvis;
    if (name != nullptr && std::strncmp(name, "left-", 5) == 0) pick = left;
    if (name != nullptr && std::strncmp(name, "right-", 6) == 0) pick = right;
    for (int k = 0; k < 4; ++k) c[k] = pick[k];
  }
  return r;
}

OffscreenRenderer::~OffscreenRenderer() {
  if (context_made_) mjr_freeContext(&context_gl_);
  if (scene_made_) mjv_freeScene(&scene_);
  if (context_ != nullptr && destroy_context_ != nullptr) {
    make_current_(nullptr, nullptr, 0, 0, 0);  // unbind first, so the framebuffer is released too
    destroy_context_(context_);
  }
  // The library stays loaded: MuJoCo's GL loader keeps function pointers into it.
}

void OffscreenRenderer::render(const mjData* data, int track_body, const CameraView& view, std::vector<uint8_t>* rgb) {
  camera_.type = mjCAMERA_FREE;
  camera_.distance = view.distance_m;
  camera_.azimuth = view.azimuth_deg;
  camera_.elevation = view.elevation_deg;
  camera_.lookat[0] = data->xpos[3 * track_body + 0];
  camera_.lookat[1] = data->xpos[3 * track_body + 1];
  camera_.lookat[2] = view.lookat_height_m;
  mjv_updateScene(model_, const_cast<mjData*>(data), &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
  for (int i = 0; i < scene_.ngeom; ++i) {
    mjvGeom& g = scene_.geoms[i];
    if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && g.objid < model_->ngeom && model_->geom_bodyid[g.objid] != 0) {
      for (int k = 0; k < 4; ++k) g.rgba[k] = geom_rgba_[4 * g.objid + k];
    }
  }
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_gl_);
  flipped_.resize(static_cast<size_t>(width_) * height_ * 3);
  mjr_readPixels(flipped_.data(), nullptr, viewport, &context_gl_);
  // OpenGL rows start at the bottom.
  rgb->resize(flipped_.size());
  const size_t stride = static_cast<size_t>(width_) * 3;
  for (int y = 0; y < height_; ++y) {
    std::memcpy(rgb->data() + y * stride, flipped_.data() + (height_ - 1 - y) * stride, stride);
  }
}

}  // namespace host_sim
