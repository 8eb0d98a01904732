#include "lag/planning/zmp_reference.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace lag {
namespace {

Eigen::Vector2d lerp(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double s) {
  return a + std::clamp(s, 0.0, 1.0) * (b - a);
}

}  // namespace

ZmpReference::ZmpReference(const std::vector<Footstep>& feet, const GaitSchedule& schedule,
                           const Eigen::Vector2d& p_start_W, std::vector<double> early_end_s)
    : schedule_(schedule), p_start_W_(p_start_W), early_end_s_(std::move(early_end_s)) {
  if (static_cast<int>(feet.size()) != schedule.numSteps() + 2) {
    throw std::invalid_argument("ZmpReference: need numSteps + 2 footsteps");
  }
  if (!early_end_s_.empty() &&
      static_cast<int>(early_end_s_.size()) != schedule.numSteps() + 1)
    throw std::invalid_argument("ZmpReference: need numSteps + 1 early ends, or none");
  for (const double e : early_end_s_)
    if (!(e >= 0.0 && e < schedule.doubleSupportTime()))
      throw std::invalid_argument("ZmpReference: an early end must be in [0, double support)");
  p_W_feet_.reserve(feet.size());
  for (const Footstep& foot : feet) p_W_feet_.push_back(foot.pose.p_W.head<2>());

  // with no steps the robot stays where it stands
  const int n = schedule.numSteps();
  p_final_W_ = n == 0 ? p_start_W : 0.5 * (p_W_feet_[n] + p_W_feet_[n + 1]);
}

Eigen::Vector2d ZmpReference::medianPoint(int step) const {
  return 0.5 * (p_W_feet_[step] + p_W_feet_[step + 1]);
}

double ZmpReference::earlyEnd(int n) const {
  return early_end_s_.empty() ? 0.0 : early_end_s_[static_cast<size_t>(n)];
}

std::optional<ZmpReference::Move> ZmpReference::moveAt(const Phase& phase) const {
  const int n = phase.step;
  switch (phase.kind) {
    case PhaseKind::kStart: {
      // hold, then shift onto the first support foot feet[1] during the last double support
      const double ds = schedule_.doubleSupportTime() - earlyEnd(0);
      const double hold_s = schedule_.startDuration() - schedule_.doubleSupportTime();
      return Move{&p_start_W_, &p_W_feet_[1], (phase.t_s - hold_s) / ds, ds};
    }
    case PhaseKind::kDouble: {
      const Eigen::Vector2d* p_to = n == schedule_.numSteps() ? &p_final_W_ : &p_W_feet_[n + 1];
      const double d = phase.duration_s - earlyEnd(n);
      return Move{&p_W_feet_[n], p_to, phase.t_s / d, d};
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
