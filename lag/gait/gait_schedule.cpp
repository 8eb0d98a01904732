#include "lag/gait/gait_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace lag {

GaitSchedule::GaitSchedule(double step_time_s, double double_support_s, int num_steps)
    : step_time_s_(step_time_s), double_support_s_(double_support_s), num_steps_(num_steps) {
  if (!(double_support_s > 0.0)) {
    throw std::invalid_argument("gait: double_support must be > 0 (the ZMP needs time to move)");
  }
  if (!(step_time_s > double_support_s)) {
    throw std::invalid_argument("gait: step_time must be longer than double_support");
  }
  if (num_steps < 0) throw std::invalid_argument("gait: negative number of steps");
}

double GaitSchedule::singleSupportBegin(int step) const {
  return startDuration() + (step - 1) * step_time_s_;
}

double GaitSchedule::doubleSupportBegin(int step) const {
  return singleSupportBegin(step) + singleSupportTime();
}

double GaitSchedule::endBegin() const {
  return startDuration() + num_steps_ * step_time_s_;
}

Phase GaitSchedule::at(double t_s) const {
  constexpr double kForever = std::numeric_limits<double>::infinity();

  // no steps: the robot just stands
  if (num_steps_ == 0) return {PhaseKind::kEnd, 0, t_s, kForever};
  if (t_s < startDuration()) return {PhaseKind::kStart, 0, t_s, startDuration()};
  if (t_s >= endBegin()) return {PhaseKind::kEnd, num_steps_, t_s - endBegin(), kForever};

  // inside step n: single support first, then double support
  const double since_start = t_s - startDuration();
  int n = static_cast<int>(std::floor(since_start / step_time_s_)) + 1;
  if (n > num_steps_) n = num_steps_;  // t just below endBegin() rounding up
  const double t_step = std::max(0.0, since_start - (n - 1) * step_time_s_);
  if (t_step < singleSupportTime()) {
    return {PhaseKind::kSingle, n, t_step, singleSupportTime()};
  }
  return {PhaseKind::kDouble, n, t_step - singleSupportTime(), double_support_s_};
}

}  // namespace lag
