// Height of the floor and terrain under a point: a vertical ray that sees only what
// mj_ray(…, terrain group only, static geoms included, no body excluded) sees, never the
// robot. The geoms that ray could ever hit are listed once, so a query tests those few
// instead of every geom of the world: planning a walk asks millions of heights, and mj_ray
// in MuJoCo 2.2 walks the whole geom list for each.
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

  // the geoms a query tests, in MuJoCo's order
  const std::vector<int>& geoms() const { return geoms_; }

 private:
  const mjModel* m_;
  std::vector<int> geoms_;
};

}  // namespace rh1
