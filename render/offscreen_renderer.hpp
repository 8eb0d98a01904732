// Renders a MuJoCo scene off-screen and returns RGB24 frames, top row first.
//
// Each renderer owns its OSMesa context, the MuJoCo visualisation state (mjvScene,
// mjvOption) and the GPU-side state (mjrContext). The frame size does not depend on the
// model's <visual><global offwidth offheight>: the offscreen buffer is made for the
// requested size (MuJoCo 2.2 has no mjr_resizeOffscreen; see render/README.md).
#pragma once

#include <mujoco/mujoco.h>

#include <cstdint>
#include <functional>
#include <vector>

#include "render/osmesa_context.hpp"

namespace render {

struct RenderOptions {
  bool shadows = true;   // shadow mapping: about 3x slower on llvmpipe, see the benchmark
  int multisamples = 4;  // MSAA samples of the offscreen buffer; 0 disables, clamped to GL's
  int shadow_size = 0;   // [px] side of the shadow map; 0 keeps the model's <quality shadowsize>
                         // (4096 by default: 2-3x slower than 1024 on llvmpipe)
  int font_scale = mjFONTSCALE_100;  // for 2D overlays (mjr_overlay, mjr_figure)
  int max_geoms = 5000;              // capacity of the scene, model geoms and user markers together
};

// Optional callbacks that let the caller decorate a frame.
struct RenderHooks {
  // Runs after mjv_updateScene and before mjr_render: append decorative geoms (ZMP, COM,
  // footstep markers) with render/scene_markers.hpp, which checks the scene's capacity.
  std::function<void(mjvScene&)> add_geoms;
  // Runs after mjr_render and before the pixels are read: draw 2D overlays (mjr_overlay
  // text, mjr_figure strip charts) into the viewport, whose origin is the bottom-left corner.
  std::function<void(const mjrRect& viewport, const mjrContext& context)> overlay;
};

class OffscreenRenderer {
 public:
  // `model` must outlive the renderer. width and height must be positive and even (H.264 in
  // yuv420p needs even sizes). Throws std::invalid_argument on bad sizes and
  // std::runtime_error if OpenGL cannot provide what MuJoCo needs.
  OffscreenRenderer(const mjModel* model, int width, int height, const RenderOptions& options = {});
  ~OffscreenRenderer();

  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders `data` seen by `camera` and returns width*height*3 bytes of RGB, top row first.
  // The reference stays valid until the next call. `camera` is not const because MuJoCo
  // updates tracking cameras in place. Must be called on the thread that created the
  // renderer, and not while another thread uses `data`.
  const std::vector<std::uint8_t>& render(const mjData* data, mjvCamera& camera,
                                          const RenderHooks& hooks = {});

  int width() const { return width_; }
  int height() const { return height_; }
  int multisamples() const { return context_.offSamples; }  // after clamping to GL's limit
  bool shadows() const { return scene_.flags[mjRND_SHADOW] != 0; }
  int shadowSize() const { return context_.shadowSize; }  // [px]

  // what to draw (frames, contact points, ...): the caller may change these between frames
  mjvOption& visualOptions() { return options_; }

 private:
  const mjModel* model_;
  int width_;
  int height_;
  OsmesaContext gl_;  // first member after the sizes: every GL object below lives in it
  mjvOption options_;
  mjvPerturb perturb_;
  mjvScene scene_;
  mjrContext context_;
  std::vector<std::uint8_t> bottom_up_;  // as mjr_readPixels returns it
  std::vector<std::uint8_t> frame_;      // top row first, as video encoders expect
};

}  // namespace render
