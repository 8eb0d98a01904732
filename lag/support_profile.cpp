#include "lag/support_profile.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace lag {

SupportProfile::SupportProfile(const GaitSchedule& schedule, double start,
                               std::vector<double> levels)
    : schedule_(schedule), start_(start), levels_(std::move(levels)) {
  if (static_cast<int>(levels_.size()) != schedule.numSteps() + 1)
    throw std::invalid_argument("SupportProfile: need numSteps + 1 levels");
}

QuinticState SupportProfile::at(double t_s) const {
  const int n = schedule_.numSteps();
  const double step_s = schedule_.stepTime();
  if (n == 0) return {start_, 0.0, 0.0};

  // transition 0 fills the start phase
  if (t_s < schedule_.startDuration()) {
    return Quintic(schedule_.startDuration(), {start_, 0.0, 0.0}, {levels_[0], 0.0, 0.0})
        .evaluate(t_s);
  }

  // transition i (1..N) begins half a single support into step i and lasts one step
  const double first_begin = schedule_.startDuration() + 0.5 * schedule_.singleSupportTime();
  const int i = static_cast<int>(std::floor((t_s - first_begin) / step_s)) + 1;
  if (i < 1) return {levels_[0], 0.0, 0.0};
  if (i > n) return {levels_[n], 0.0, 0.0};
  const double from = levels_[i - 1], to = levels_[i];
  if (from == to) return {to, 0.0, 0.0};
  const double t_local = t_s - first_begin - (i - 1) * step_s;
  return Quintic(step_s, {from, 0.0, 0.0}, {to, 0.0, 0.0}).evaluate(t_local);
}

}  // namespace lag
