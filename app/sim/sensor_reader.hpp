// Fills SensorState from the simulated sensors (encoders, IMU, foot force/torque).
#pragma once

#include <mujoco/mujoco.h>

#include "app/core/controller.hpp"
#include "app/world/robot_model.hpp"

namespace rh1 {

void readSensors(const mjModel* m, const mjData* d, const RobotModel& robot, SensorState& out);

}  // namespace rh1
