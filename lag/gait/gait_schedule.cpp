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

void GaitSchedule::retime(int step, double single_support_s) {
  if (step < 1 || step > num_steps_) throw std::invalid_argument("GaitSchedule: no such step");
  if (!(single_support_s > 0.0))
    throw std::invalid_argument("GaitSchedule: a single support must last > 0");
  const double extra = single_support_s - singleSupportTime();
  if (extra == 0.0) {
    extra_s_.erase(step);
  } else {
    extra_s_[step] = extra;
  }
}

double GaitSchedule::singleSupportTime(int step) const {
  const auto it = extra_s_.find(step);
  return it == extra_s_.end() ? singleSupportTime() : singleSupportTime() + it->second;
}

double GaitSchedule::shiftBefore(int step) const {
  double shift = 0.0;
  for (const auto& [k, extra] : extra_s_) {
    if (k >= step) break;
    shift += extra;
  }
  return shift;
}

// (x + 0.0 is x: without retiming the times are bit for bit the uniform schedule's)
double GaitSchedule::singleSupportBegin(int step) const {
  return startDuration() + (step - 1) * step_time_s_ + shiftBefore(step);
}

double GaitSchedule::doubleSupportBegin(int step) const {
  return singleSupportBegin(step) + singleSupportTime(step);
}

double GaitSchedule::endBegin() const {
  return startDuration() + num_steps_ * step_time_s_ + shiftBefore(num_steps_ + 1);
}

Phase GaitSchedule::at(double t_s) const {
  // each retimed step in turn: before its lift-off the phases run as the gait's, shifted by
  // the retimed steps before it; inside its single support the phase is its own; after it,
  // the shift grows by its change
  double shift = 0.0;
  int passed = 0;  // the last retimed step whose single support is over
  for (const auto& [k, extra] : extra_s_) {
    const double lift = startDuration() + (k - 1) * step_time_s_ + shift;
    if (t_s < lift) break;
    const double length = singleSupportTime() + extra;
    if (t_s < lift + length) return {PhaseKind::kSingle, k, t_s - lift, length};
    shift += extra;
    passed = k;
  }
  Phase phase = uniformAt(t_s - shift);
  // rounding at a retimed step's lift-off or landing may give the neighbouring tick's phase
  if (phase.kind == PhaseKind::kSingle && extra_s_.count(phase.step)) {
    if (phase.step == passed) return {PhaseKind::kDouble, passed, 0.0, double_support_s_};
    return {PhaseKind::kSingle, phase.step, 0.0, singleSupportTime(phase.step)};
  }
  return phase;
}

Phase GaitSchedule::uniformAt(double t_s) const {
  constexpr double kForever = std::numeric_limits<double>::infinity();

  // no steps: the robot just stands
  if (num_steps_ == 0) return {PhaseKind::kEnd, 0, t_s, kForever};
  if (t_s < startDuration()) return {PhaseKind::kStart, 0, t_s, startDuration()};
  if (t_s >= startDuration() + num_steps_ * step_time_s_)
    return {PhaseKind::kEnd, num_steps_, t_s - (startDuration() + num_steps_ * step_time_s_),
            kForever};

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
