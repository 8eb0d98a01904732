#include "lag/whole_body/plan_checks.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace lag {
namespace {

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                            const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-300), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

// separating axis test on the edge normals of both convex polygons
bool overlap(const std::array<Eigen::Vector2d, 4>& a, const std::array<Eigen::Vector2d, 4>& b) {
  for (const auto* poly : {&a, &b}) {
    for (size_t i = 0; i < 4; ++i) {
      const Eigen::Vector2d e = (*poly)[(i + 1) % 4] - (*poly)[i];
      const Eigen::Vector2d n(-e.y(), e.x());
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const auto& p : a) amin = std::min(amin, n.dot(p)), amax = std::max(amax, n.dot(p));
      for (const auto& p : b) bmin = std::min(bmin, n.dot(p)), bmax = std::max(bmax, n.dot(p));
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

const char* kindName(PlanViolation::Kind k) {
  switch (k) {
    case PlanViolation::Kind::kRange:
      return "joint range";
    case PlanViolation::Kind::kSpeed:
      return "joint speed";
    case PlanViolation::Kind::kTorque:
      return "joint torque";
    case PlanViolation::Kind::kFootClearance:
      return "swing foot clearance";
    case PlanViolation::Kind::kTerrainClearance:
      return "swing sole in the terrain";
  }
  return "?";
}

}  // namespace

std::string PlanViolation::message() const {
  std::ostringstream out;
  out << kindName(kind) << ": " << what << " at step " << step << ", t = " << t_s << " s: " << value
      << " beyond the limit " << limit;
  if (has_worst)
    out << "; at worst " << worst_what << " at step " << worst_step << ", t = " << worst_t_s
        << " s: " << worst_value << " beyond the limit " << worst_limit;
  return out.str();
}

std::vector<PlanViolation> firstViolationOfEachKind(const std::vector<PlannedJointSample>& plan,
                                                    const JointLimits& limits) {
  const Eigen::Index n = static_cast<Eigen::Index>(limits.names.size());
  if (limits.lo.size() != n || limits.hi.size() != n || limits.max_speed.size() != n ||
      limits.nominal_torque.size() != n)
    throw std::invalid_argument("checkJointLimits: every limit needs one entry per joint");
  // One scan in time order; a kind is recorded the first time it is broken, so the list
  // comes out earliest first (within a tick: range, then speed, then torque). The scan goes
  // on to the end for the worst of each kind: how far past its bound (range, rad), or its
  // value over the bound (speed, torque).
  using Kind = PlanViolation::Kind;
  constexpr int kKinds = 3;  // kRange, kSpeed, kTorque: the enum's first three
  static_assert(static_cast<int>(Kind::kTorque) == kKinds - 1);
  std::optional<PlanViolation> first[kKinds], worst[kKinds];
  double worst_by[kKinds] = {0.0, 1.0, 1.0};
  std::vector<int> order;  // kinds in the order first met
  for (const PlannedJointSample& s : plan) {
    if (s.q.size() != n || s.qd.size() != n || (s.tau.size() != 0 && s.tau.size() != n))
      throw std::invalid_argument("checkJointLimits: a sample's size is not the joints'");
    auto met = [&](Kind k, Eigen::Index j, double value, double limit, double by) {
      const int kind = static_cast<int>(k);
      const PlanViolation v{k, s.step, s.t_s, limits.names[static_cast<size_t>(j)], value, limit};
      if (!first[kind]) {
        first[kind] = v;
        order.push_back(kind);
      }
      if (by > worst_by[kind]) worst_by[kind] = by, worst[kind] = v;
    };
    for (Eigen::Index j = 0; j < n; ++j) {
      if (s.q[j] < limits.lo[j])
        met(Kind::kRange, j, s.q[j], limits.lo[j], limits.lo[j] - s.q[j]);
      else if (s.q[j] > limits.hi[j])
        met(Kind::kRange, j, s.q[j], limits.hi[j], s.q[j] - limits.hi[j]);
    }
    for (Eigen::Index j = 0; j < n; ++j)
      if (std::abs(s.qd[j]) > limits.max_speed[j])
        met(Kind::kSpeed, j, s.qd[j], limits.max_speed[j],
            std::abs(s.qd[j]) / limits.max_speed[j]);
    for (Eigen::Index j = 0; j < s.tau.size(); ++j)
      if (std::abs(s.tau[j]) > limits.nominal_torque[j])
        met(Kind::kTorque, j, s.tau[j], limits.nominal_torque[j],
            std::abs(s.tau[j]) / limits.nominal_torque[j]);
  }
  std::vector<PlanViolation> out;
  for (const int kind : order) {
    PlanViolation v = *first[kind];
    const PlanViolation& w = *worst[kind];
    if (w.t_s != v.t_s || w.what != v.what) {
      v.has_worst = true;
      v.worst_step = w.step;
      v.worst_t_s = w.t_s;
      v.worst_what = w.what;
      v.worst_value = w.value;
      v.worst_limit = w.limit;
    }
    out.push_back(v);
  }
  return out;
}

std::optional<PlanViolation> checkJointLimits(const std::vector<PlannedJointSample>& plan,
                                              const JointLimits& limits) {
  std::vector<PlanViolation> all = firstViolationOfEachKind(plan, limits);
  if (all.empty()) return std::nullopt;
  return all.front();
}

PeakUsage peakUsage(const std::vector<PlannedJointSample>& plan, const JointLimits& limits) {
  PeakUsage u;
  u.range.kind = PlanViolation::Kind::kRange;
  u.speed.kind = PlanViolation::Kind::kSpeed;
  u.torque.kind = PlanViolation::Kind::kTorque;
  const Eigen::Index n = static_cast<Eigen::Index>(limits.names.size());
  auto keep = [&](PlanViolation& peak, double& peak_ratio, double ratio,
                  const PlannedJointSample& s, Eigen::Index j, double value, double limit) {
    if (ratio <= peak_ratio) return;
    peak_ratio = ratio;
    peak =
        PlanViolation{peak.kind, s.step, s.t_s, limits.names[static_cast<size_t>(j)], value, limit};
  };
  for (const PlannedJointSample& s : plan) {
    for (Eigen::Index j = 0; j < n && j < s.q.size(); ++j) {
      const double to_hi = limits.hi[j] - s.q[j], to_lo = s.q[j] - limits.lo[j];
      const double margin = std::min(to_hi, to_lo);
      if (margin < u.range_margin_rad) {
        u.range_margin_rad = margin;
        u.range = PlanViolation{u.range.kind, s.step,
                                s.t_s,        limits.names[static_cast<size_t>(j)],
                                s.q[j],       to_hi < to_lo ? limits.hi[j] : limits.lo[j]};
      }
      if (j < s.qd.size() && limits.max_speed[j] > 0)
        keep(u.speed, u.speed_ratio, std::abs(s.qd[j]) / limits.max_speed[j], s, j, s.qd[j],
             limits.max_speed[j]);
      if (j < s.tau.size() && limits.nominal_torque[j] > 0) {
        u.has_torque = true;
        keep(u.torque, u.torque_ratio, std::abs(s.tau[j]) / limits.nominal_torque[j], s, j,
             s.tau[j], limits.nominal_torque[j]);
      }
    }
  }
  return u;
}

std::array<Eigen::Vector2d, 4> soleCorners(const FootPose& foot, const SoleRectangle& sole) {
  const Eigen::Isometry3d X = foot.X_W();
  const double l = sole.half_length_m, w = sole.half_width_m;
  const Eigen::Vector2d c = sole.offset_m;
  std::array<Eigen::Vector2d, 4> out;
  const double corner[4][2] = {{l, w}, {-l, w}, {-l, -w}, {l, -w}};  // counter-clockwise
  for (int i = 0; i < 4; ++i)
    out[static_cast<size_t>(i)] =
        (X * Eigen::Vector3d(c.x() + corner[i][0], c.y() + corner[i][1], 0.0)).head<2>();
  return out;
}

double polygonDistance(const std::array<Eigen::Vector2d, 4>& a,
                       const std::array<Eigen::Vector2d, 4>& b) {
  if (overlap(a, b)) return 0.0;
  // apart: the nearest points are a vertex of one and an edge of the other
  double d = 1e300;
  for (size_t i = 0; i < 4; ++i)
    for (size_t k = 0; k < 4; ++k) {
      d = std::min(d, pointSegmentDistance(a[i], b[k], b[(k + 1) % 4]));
      d = std::min(d, pointSegmentDistance(b[i], a[k], a[(k + 1) % 4]));
    }
  return d;
}

std::optional<PlanViolation> checkSwingFootClearance(const std::vector<GaitSample>& plan,
                                                     const SoleRectangle& sole,
                                                     double min_distance_m) {
  for (const GaitSample& s : plan) {
    if (s.support == SupportPhase::kDouble) continue;
    const bool left_swings = s.support == SupportPhase::kRight;
    const FootPose& swing = left_swings ? s.left.pose : s.right.pose;
    const FootPose& stance = left_swings ? s.right.pose : s.left.pose;
    // each sole's corners lie within `reach` of its centre: soles whose centres are farther
    // apart than twice that and the distance asked cannot be closer (no corner needed)
    const double reach = sole.offset_m.norm() + std::hypot(sole.half_length_m, sole.half_width_m);
    if ((swing.p_W - stance.p_W).head<2>().norm() - 2.0 * reach > min_distance_m + 1e-9) continue;
    const double d = polygonDistance(soleCorners(swing, sole), soleCorners(stance, sole));
    if (d < min_distance_m)
      return PlanViolation{PlanViolation::Kind::kFootClearance,
                           s.phase.step,
                           s.t_s,
                           left_swings ? "l_sole" : "r_sole",
                           d,
                           min_distance_m};
  }
  return std::nullopt;
}

namespace {

// the least clearance of one swing sole's bottom edges above the ground, and where
struct SoleClearance {
  double clearance_m;
  Eigen::Vector3d point_W;
};
SoleClearance soleClearance(const FootPose& foot, const SoleRectangle& sole,
                            const GroundHeight& ground) {
  constexpr double kSpacing_m = 0.02;
  const Eigen::Isometry3d X = foot.X_W();
  const double l = sole.half_length_m, w = sole.half_width_m;
  const int n = std::max(1, static_cast<int>(std::ceil(2.0 * l / kSpacing_m)));
  SoleClearance worst{1e300, Eigen::Vector3d::Zero()};
  for (const double y : {-w, w}) {
    for (int k = 0; k <= n; ++k) {
      const double x = -l + 2.0 * l * k / n;
      const Eigen::Vector3d p =
          X * Eigen::Vector3d(sole.offset_m.x() + x, sole.offset_m.y() + y, 0.0);
      const double c = p.z() - ground(p.x(), p.y());
      if (c < worst.clearance_m) worst = {c, p};
    }
  }
  return worst;
}

// the least clearance a sole's bottom face can have: its lowest corner (the samples lie on
// the edges between corners) above the ground's ceiling over the corners' bounds in x and y
double clearanceBound(const FootPose& foot, const SoleRectangle& sole,
                      const GroundCeiling& ceiling) {
  constexpr double kRounding_m = 1e-9;  // of the samples' positions between the corners
  const Eigen::Isometry3d X = foot.X_W();
  const double l = sole.half_length_m, w = sole.half_width_m;
  double z_min = 1e300, x_min = 1e300, x_max = -1e300, y_min = 1e300, y_max = -1e300;
  for (const double x : {-l, l})
    for (const double y : {-w, w}) {
      const Eigen::Vector3d p =
          X * Eigen::Vector3d(sole.offset_m.x() + x, sole.offset_m.y() + y, 0.0);
      z_min = std::min(z_min, p.z());
      x_min = std::min(x_min, p.x());
      x_max = std::max(x_max, p.x());
      y_min = std::min(y_min, p.y());
      y_max = std::max(y_max, p.y());
    }
  return z_min - ceiling(x_min, x_max, y_min, y_max) - kRounding_m;
}

}  // namespace

TerrainClearance swingTerrainClearance(const std::vector<GaitSample>& plan,
                                       const SoleRectangle& sole, const GroundHeight& ground,
                                       double depth_m, const GroundCeiling& ceiling) {
  TerrainClearance out;
  for (const GaitSample& s : plan) {
    if (s.support == SupportPhase::kDouble) continue;
    const bool left_swings = s.support == SupportPhase::kRight;
    const FootPose& swing = left_swings ? s.left.pose : s.right.pose;
    // neither the worst so far nor a violation can come from this tick
    if (ceiling && out.clearance_m < 1e300) {
      const double bound = clearanceBound(swing, sole, ceiling);
      if (bound >= out.clearance_m && (out.first_violation || bound >= -depth_m)) continue;
    }
    const SoleClearance c = soleClearance(swing, sole, ground);
    const char* name = left_swings ? "l_sole" : "r_sole";
    if (c.clearance_m < out.clearance_m) {
      out.clearance_m = c.clearance_m;
      out.t_s = s.t_s;
      out.step = s.phase.step;
      out.sole = name;
      out.point_W = c.point_W;
    }
    if (!out.first_violation && c.clearance_m < -depth_m)
      out.first_violation = PlanViolation{PlanViolation::Kind::kTerrainClearance,
                                          s.phase.step,
                                          s.t_s,
                                          name,
                                          c.clearance_m,
                                          -depth_m};
  }
  return out;
}

}  // namespace lag
