#include "render/scene_markers.hpp"

#include <stdexcept>
#include <string>

namespace render {
namespace {

// the next free slot, or nullptr: writing past maxgeom would corrupt the heap
mjvGeom* nextGeom(mjvScene& scene) {
  if (scene.ngeom >= scene.maxgeom) {
    return nullptr;
  }
  return &scene.geoms[scene.ngeom++];
}

// markers are decoration: no model object behind them, not selectable
void markAsDecor(mjvGeom* geom) {
  geom->category = mjCAT_DECOR;
  geom->objtype = mjOBJ_UNKNOWN;
  geom->objid = -1;
  geom->segid = -1;
}

}  // namespace

mjvGeom* addMarker(mjvScene& scene, mjtGeom type, const mjtNum size[3], const mjtNum pos[3],
                   const float rgba[4], const mjtNum mat[9]) {
  mjvGeom* geom = nextGeom(scene);
  if (!geom) {
    return nullptr;
  }
  mjv_initGeom(geom, type, size, pos, mat, rgba);
  markAsDecor(geom);
  return geom;
}

mjvGeom* addConnector(mjvScene& scene, mjtGeom type, mjtNum width, const mjtNum from[3],
                      const mjtNum to[3], const float rgba[4]) {
  // mjv_makeConnector rejects other types with mju_error, which would exit the process
  const bool connector = type == mjGEOM_CAPSULE || type == mjGEOM_CYLINDER ||
                         type == mjGEOM_ARROW || type == mjGEOM_ARROW1 || type == mjGEOM_ARROW2 ||
                         type == mjGEOM_LINE;
  if (!connector) {
    throw std::invalid_argument("addConnector: geom type " + std::to_string(type) +
                                " cannot connect two points");
  }
  mjvGeom* geom = nextGeom(scene);
  if (!geom) {
    return nullptr;
  }
  // mjv_makeConnector sets type, size, pos and mat; everything else comes from initGeom
  mjv_initGeom(geom, type, nullptr, nullptr, nullptr, rgba);
  mjv_makeConnector(geom, type, width, from[0], from[1], from[2], to[0], to[1], to[2]);
  markAsDecor(geom);
  return geom;
}

}  // namespace render
