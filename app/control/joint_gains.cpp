#include "app/control/joint_gains.hpp"

#include <string>

namespace rh1 {
namespace {

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

PdGains defaultGains(const RobotModel& robot) {
  struct Entry {
    const char* suffix;
    double kp, kd;
  };
  static const Entry table[] = {
      {"hip_yaw", 800, 25},     {"hip_roll", 1500, 40},      {"hip_pitch", 1500, 40},
      {"knee_pitch", 1500, 40}, {"ankle_pitch", 1200, 30},   {"ankle_roll", 600, 15},
      {"waist_yaw", 800, 25},   {"shoulder_pitch", 200, 10}, {"shoulder_roll", 200, 10},
      {"elbow_pitch", 120, 6},  {"wrist_roll", 20, 1},
  };
  const int n = static_cast<int>(robot.joints.size());
  PdGains g{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  for (int i = 0; i < n; ++i) {
    for (const auto& e : table) {
      if (endsWith(robot.joints[i].name, e.suffix)) {
        g.kp[i] = e.kp;
        g.kd[i] = e.kd;
      }
    }
  }
  return g;
}

}  // namespace rh1
