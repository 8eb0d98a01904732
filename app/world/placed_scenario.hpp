// A scenario's world built and the robot standing in it: the start every plan and run
// begins from.
#pragma once

#include <mujoco/mujoco.h>

#include "app/scenario/scenario.hpp"
#include "app/world/lag_model_adapter.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/world/robot_model.hpp"

namespace rh1 {

// Puts the robot in its `home` keyframe standing on whatever terrain is under its soles.
void placeRobot(const mjModel* m, mjData* d, const RobotModel& robot);

// A scenario's world built, the robot placed at its start, and the lag model of it: where
// `plan`, `tune`, the nearest-fit search over the terrain and the planning benchmark start from.
struct PlacedScenario {
  ModelPtr model;
  RobotModel robot;
  DataPtr data;  // the placed start state
  LagModel lag_model;
  const mjModel* m() const { return model.get(); }
};
// Throws InputError as buildWorld and readRobotModel do.
PlacedScenario placeScenario(const Scenario& scenario);

}  // namespace rh1
