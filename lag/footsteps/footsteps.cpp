#include "lag/footsteps/footsteps.hpp"

namespace lag {

FootPose landingPose(const FootPose& support, const StepParams& step, Side landing_side) {
  // the heading accumulates; the offset is taken in the new foot's heading frame
  const double heading = support.yaw() + step.yaw;
  const double lateral_sign = landing_side == Side::kLeft ? 1.0 : -1.0;
  const Eigen::Vector3d L(step.lx, lateral_sign * step.ly, step.lz);

  FootPose landing;
  landing.p_W = support.p_W + rotationZ(heading) * L;
  landing.rpy = Eigen::Vector3d(step.roll, step.pitch, heading);
  return landing;
}

std::vector<Footstep> planFootsteps(const FootPose& left0, const FootPose& right0, Side first_swing,
                                    const std::vector<StepParams>& steps) {
  return planFootsteps(left0, right0, first_swing, steps, {});
}

std::vector<Footstep> planFootsteps(const FootPose& left0, const FootPose& right0, Side first_swing,
                                    const std::vector<StepParams>& steps,
                                    const std::vector<Eigen::Vector3d>& landing_shifts) {
  std::vector<Footstep> feet;
  feet.reserve(steps.size() + 2);

  // the two standing feet: first the one that swings first, then the first support
  const Side first_support = opposite(first_swing);
  feet.push_back({first_swing, first_swing == Side::kLeft ? left0 : right0});
  feet.push_back({first_support, first_support == Side::kLeft ? left0 : right0});

  // each landing is placed from the foot it steps over
  for (size_t n = 0; n < steps.size(); ++n) {
    const Footstep& support = feet.back();
    const Side landing_side = opposite(support.side);
    FootPose landing = landingPose(support.pose, steps[n], landing_side);
    if (n < landing_shifts.size()) landing.p_W += landing_shifts[n];
    feet.push_back({landing_side, landing});
  }
  return feet;
}

}  // namespace lag
