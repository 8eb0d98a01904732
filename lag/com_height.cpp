#include "lag/com_height.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lag {

ComHeightProfile::ComHeightProfile(const std::vector<Footstep>& feet, const GaitSchedule& schedule,
                                   double z_W_com0_m, double com_height_m, double lag_s)
    : schedule_(schedule), z_W_com0_m_(z_W_com0_m) {
  const int n = schedule.numSteps();
  if (static_cast<int>(feet.size()) != n + 2) {
    throw std::invalid_argument("ComHeightProfile: need numSteps + 2 footsteps");
  }
  if (!(lag_s >= 0.0)) throw std::invalid_argument("ComHeightProfile: lag must be >= 0");

  // level 0: over the first support; level i: over P^i (feet[i + 1]); the last over both feet
  z_W_levels_m_.reserve(n + 1);
  for (int i = 0; i < n; ++i) z_W_levels_m_.push_back(feet[i + 1].pose.p_W.z() + com_height_m);
  const double z_final =
      n == 0 ? z_W_com0_m - com_height_m : 0.5 * (feet[n].pose.p_W.z() + feet[n + 1].pose.p_W.z());
  z_W_levels_m_.push_back(z_final + com_height_m);

  // transition i (1..N) is centred on the double support of step i, shifted by the lag
  const double step_s = schedule.stepTime();
  const double first_begin = schedule.startDuration() + 0.5 * schedule.singleSupportTime();
  double free_from = schedule.startDuration();  // the start's own transition ends here
  begin_s_.reserve(n);
  for (int i = 1; i <= n; ++i) {
    const double rise = z_W_levels_m_[i] - z_W_levels_m_[i - 1];
    const double shift = rise > 0 ? lag_s : (rise < 0 ? -lag_s : 0.0);
    const double begin = std::max(first_begin + (i - 1) * step_s + shift, free_from);
    begin_s_.push_back(begin);
    if (rise != 0) free_from = begin + step_s;
  }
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

  // the last transition begun by t_s; the levels hold between transitions
  const auto next = std::upper_bound(begin_s_.begin(), begin_s_.end(), t_s);
  const int i = static_cast<int>(next - begin_s_.begin());  // transitions 1..i have begun
  if (i < 1) return {z_W_levels_m_[0], 0.0, 0.0};
  const double from = z_W_levels_m_[i - 1], to = z_W_levels_m_[i];
  const double t_local = t_s - begin_s_[i - 1];
  if (from == to || t_local >= step_s) return {to, 0.0, 0.0};
  return Quintic(step_s, {from, 0.0, 0.0}, {to, 0.0, 0.0}).evaluate(t_local);
}

}  // namespace lag
