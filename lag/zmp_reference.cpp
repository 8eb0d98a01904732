#include "lag/zmp_reference.hpp"

#include <algorithm>
#include <stdexcept>

namespace lag {
namespace {

Eigen::Vector2d lerp(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double s) {
  return a + std::clamp(s, 0.0, 1.0) * (b - a);
}

}  // namespace

ZmpReference::ZmpReference(const std::vector<Footstep>& feet, const GaitSchedule& schedule,
                           const Eigen::Vector2d& p_start_W, const ToeRoll& roll)
    : schedule_(schedule), p_start_W_(p_start_W), roll_(roll) {
  if (static_cast<int>(feet.size()) != schedule.numSteps() + 2) {
    throw std::invalid_argument("ZmpReference: need numSteps + 2 footsteps");
  }
  if (roll.roll_s < 0.0 || roll.lead_s < 0.0 || roll.lead_s > schedule.doubleSupportTime()) {
    throw std::invalid_argument(
        "ZmpReference: toe roll needs roll_s >= 0 and a heel lead within the double support");
  }
  if (roll.roll_s > schedule.stepTime() - roll.lead_s) {
    throw std::invalid_argument(
        "ZmpReference: toe roll must start after the foot has landed (roll_s <= step_time - "
        "heel lead)");
  }
  p_W_feet_.reserve(feet.size());
  for (const Footstep& foot : feet) p_W_feet_.push_back(foot.pose.p_W.head<2>());
  if (rolls()) {
    // on short steps the toe is ahead of the next foot's ZMP point: the roll stops level with it
    p_W_toes_.reserve(feet.size());
    for (std::size_t i = 0; i < feet.size(); ++i) {
      const Eigen::Vector2d x_W = (feet[i].pose.R_W() * Eigen::Vector3d::UnitX()).head<2>();
      const double to_next =
          i + 1 < feet.size() ? (p_W_feet_[i + 1] - p_W_feet_[i]).dot(x_W) : roll.forward_m;
      p_W_toes_.push_back(p_W_feet_[i] + std::clamp(to_next, 0.0, roll.forward_m) * x_W);
    }
  }

  // with no steps the robot stays where it stands
  const int n = schedule.numSteps();
  p_final_W_ = n == 0 ? p_start_W : 0.5 * (p_W_feet_[n] + p_W_feet_[n + 1]);
}

Eigen::Vector2d ZmpReference::medianPoint(int step) const {
  return 0.5 * (p_W_feet_[step] + p_W_feet_[step + 1]);
}

Eigen::Vector2d ZmpReference::liftingPoint(int i) const {
  return rolls() ? p_W_toes_.at(i) : p_W_feet_.at(i);
}

Eigen::Vector2d ZmpReference::rolling(int n, double to_rise_s) const {
  return lerp(p_W_feet_[n], p_W_toes_[n], 1.0 - to_rise_s / roll_.roll_s);
}

Eigen::Vector2d ZmpReference::at(const Phase& phase) const {
  const int n = phase.step;
  // foot n lifts after double support n unless that is the last one
  const bool rolls_here = rolls() && n < schedule_.numSteps();
  const double ds_s = schedule_.doubleSupportTime();
  switch (phase.kind) {
    case PhaseKind::kStart: {
      // hold, then shift onto the first support foot feet[1] during the last double support
      const double hold_s = schedule_.startDuration() - schedule_.doubleSupportTime();
      const double s = (phase.t_s - hold_s) / schedule_.doubleSupportTime();
      return lerp(p_start_W_, p_W_feet_[1], s);
    }
    case PhaseKind::kSingle:
      if (!rolls_here) return p_W_feet_[n];
      return rolling(n, phase.duration_s - phase.t_s + ds_s - roll_.lead_s);
    case PhaseKind::kDouble: {
      const Eigen::Vector2d& p_to = n == schedule_.numSteps() ? p_final_W_ : p_W_feet_[n + 1];
      if (!rolls_here) return lerp(p_W_feet_[n], p_to, phase.t_s / phase.duration_s);
      const double to_rise_s = ds_s - roll_.lead_s - phase.t_s;
      if (to_rise_s > 0.0) return rolling(n, to_rise_s);
      return lerp(p_W_toes_[n], p_to, -to_rise_s / roll_.lead_s);
    }
    case PhaseKind::kEnd:
      break;
  }
  return p_final_W_;
}

}  // namespace lag
