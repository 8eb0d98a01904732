#include "lag/control/step_adjustment.hpp"

#include <algorithm>
#include <cmath>

namespace lag {

std::optional<Eigen::Vector2d> landingAdjustment(const StepAdjustmentGains& g, double omega,
                                                 const Eigen::Vector2d& dcm_error_W,
                                                 double t_to_landing_s, double heading,
                                                 const Eigen::Vector2d& applied_W,
                                                 bool swing_is_left, bool keep_backward_move) {
  if (t_to_landing_s < g.min_time_s) return std::nullopt;
  const Eigen::Vector2d at_touchdown = dcm_error_W * std::exp(omega * t_to_landing_s);
  if (dcm_error_W.norm() < g.trigger_m && applied_W.isZero()) return std::nullopt;

  // in the heading frame: x forward, y left; outward is +y for the left foot
  const double c = std::cos(heading), s = std::sin(heading);
  Eigen::Vector2d local = g.gain * Eigen::Vector2d(c * at_touchdown.x() + s * at_touchdown.y(),
                                                   -s * at_touchdown.x() + c * at_touchdown.y());
  const double applied_ahead = c * applied_W.x() + s * applied_W.y();
  if (keep_backward_move && applied_ahead < 0.0) local.x() = std::min(local.x(), applied_ahead);
  local.x() = std::clamp(local.x(), -g.max_forward_m, g.max_forward_m);
  const double out = swing_is_left ? 1.0 : -1.0;
  local.y() = out * std::clamp(out * local.y(), -g.max_inward_m, g.max_outward_m);
  const Eigen::Vector2d wanted(c * local.x() - s * local.y(), s * local.x() + c * local.y());

  const Eigen::Vector2d change = wanted - applied_W;
  if (change.norm() < g.resolution_m) return std::nullopt;
  return change;
}

}  // namespace lag
