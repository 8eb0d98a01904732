#include "app/world/terrain_probe.hpp"

#include "app/world/world_builder.hpp"

namespace rh1 {

double terrainHeight(const mjModel* m, const mjData* d, double x, double y) {
  constexpr double kTop = 100.0;  // [m] above anything a scenario builds
  mjtByte groups[mjNGROUP] = {0};
  groups[kTerrainGroup] = 1;
  const mjtNum start[3] = {x, y, kTop};
  const mjtNum down[3] = {0, 0, -1};
  int geom = -1;
  const mjtNum dist = mj_ray(m, d, start, down, groups, 1, -1, &geom);
  return dist < 0 ? 0.0 : kTop - dist;
}

}  // namespace rh1
