#include "app/world/terrain_probe.hpp"

#include "app/world/world_builder.hpp"

namespace rh1 {
namespace {

constexpr double kTop = 100.0;  // [m] above anything a scenario builds

// whether mj_ray with only the terrain group on, static geoms on and no body excluded
// would test geom g (MuJoCo's ray_eliminate with those arguments): invisible geoms never,
// planes and height fields always, others by their group
bool rayTests(const mjModel* m, int g) {
  const int material = m->geom_matid[g];
  if (material < 0 && m->geom_rgba[4 * g + 3] == 0) return false;
  if (material >= 0 && m->mat_rgba[4 * material + 3] == 0) return false;
  if (m->geom_type[g] == mjGEOM_PLANE || m->geom_type[g] == mjGEOM_HFIELD) return true;
  int group = m->geom_group[g];
  group = group < 0 ? 0 : group > mjNGROUP - 1 ? mjNGROUP - 1 : group;
  return group == kTerrainGroup;
}

}  // namespace

TerrainProbe::TerrainProbe(const mjModel* m) : m_(m) {
  for (int g = 0; g < m->ngeom; ++g)
    if (rayTests(m, g)) geoms_.push_back(g);
}

double TerrainProbe::height(const mjData* d, double x, double y) const {
  const mjtNum start[3] = {x, y, kTop};
  const mjtNum down[3] = {0, 0, -1};
  // mj_ray's loop over the listed geoms: the nearest hit, the first of equal ones
  mjtNum dist = -1;
  for (const int g : geoms_) {
    mjtNum hit;
    if (m_->geom_type[g] == mjGEOM_MESH)
      hit = mj_rayMesh(m_, d, g, start, down);
    else if (m_->geom_type[g] == mjGEOM_HFIELD)
      hit = mj_rayHfield(m_, d, g, start, down);
    else
      hit = mju_rayGeom(d->geom_xpos + 3 * g, d->geom_xmat + 9 * g, m_->geom_size + 3 * g,
                        start, down, m_->geom_type[g]);
    if (hit >= 0 && (hit < dist || dist < 0)) dist = hit;
  }
  return dist < 0 ? 0.0 : kTop - dist;
}

}  // namespace rh1
