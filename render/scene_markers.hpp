// Decorative markers (ZMP, COM, footsteps, ...) appended to an mjvScene from a
// RenderHooks::add_geoms callback. They are not part of the model: no contacts, no mass.
#pragma once

#include <mujoco/mujoco.h>

namespace render {

// Appends a geom of `type` (mjGEOM_SPHERE, mjGEOM_BOX, ...) with MuJoCo's size convention.
// `mat` is a row-major rotation, nullptr for identity. Returns the new geom, so the caller
// may set a label or emission, or nullptr when the scene is full and the marker was dropped.
mjvGeom* addMarker(mjvScene& scene, mjtGeom type, const mjtNum size[3], const mjtNum pos[3],
                   const float rgba[4], const mjtNum mat[9] = nullptr);

// Appends a connector of `type` (mjGEOM_CAPSULE, mjGEOM_ARROW, mjGEOM_LINE, ...) of the
// given width ([m]; [px] for lines) from `from` to `to`, e.g. a footstep's heading. Returns
// nullptr when the scene is full; throws std::invalid_argument for other geom types.
mjvGeom* addConnector(mjvScene& scene, mjtGeom type, mjtNum width, const mjtNum from[3],
                      const mjtNum to[3], const float rgba[4]);

}  // namespace render
