// A value that follows the support foot from step to step (the COM plane's height, the
// pelvis's lean into a slope), changing smoothly around each change of support.
#pragma once

#include <vector>

#include "lag/gait/gait_schedule.hpp"
#include "lag/math/quintic.hpp"

namespace lag {

// Level i holds while the robot stands on P^i (i = 0: the first support; the last level, N,
// over the final feet). From level i−1 to level i the value moves along a quintic with zero
// velocity and acceleration at both ends, over one step_time centred on the double support of
// step i: from mid single support on the old foot to mid single support on the new one. At
// the start it moves from `start` to level 0 over the start phase.
//
// lag_s > 0 moves a rise later and a fall earlier by lag_s (each change still lasts one step,
// and never starts before the previous one has ended): for the COM height on stairs (see
// ComHeightProfile).
class SupportProfile {
 public:
  // levels: numSteps + 1 values; throws std::invalid_argument otherwise
  SupportProfile(const GaitSchedule& schedule, double start, std::vector<double> levels,
                 double lag_s = 0.0);

  // value, rate and its rate at t_s (per second, per second²)
  QuinticState at(double t_s) const;

 private:
  GaitSchedule schedule_;
  double start_;
  std::vector<double> levels_;
  std::vector<double> begin_s_;  // when change i = 1 .. N begins (begin_s_[i - 1])
};

}  // namespace lag
