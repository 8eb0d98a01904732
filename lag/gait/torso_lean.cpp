#include "lag/gait/torso_lean.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace lag {

SupportProfile torsoLeanProfile(const std::vector<Footstep>& feet, const GaitSchedule& schedule,
                                const TorsoLean& lean) {
  const int n = schedule.numSteps();
  if (static_cast<int>(feet.size()) != n + 2)
    throw std::invalid_argument("torsoLeanProfile: need numSteps + 2 footsteps");
  // level i: the feet down after step i lands, feet[i] and feet[i + 1] (level 0: the feet the
  // robot starts on); whichever calls for the larger lean
  std::vector<double> levels;
  levels.reserve(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double slope_a = slopeUnder(feet[i].pose), slope_b = slopeUnder(feet[i + 1].pose);
    const double a = lean.pitchFor(slope_a), b = lean.pitchFor(slope_b);
    const bool level_ground =
        std::abs(slope_a) < kLevelGround_rad && std::abs(slope_b) < kLevelGround_rad;
    const double rise = std::abs(feet[i + 1].pose.p_W.z() - feet[i].pose.p_W.z());
    if (level_ground && rise > kLevelChange_m)
      levels.push_back(lean.stairs);
    else
      levels.push_back(std::abs(a) >= std::abs(b) ? a : b);
  }
  return SupportProfile(schedule, 0.0, std::move(levels));
}

}  // namespace lag
