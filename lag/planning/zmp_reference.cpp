#include "lag/planning/zmp_reference.hpp"

#include <algorithm>
#include <stdexcept>

namespace lag {
namespace {

Eigen::Vector2d lerp(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double s) {
  return a + std::clamp(s, 0.0, 1.0) * (b - a);
}

}  // namespace

ZmpReference::ZmpReference(const std::vector<Footstep>& feet, const GaitSchedule& schedule,
                           const Eigen::Vector2d& p_start_W)
    : schedule_(schedule), p_start_W_(p_start_W) {
  if (static_cast<int>(feet.size()) != schedule.numSteps() + 2) {
    throw std::invalid_argument("ZmpReference: need numSteps + 2 footsteps");
  }
  p_W_feet_.reserve(feet.size());
  for (const Footstep& foot : feet) p_W_feet_.push_back(foot.pose.p_W.head<2>());

  // with no steps the robot stays where it stands
  const int n = schedule.numSteps();
  p_final_W_ = n == 0 ? p_start_W : 0.5 * (p_W_feet_[n] + p_W_feet_[n + 1]);
}

Eigen::Vector2d ZmpReference::medianPoint(int step) const {
  return 0.5 * (p_W_feet_[step] + p_W_feet_[step + 1]);
}

std::optional<ZmpReference::Move> ZmpReference::moveAt(const Phase& phase) const {
  const int n = phase.step;
  switch (phase.kind) {
    case PhaseKind::kStart: {
      // hold, then shift onto the first support foot feet[1] during the last double support
      const double ds = schedule_.doubleSupportTime();
      const double hold_s = schedule_.startDuration() - ds;
      return Move{&p_start_W_, &p_W_feet_[1], (phase.t_s - hold_s) / ds, ds};
    }
    case PhaseKind::kDouble: {
      const Eigen::Vector2d* p_to = n == schedule_.numSteps() ? &p_final_W_ : &p_W_feet_[n + 1];
      return Move{&p_W_feet_[n], p_to, phase.t_s / phase.duration_s, phase.duration_s};
    }
    default:
      return std::nullopt;
  }
}

Eigen::Vector2d ZmpReference::at(const Phase& phase) const {
  if (const std::optional<Move> move = moveAt(phase)) return lerp(*move->from, *move->to, move->s);
  return phase.kind == PhaseKind::kSingle ? p_W_feet_[phase.step] : p_final_W_;
}

std::optional<Eigen::Vector2d> ZmpReference::rampRate(const Phase& phase) const {
  const std::optional<Move> move = moveAt(phase);
  if (!move || !(move->s > 0.0 && move->s < 1.0)) return std::nullopt;
  return (*move->to - *move->from) / move->duration_s;
}

std::optional<Eigen::Vector2d> ZmpReference::rampRateBetween(const Phase& before,
                                                             const Phase& after) const {
  if (before.kind != after.kind || before.step != after.step) return std::nullopt;
  const std::optional<Eigen::Vector2d> rate = rampRate(after);
  return rate && rampRate(before) ? rate : std::nullopt;
}

}  // namespace lag
