#include "app/walk/planned_support.hpp"

#include <algorithm>
#include <cmath>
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
// carries the heel.
double PlannedSupport::margin(const lag::GaitSample& sample, const Eigen::Vector2d& zmp) {
  constexpr double kHeelUp_rad = lag::degToRad(1.0);
  std::vector<Eigen::Vector2d> points;
  auto add = [&](int side, const lag::FootState& foot) {
    const bool still = foot.v_W.norm() < 1e-9 && foot.rpy_rate.norm() < 1e-9;
    if (still) standsAt(side, foot.pose);
    const bool heel_up = std::abs(foot.pose.rpy.y() - standing_[side].pitch) > kHeelUp_rad;
    const auto [from, to] = bearingPart(side);
    const Eigen::Isometry3d X = foot.pose.X_W();
    const Eigen::Vector2d c = sole_.offset_m;
    // an explicit Vector2d: `auto` would return a block of the destroyed product
    auto at = [&](double x, double y) -> Eigen::Vector2d {
      return (X * Eigen::Vector3d(c.x() + x, c.y() + y, 0.0)).head<2>();
    };
    const double w = sole_.half_width_m;
    points.push_back(at(to, w));
    points.push_back(at(to, -w));
    if (!heel_up) {
      points.push_back(at(from, w));
      points.push_back(at(from, -w));
    }
  };
  if (sample.support != lag::SupportPhase::kRight) add(0, sample.left);
  if (sample.support != lag::SupportPhase::kLeft) add(1, sample.right);
  return signedDistance(convexHull(points), zmp);
}

}  // namespace rh1
