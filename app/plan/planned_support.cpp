#include "app/plan/planned_support.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "app/judge/support_polygon.hpp"
#include "lag/math/angles.hpp"

namespace rh1 {

PlannedSupport::PlannedSupport(const lag::GroundHeight& terrain,
                               const lag::FootholdOptions& sole_ground,
                               const lag::SoleRectangle& sole)
    : terrain_(terrain), sole_ground_(sole_ground), sole_(sole) {}

// Feet stand still for many ticks: a foot's bearing part is found once per place it stands.
void PlannedSupport::standsAt(int side, const lag::FootPose& foot) {
  Standing& s = standing_[side];
  s.pitch = foot.rpy.y();
  if (s.known && (s.p_W - foot.p_W).norm() < 1e-6 && std::abs(s.yaw - foot.yaw()) < 1e-6) return;
  const Eigen::Vector3d centre =
      foot.p_W + foot.R_W() * Eigen::Vector3d(sole_.offset_m.x(), sole_.offset_m.y(), 0);
  const lag::SoleGround g =
      lag::groundUnderSole(centre.head<2>(), foot.yaw(), terrain_, sole_ground_);
  s.known = true;
  s.p_W = foot.p_W;
  s.yaw = foot.yaw();
  s.bearing = {std::max(g.bearing_from_m, -sole_.half_length_m),
               std::min(g.bearing_to_m, sole_.half_length_m)};
}

std::pair<double, double> PlannedSupport::bearingPart(int side) const {
  const Standing& s = standing_[side];
  if (!s.known || s.bearing.first >= s.bearing.second)
    return {-sole_.half_length_m, sole_.half_length_m};
  return s.bearing;
}

// A standing foot whose pitch has left the ground's by more than 1° (its heel about 4 mm up)
// is raising its heel before lift-off and bears load only along the front of its bearing
// part (its toe edge, or the edge its toe overhangs); below that the compliant contact still
// carries the heel. A foot whose toe overhangs lower ground turns about that edge instead,
// with no toe patch ahead of it: its heel is off once it has risen by more than the contact's
// give under the body's weight (0.4 mm under course_mixed's loaded trailing sole on its 5°
// ramp). Counted from 1°, the plan had 2.5 mm of margin up the 10° ramp where the run's ZMP
// stopped on the top edge for 20 ms, the trailing heel 0.34-0.57° up with the reference still
// behind the edge.
double PlannedSupport::turnedFromRest(int side, const lag::FootState& foot) const {
  return foot.pose.rpy.y() - standing_[side].pitch;
}

Eigen::Vector2d PlannedSupport::solePoint(const Eigen::Isometry3d& X_W, double x, double y) const {
  return (X_W * Eigen::Vector3d(sole_.offset_m.x() + x, sole_.offset_m.y() + y, 0.0)).head<2>();
}

bool PlannedSupport::heelUp(int side, const lag::FootState& foot) const {
  constexpr double kHeelUp_rad = lag::degToRad(1.0), kHeelOffEdge_m = 5e-4;
  const auto [from, to] = bearingPart(side);
  const double turned = std::abs(turnedFromRest(side, foot));
  const bool on_edge = to < sole_.half_length_m - 1e-9;
  return on_edge ? turned * (to - from) > kHeelOffEdge_m : turned > kHeelUp_rad;
}

double PlannedSupport::toeBearingMargin(const lag::GaitSample& sample,
                                       const Eigen::Vector2d& zmp) const {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  if (sample.support != lag::SupportPhase::kDouble) return kInf;
  // a heel rising before lift-off; one lowering after a landing on the toe bears little yet
  auto rising = [&](int side, const lag::FootState& foot) {
    return heelUp(side, foot) && turnedFromRest(side, foot) * foot.rpy_rate.y() > 0.0;
  };
  const bool up[2] = {rising(0, sample.left), rising(1, sample.right)};
  if (up[0] == up[1]) return kInf;
  const int toe = up[0] ? 0 : 1, other = 1 - toe;
  const lag::FootState& t = toe == 0 ? sample.left : sample.right;
  const lag::FootState& o = toe == 0 ? sample.right : sample.left;
  const double share_toe = toe == 0 ? 1.0 - sample.right_share : sample.right_share;
  const double share_other = 1.0 - share_toe;
  const Eigen::Vector2d p_toe = solePoint(t.pose.X_W(), bearingPart(toe).second, 0.0);
  const auto [from, to] = bearingPart(other);
  const Eigen::Isometry3d X_o = o.pose.X_W();
  const Eigen::Vector2d back = solePoint(X_o, from, 0.0), front = solePoint(X_o, to, 0.0);
  const Eigen::Vector2d axis = (front - back).normalized();
  // the other sole's centre of pressure that, with the toe's, makes the ZMP at the split
  const double along =
      (zmp - share_toe * p_toe - share_other * back).dot(axis) / std::max(share_other, 1e-3);
  return std::min(along, (front - back).norm() - along);
}

// The convex hull of what bears (each heel up bearing along the front of its part only).
double PlannedSupport::margin(const lag::GaitSample& sample, const Eigen::Vector2d& zmp) {
  std::vector<Eigen::Vector2d> points;
  auto add = [&](int side, const lag::FootState& foot) {
    const bool still = foot.v_W.norm() < 1e-9 && foot.rpy_rate.norm() < 1e-9;
    if (still) standsAt(side, foot.pose);
    const auto [from, to] = bearingPart(side);
    const double w = sole_.half_width_m;
    const Eigen::Isometry3d X_W = foot.pose.X_W();
    points.push_back(solePoint(X_W, to, w));
    points.push_back(solePoint(X_W, to, -w));
    if (!heelUp(side, foot)) {
      points.push_back(solePoint(X_W, from, w));
      points.push_back(solePoint(X_W, from, -w));
    }
  };
  if (sample.support != lag::SupportPhase::kRight) add(0, sample.left);
  if (sample.support != lag::SupportPhase::kLeft) add(1, sample.right);
  return signedDistance(convexHull(points), zmp);
}

}  // namespace rh1
