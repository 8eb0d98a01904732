// Height of the floor and terrain under a point: a vertical ray that sees only what
// mj_ray(…, terrain group only, static geoms included, no body excluded) sees, never the
// robot. The geoms that ray could ever hit are listed once, so a query tests those few
// instead of every geom of the world: planning a walk asks millions of heights, and mj_ray
// in MuJoCo 2.2 walks the whole geom list for each. A geom fixed to the world is tested only
// where the point lies over its footprint: a vertical ray beside it cannot meet it, so
// skipping it changes no height.
#pragma once

#include <mujoco/mujoco.h>

#include <vector>

namespace rh1 {

class TerrainProbe {
 public:
  // the geoms are the model's: `m` must outlive the probe
  explicit TerrainProbe(const mjModel* m);

  // [m] the highest terrain surface a downward ray from high above (x, y) meets, with the
  // geoms where `d` puts them (after mj_kinematics); 0 where it meets none. Equal to the
  // mj_ray cast it replaces, bit for bit (same geoms, same order, same per-geom intersection
  // functions).
  double height(const mjData* d, double x, double y) const;

  // [m] a height that height() exceeds nowhere over the rectangle [x_min, x_max] x [y_min,
  // y_max]: +infinity when a geom there has no bound (a sloping plane, a height field, a geom
  // that moves). From the model alone: the world's fixed geoms are where the model puts them.
  double ceiling(double x_min, double x_max, double y_min, double y_max) const;

  // the geoms a query tests, in MuJoCo's order
  const std::vector<int>& geoms() const { return geoms_; }

 private:
  // where a vertical ray can meet one of geoms_, and how high
  struct Footprint {
    bool bounded = false;   // false: anywhere, at any height (then the rest is unused)
    bool everywhere = false;  // a level plane: under every point, at top_z
    double x = 0, y = 0, half_x = 0, half_y = 0;  // its bounds in x and y
    double top_z = 0;  // its highest point
    // a box's top face (the one whose outward normal points most upwards): the box lies under
    // that face's plane, which gives a tighter ceiling than top_z over part of a slope
    bool has_face = false;
    double face_x = 0, face_y = 0, face_z = 0;  // a point of the face
    double slope_x = 0, slope_y = 0;            // dz/dx and dz/dy of its plane
  };
  static Footprint footprintOf(const mjModel* m, int g);

  const mjModel* m_;
  std::vector<int> geoms_;
  std::vector<Footprint> footprints_;  // one per geoms_ entry
};

}  // namespace rh1
