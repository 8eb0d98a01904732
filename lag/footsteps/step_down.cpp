#include "lag/footsteps/step_down.hpp"

namespace lag {

bool stepsDown(const FootPose& stance, const FootPose& landing) {
  return landing.p_W.z() - stance.p_W.z() < -kLevelChange_m;
}

bool stepsDownAhead(const FootPose& stance, const FootPose& landing) {
  const Eigen::Vector3d d = stance.R_W().transpose() * (landing.p_W - stance.p_W);
  return stepsDown(stance, landing) && d.x() > 0.0;
}

bool stepsBehind(const FootPose& stance, const FootPose& landing) {
  const Eigen::Vector3d d = landing.R_W().transpose() * (landing.p_W - stance.p_W);
  return d.x() < -1e-3;
}

}  // namespace lag
