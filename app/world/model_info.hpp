// `rh1bench info`: the model's joints, ranges, limits and masses, as read from the MJCF.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "app/world/mujoco_handles.hpp"
#include "app/world/robot_model.hpp"

namespace rh1 {

nlohmann::json modelInfoJson(const mjModel* m, const RobotModel& robot, const std::string& file);
std::string modelInfoText(const mjModel* m, const RobotModel& robot, const std::string& file);

}  // namespace rh1
