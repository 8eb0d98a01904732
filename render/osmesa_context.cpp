#include "render/osmesa_context.hpp"

#include <GL/osmesa.h>

#include <cstddef>
#include <stdexcept>
#include <string>

namespace render {

OsmesaContext::OsmesaContext(int width, int height) : width_(width), height_(height) {
  // OSMesa has no hard limit of its own below GL_MAX_RENDERBUFFER_SIZE; 16384 is llvmpipe's
  constexpr int kMaxSide = 16384;  // [px]
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide) {
    throw std::invalid_argument("OSMesa context: size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is out of range (1.." +
                                std::to_string(kMaxSide) + " per side)");
  }
  color_buffer_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);

  // RGBA colour, 24-bit depth, 8-bit stencil (MuJoCo's renderer uses the stencil for
  // reflections), no accumulation buffer, no context to share objects with
  context_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!context_) {
    throw std::runtime_error(
        "OSMesa: could not create an RGBA context with 24-bit depth and 8-bit stencil "
        "(is the Debian package 'libosmesa6' installed?)");
  }
  try {
    makeCurrent();
  } catch (...) {
    OSMesaDestroyContext(context_);
    throw;
  }
}

OsmesaContext::~OsmesaContext() {
  // release the thread's binding first so no thread is left current on a dead context
  if (isCurrent()) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  }
  OSMesaDestroyContext(context_);
}

void OsmesaContext::makeCurrent() {
  if (isCurrent()) {
    return;
  }
  if (!OSMesaMakeCurrent(context_, color_buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error("OSMesa: could not make the " + std::to_string(width_) + "x" +
                             std::to_string(height_) + " context current");
  }
}

bool OsmesaContext::isCurrent() const {
  return OSMesaGetCurrentContext() == context_;
}

}  // namespace render
