#include "app/world/terrain_probe.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "app/world/world_builder.hpp"

namespace rh1 {
namespace {

constexpr double kTop = 100.0;  // [m] above anything a scenario builds
// [m] widening of every bound: the poses' rounding is far below it
constexpr double kSlack = 1e-6;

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

// A geom of the world body sits at its model pose: mj_kinematics puts the world's frame at
// the identity.
TerrainProbe::Footprint TerrainProbe::footprintOf(const mjModel* m, int g) {
  Footprint f;
  const int type = m->geom_type[g];
  if (m->geom_bodyid[g] != 0 || type == mjGEOM_HFIELD) return f;
  const double* pos = m->geom_pos + 3 * g;
  mjtNum R[9];
  mju_quat2Mat(R, m->geom_quat + 4 * g);
  if (type == mjGEOM_PLANE) {
    // a ray meets a plane anywhere; only a level one facing up has a height to give
    if (std::fabs(R[2]) > 1e-12 || std::fabs(R[5]) > 1e-12 || R[8] <= 0) return f;
    f.bounded = f.everywhere = true;
    f.top_z = pos[2] + kSlack;
    return f;
  }
  f.bounded = true;
  f.x = pos[0];
  f.y = pos[1];
  if (type != mjGEOM_BOX) {  // every other shape lies within its bounding sphere
    f.half_x = f.half_y = m->geom_rbound[g] + kSlack;
    f.top_z = pos[2] + m->geom_rbound[g] + kSlack;
    return f;
  }
  const double* size = m->geom_size + 3 * g;
  double half[3] = {kSlack, kSlack, kSlack};
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) half[row] += std::fabs(R[3 * row + col]) * size[col];
  f.half_x = half[0];
  f.half_y = half[1];
  f.top_z = pos[2] + half[2];
  // the face whose outward normal ±R[:, axis] has the largest upward component
  int axis = 0;
  for (int col = 1; col < 3; ++col)
    if (std::fabs(R[6 + col]) > std::fabs(R[6 + axis])) axis = col;
  const double sign = R[6 + axis] >= 0 ? 1.0 : -1.0;
  const double n[3] = {sign * R[axis], sign * R[3 + axis], sign * R[6 + axis]};
  f.has_face = true;
  f.face_x = pos[0] + sign * size[axis] * R[axis];
  f.face_y = pos[1] + sign * size[axis] * R[3 + axis];
  f.face_z = pos[2] + sign * size[axis] * R[6 + axis] + kSlack;
  f.slope_x = -n[0] / n[2];
  f.slope_y = -n[1] / n[2];
  return f;
}

TerrainProbe::TerrainProbe(const mjModel* m) : m_(m) {
  for (int g = 0; g < m->ngeom; ++g)
    if (rayTests(m, g)) {
      geoms_.push_back(g);
      footprints_.push_back(footprintOf(m, g));
    }
}

double TerrainProbe::height(const mjData* d, double x, double y) const {
  const mjtNum start[3] = {x, y, kTop};
  const mjtNum down[3] = {0, 0, -1};
  // mj_ray's loop over the listed geoms: the nearest hit, the first of equal ones
  mjtNum dist = -1;
  for (size_t i = 0; i < geoms_.size(); ++i) {
    const Footprint& f = footprints_[i];
    if (f.bounded && !f.everywhere &&
        (std::fabs(x - f.x) > f.half_x || std::fabs(y - f.y) > f.half_y))
      continue;  // the ray passes beside it
    const int g = geoms_[i];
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

double TerrainProbe::ceiling(double x_min, double x_max, double y_min, double y_max) const {
  double top = 0.0;  // where no ray hits, height() reads 0
  for (const Footprint& f : footprints_) {
    if (!f.bounded) return std::numeric_limits<double>::infinity();
    if (!f.everywhere && (x_max < f.x - f.half_x || x_min > f.x + f.half_x ||
                          y_max < f.y - f.half_y || y_min > f.y + f.half_y))
      continue;  // no point of the rectangle lies over it
    double z = f.top_z;
    if (f.has_face) {  // the face's plane is highest at a corner of the rectangle
      const double dx = f.slope_x * ((f.slope_x >= 0 ? x_max : x_min) - f.face_x);
      const double dy = f.slope_y * ((f.slope_y >= 0 ? y_max : y_min) - f.face_y);
      z = std::min(z, f.face_z + dx + dy);
    }
    top = std::max(top, z);
  }
  return top;
}

}  // namespace rh1
