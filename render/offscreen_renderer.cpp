#include "render/offscreen_renderer.hpp"

#include <GL/gl.h>
#include <GL/glext.h>
#include <dlfcn.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>

namespace render {
namespace {

// H.264 in yuv420p stores chroma at half resolution, so odd sizes cannot be encoded
int requireEvenSide(const char* name, int pixels) {
  if (pixels <= 0 || pixels % 2 != 0) {
    throw std::invalid_argument(std::string("renderer: ") + name + " must be a positive even " +
                                "number of pixels, got " + std::to_string(pixels));
  }
  return pixels;
}

bool hasExtension(const char* extensions, const char* name) {
  const std::size_t length = std::strlen(name);
  for (const char* at = extensions; (at = std::strstr(at, name)) != nullptr; at += length) {
    const bool starts = at == extensions || at[-1] == ' ';
    const bool ends = at[length] == ' ' || at[length] == '\0';
    if (starts && ends) {
      return true;
    }
  }
  return false;
}

// mjr_makeContext reports missing GL features with mju_error, which exits the process by
// default; checking them here first turns them into exceptions the bench can report.
void checkGlForMujoco(int width, int height) {
  // MuJoCo 2.2's loader takes the first of eglGetProcAddress, OSMesaGetProcAddress,
  // glXGetProcAddressARB visible in the process; with libEGL loaded it would bind GL calls
  // to EGL's dispatch, which has no current context, and draw nothing
  if (dlsym(RTLD_DEFAULT, "eglGetProcAddress") != nullptr) {
    throw std::runtime_error(
        "renderer: libEGL is loaded into this process, so MuJoCo 2.2 would load OpenGL "
        "through EGL instead of OSMesa; do not link libEGL into the bench");
  }

  const char* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const char* extensions = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  if (!version || !extensions) {
    throw std::runtime_error("renderer: no OpenGL context is current");
  }
  if (!hasExtension(extensions, "GL_ARB_framebuffer_object")) {
    throw std::runtime_error(std::string("renderer: MuJoCo needs GL_ARB_framebuffer_object, ") +
                             "which OpenGL " + version + " does not offer");
  }

  GLint max_side = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_side);
  if (width > max_side || height > max_side) {
    std::ostringstream message;
    message << "renderer: " << width << "x" << height << " exceeds the largest offscreen buffer "
            << "OpenGL allows (" << max_side << " per side)";
    throw std::runtime_error(message.str());
  }
}

}  // namespace

OffscreenRenderer::OffscreenRenderer(const mjModel* model, int width, int height,
                                     const RenderOptions& options)
    : model_(model),
      width_(requireEvenSide("width", width)),
      height_(requireEvenSide("height", height)),
      gl_(width, height) {
  if (!model_) {
    throw std::invalid_argument("renderer: model is null");
  }
  if (options.max_geoms <= 0) {
    throw std::invalid_argument("renderer: max_geoms must be positive");
  }
  if (options.shadow_size < 0) {
    throw std::invalid_argument("renderer: shadow_size must be >= 0");
  }
  checkGlForMujoco(width_, height_);
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);

  // buffers first: nothing below may throw once MuJoCo has allocated GL and scene memory
  const std::size_t frame_bytes = static_cast<std::size_t>(width_) * height_ * 3;
  bottom_up_.resize(frame_bytes);
  frame_.resize(frame_bytes);

  // mjr_makeContext sizes the offscreen buffer and the shadow map from the model's <visual>
  // (offwidth, offheight, offsamples, shadowsize) and 2.2 cannot resize them afterwards, so
  // hand it a copy of the model asking for what we need; the context keeps no pointer into
  // the model
  std::unique_ptr<mjModel, decltype(&mj_deleteModel)> sized(mj_copyModel(nullptr, model_),
                                                            mj_deleteModel);
  if (!sized) {
    throw std::runtime_error("renderer: could not copy the model");
  }
  sized->vis.global.offwidth = width_;
  sized->vis.global.offheight = height_;
  sized->vis.quality.offsamples =
      std::clamp(options.multisamples, 0, static_cast<int>(max_samples));
  if (options.shadow_size > 0) {
    sized->vis.quality.shadowsize = options.shadow_size;
  }
  GLint max_texture = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
  if (sized->vis.quality.shadowsize > max_texture) {
    throw std::runtime_error("renderer: shadow map size " +
                             std::to_string(sized->vis.quality.shadowsize) +
                             " exceeds OpenGL's largest texture (" + std::to_string(max_texture) +
                             "); lower <quality shadowsize> or RenderOptions::shadow_size");
  }

  // visualisation state: defaults, then the options that matter for the bench
  mjv_defaultOption(&options_);
  mjv_defaultPerturb(&perturb_);
  mjv_defaultScene(&scene_);
  mjv_makeScene(model_, &scene_, options.max_geoms);
  scene_.flags[mjRND_SHADOW] = options.shadows ? 1 : 0;

  // GPU state, drawing into the offscreen framebuffer object rather than OSMesa's buffer,
  // which has no multisampling
  mjr_defaultContext(&context_);
  mjr_makeContext(sized.get(), &context_, options.font_scale);
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
}

OffscreenRenderer::~OffscreenRenderer() {
  // GL objects can only be deleted while their context is current; if that fails the
  // context's destruction frees them anyway
  try {
    gl_.makeCurrent();
    mjr_freeContext(&context_);
  } catch (const std::exception&) {
  }
  mjv_freeScene(&scene_);
}

const std::vector<std::uint8_t>& OffscreenRenderer::render(const mjData* data, mjvCamera& camera,
                                                           const RenderHooks& hooks) {
  if (!data) {
    throw std::invalid_argument("renderer: data is null");
  }
  gl_.makeCurrent();

  // abstract scene from the state; MuJoCo 2.2 takes mjData* non-const only to record
  // warnings (e.g. a full scene) and to use its scratch stack, which it restores
  mjv_updateScene(model_, const_cast<mjData*>(data), &options_, &perturb_, &camera, mjCAT_ALL,
                  &scene_);
  if (hooks.add_geoms) {
    hooks.add_geoms(scene_);
  }

  // draw the 3D scene, then the caller's 2D overlays on top of it
  const mjrRect viewport = {0, 0, width_, height_};
  mjr_setBuffer(mjFB_OFFSCREEN, &context_);
  mjr_render(viewport, &scene_, &context_);
  if (hooks.overlay) {
    hooks.overlay(viewport, context_);
  }

  // read back (resolving multisamples) and flip: GL's first row is the bottom one
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &context_);
  const int gl_error = mjr_getError();
  if (gl_error != 0) {
    std::ostringstream message;
    message << "renderer: OpenGL error 0x" << std::hex << gl_error << " while rendering";
    throw std::runtime_error(message.str());
  }
  const std::size_t row_bytes = static_cast<std::size_t>(width_) * 3;
  for (int row = 0; row < height_; ++row) {
    std::memcpy(&frame_[row * row_bytes], &bottom_up_[(height_ - 1 - row) * row_bytes], row_bytes);
  }
  return frame_;
}

}  // namespace render
