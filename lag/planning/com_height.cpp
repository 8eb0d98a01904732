#include "lag/planning/com_height.hpp"

#include <stdexcept>

namespace lag {
namespace {

// level 0: over the first support; level i: over P^i (feet[i + 1]); the last over both feet
std::vector<double> comLevels(const std::vector<Footstep>& feet, int n, double z_W_com0_m,
                              double com_height_m) {
  if (static_cast<int>(feet.size()) != n + 2) {
    throw std::invalid_argument("ComHeightProfile: need numSteps + 2 footsteps");
  }
  std::vector<double> levels;
  levels.reserve(n + 1);
  for (int i = 0; i < n; ++i) levels.push_back(feet[i + 1].pose.p_W.z() + com_height_m);
  const double z_final =
      n == 0 ? z_W_com0_m - com_height_m : 0.5 * (feet[n].pose.p_W.z() + feet[n + 1].pose.p_W.z());
  levels.push_back(z_final + com_height_m);
  return levels;
}

}  // namespace

ComHeightProfile::ComHeightProfile(const std::vector<Footstep>& feet, const GaitSchedule& schedule,
                                   double z_W_com0_m, double com_height_m, double lag_s)
    : profile_(schedule, z_W_com0_m,
               comLevels(feet, schedule.numSteps(), z_W_com0_m, com_height_m), lag_s) {}

}  // namespace lag
