#include "lag/com_height.hpp"

#include <cmath>
#include <stdexcept>

namespace lag {

ComHeightProfile::ComHeightProfile(const std::vector<Footstep>& feet, const GaitSchedule& schedule,
                                   double z_W_com0_m, double com_height_m)
    : schedule_(schedule), z_W_com0_m_(z_W_com0_m) {
  const int n = schedule.numSteps();
  if (static_cast<int>(feet.size()) != n + 2) {
    throw std::invalid_argument("ComHeightProfile: need numSteps + 2 footsteps");
  }

  // level 0: over the first support; level i: over P^i (feet[i + 1]); the last over both feet
  z_W_levels_m_.reserve(n + 1);
  for (int i = 0; i < n; ++i) z_W_levels_m_.push_back(feet[i + 1].pose.p_W.z() + com_height_m);
  const double z_final =
      n == 0 ? z_W_com0_m - com_height_m : 0.5 * (feet[n].pose.p_W.z() + feet[n + 1].pose.p_W.z());
  z_W_levels_m_.push_back(z_final + com_height_m);
}

QuinticState ComHeightProfile::at(double t_s) const {
  const int n = schedule_.numSteps();
  const double step_s = schedule_.stepTime();
  if (n == 0) return {z_W_com0_m_, 0.0, 0.0};

  // transition 0 fills the start phase
  if (t_s < schedule_.startDuration()) {
    return Quintic(schedule_.startDuration(), {z_W_com0_m_, 0.0, 0.0}, {z_W_levels_m_[0], 0.0, 0.0})
        .evaluate(t_s);
  }

  // transition i (1..N) begins half a single support into step i and lasts one step
  const double first_begin = schedule_.startDuration() + 0.5 * schedule_.singleSupportTime();
  const int i = static_cast<int>(std::floor((t_s - first_begin) / step_s)) + 1;
  if (i < 1) return {z_W_levels_m_[0], 0.0, 0.0};
  if (i > n) return {z_W_levels_m_[n], 0.0, 0.0};
  const double from = z_W_levels_m_[i - 1], to = z_W_levels_m_[i];
  if (from == to) return {to, 0.0, 0.0};
  const double t_local = t_s - first_begin - (i - 1) * step_s;
  return Quintic(step_s, {from, 0.0, 0.0}, {to, 0.0, 0.0}).evaluate(t_local);
}

}  // namespace lag
