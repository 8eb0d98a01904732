// Height of the floor and terrain under a point, by a vertical ray cast that sees only the
// terrain geom group (never the robot).
#pragma once

#include <mujoco/mujoco.h>

namespace rh1 {

double terrainHeight(const mjModel* m, const mjData* d, double x, double y);

}  // namespace rh1
