#include "app/world/placed_scenario.hpp"

#include <algorithm>

#include "app/world/terrain_probe.hpp"
#include "app/world/world_builder.hpp"

namespace rh1 {

void placeRobot(const mjModel* m, mjData* d, const RobotModel& robot) {
  mj_resetDataKeyframe(m, d, robot.home_key);
  mj_forward(m, d);
  double lift = -1e9;
  const TerrainProbe terrain(m);
  for (int s = 0; s < 2; ++s) {
    const double* p = d->site_xpos + 3 * robot.sole_sites[s];
    lift = std::max(lift, terrain.height(d, p[0], p[1]) - p[2]);
  }
  const int root_qpos = m->jnt_qposadr[m->body_jntadr[robot.root_body]];
  d->qpos[root_qpos + 2] += lift;
  mj_forward(m, d);
}

PlacedScenario placeScenario(const Scenario& s) {
  ModelPtr model = buildWorld(s);
  RobotModel robot = readRobotModel(model.get(), s.robot_model);
  DataPtr data = makeData(model.get());
  placeRobot(model.get(), data.get(), robot);
  LagModel lag_model = buildLagModel(model.get(), s.robot_model);
  return {std::move(model), std::move(robot), std::move(data), std::move(lag_model)};
}

}  // namespace rh1
