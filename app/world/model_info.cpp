#include "app/world/model_info.hpp"
#include "lag/math/angles.hpp"

#include <cstdio>
#include <sstream>

namespace rh1 {
namespace {
constexpr double kRadToDeg = lag::kDegPerRad;
}

nlohmann::json modelInfoJson(const mjModel* m, const RobotModel& robot, const std::string& file) {
  nlohmann::json joints = nlohmann::json::array();
  for (const auto& j : robot.joints) {
    joints.push_back({{"name", j.name},
                      {"range_deg", {j.range_lo * kRadToDeg, j.range_hi * kRadToDeg}},
                      {"nominal_torque_nm", j.nominal_torque},
                      {"peak_torque_nm", j.peak_torque},
                      {"max_speed_rad_s", j.max_speed}});
  }
  nlohmann::json bodies = nlohmann::json::array();
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] != robot.root_body) continue;
    bodies.push_back({{"name", mj_id2name(m, mjOBJ_BODY, b)}, {"mass_kg", m->body_mass[b]}});
  }
  return {{"model", file},
          {"mass_kg", robot.mass},
          {"height_m", standingHeight(m)},
          {"timestep", m->opt.timestep},
          {"joints", joints},
          {"bodies", bodies}};
}

std::string modelInfoText(const mjModel* m, const RobotModel& robot, const std::string& file) {
  std::ostringstream out;
  char line[256];
  std::snprintf(line, sizeof(line), "model %s\nmass %.2f kg, height %.3f m, timestep %.4f s\n",
                file.c_str(), robot.mass, standingHeight(m), m->opt.timestep);
  out << line;
  std::snprintf(line, sizeof(line), "%-18s %16s %12s %10s %12s\n", "joint", "range [deg]",
                "nominal N m", "peak N m", "speed rad/s");
  out << line;
  for (const auto& j : robot.joints) {
    std::snprintf(line, sizeof(line), "%-18s %7.1f..%-7.1f %12.1f %10.1f %12.3f\n", j.name.c_str(),
                  j.range_lo * kRadToDeg, j.range_hi * kRadToDeg, j.nominal_torque, j.peak_torque,
                  j.max_speed);
    out << line;
  }
  return out.str();
}

}  // namespace rh1
