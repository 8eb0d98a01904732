#include "lag/gait/support_profile.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace lag {

SupportProfile::SupportProfile(const GaitSchedule& schedule, double start,
                               std::vector<double> levels, double lag_s)
    : schedule_(schedule), start_(start), levels_(std::move(levels)) {
  const int n = schedule.numSteps();
  if (static_cast<int>(levels_.size()) != n + 1)
    throw std::invalid_argument("SupportProfile: need numSteps + 1 levels");
  if (!(lag_s >= 0.0)) throw std::invalid_argument("SupportProfile: lag must be >= 0");

  // transition i (1..N) is centred on the double support of step i, a rise shifted later and
  // a fall earlier by the lag, never before the previous change has ended
  const double step_s = schedule.stepTime();
  const double first_begin = schedule.startDuration() + 0.5 * schedule.singleSupportTime();
  double free_from = schedule.startDuration();  // the start's own transition ends here
  begin_s_.reserve(static_cast<size_t>(n));
  for (int i = 1; i <= n; ++i) {
    const double change = levels_[i] - levels_[i - 1];
    const double shift = change > 0 ? lag_s : (change < 0 ? -lag_s : 0.0);
    const double begin = std::max(first_begin + (i - 1) * step_s + shift, free_from);
    begin_s_.push_back(begin);
    if (change != 0) free_from = begin + step_s;
  }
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

  // the last transition begun by t_s; the levels hold between transitions
  const auto next = std::upper_bound(begin_s_.begin(), begin_s_.end(), t_s);
  const int i = static_cast<int>(next - begin_s_.begin());  // transitions 1..i have begun
  if (i < 1) return {levels_[0], 0.0, 0.0};
  const double from = levels_[i - 1], to = levels_[i];
  const double t_local = t_s - begin_s_[i - 1];
  if (from == to || t_local >= step_s) return {to, 0.0, 0.0};
  return Quintic(step_s, {from, 0.0, 0.0}, {to, 0.0, 0.0}).evaluate(t_local);
}

}  // namespace lag
