// RAII owner of an OSMesa (off-screen Mesa) OpenGL context.
//
// OSMesa renders into a plain memory buffer on the CPU (llvmpipe), so the bench can record
// videos on machines with no display and no GPU. MuJoCo 2.2 does not create GL contexts
// itself: mjr_makeContext expects one to be current already and resolves GL entry points
// through whichever *GetProcAddress it finds in the process (see render/README.md).
#pragma once

#include <vector>

// from GL/osmesa.h; declared here so users of this header do not pull in the GL headers
struct osmesa_context;

namespace render {

class OsmesaContext {
 public:
  // Creates an RGBA context with a 24-bit depth and an 8-bit stencil buffer, backed by a
  // width x height colour buffer, and makes it current on the calling thread.
  // Throws std::invalid_argument on a bad size, std::runtime_error if OSMesa fails.
  OsmesaContext(int width, int height);
  ~OsmesaContext();

  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Makes this context current on the calling thread (a context may be current on one
  // thread at a time). Throws std::runtime_error if OSMesa refuses.
  void makeCurrent();

  // True if this context is the calling thread's current one.
  bool isCurrent() const;

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  osmesa_context* context_ = nullptr;
  int width_;
  int height_;
  std::vector<unsigned char> color_buffer_;  // RGBA8, OSMesa draws the default framebuffer here
};

}  // namespace render
