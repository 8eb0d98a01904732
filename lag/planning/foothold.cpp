#include "lag/planning/foothold.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

namespace lag {
namespace {

constexpr double kContactTolerance = 0.002;  // [m] a grid point this near the plane touches it
// [m] a heel's room to a riser behind it (riserBehind): the landing's error, not a lift's
constexpr double kHeelRiserClearance_m = 0.010;

// Terrain heights on a 5 (along the sole) x 3 (across) grid, u and v from the sole centre.
struct SoleHeights {
  double u[5], v[3], h[5][3];
};


// The least-squares plane through the grid rows [i0, i1], raised until no terrain point is
// above it.
RestingPlane fitRows(const SoleHeights& g, int i0, int i1) {
  double mean_u = 0, mean_v = 0, mean_h = 0;
  int n = 0;
  for (int i = i0; i <= i1; ++i)
    for (int j = 0; j < 3; ++j) mean_u += g.u[i], mean_v += g.v[j], mean_h += g.h[i][j], ++n;
  mean_u /= n, mean_v /= n, mean_h /= n;
  double su = 0, sv = 0, suu = 0, svv = 0;
  for (int i = i0; i <= i1; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double du = g.u[i] - mean_u, dv = g.v[j] - mean_v;
      su += du * (g.h[i][j] - mean_h), sv += dv * (g.h[i][j] - mean_h);
      suu += du * du, svv += dv * dv;
    }
  }
  RestingPlane p;
  p.rise_fwd = suu > 0 ? su / suu : 0;
  p.rise_left = svv > 0 ? sv / svv : 0;
  auto plane = [&](int i, int j) {
    return mean_h + p.rise_fwd * (g.u[i] - mean_u) + p.rise_left * (g.v[j] - mean_v);
  };
  double lift = -1e9, sag = 1e9, own_sag = 1e9;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 3; ++j) {
      lift = std::max(lift, g.h[i][j] - plane(i, j));
      sag = std::min(sag, g.h[i][j] - plane(i, j));
      if (i >= i0 && i <= i1) own_sag = std::min(own_sag, g.h[i][j] - plane(i, j));
    }
  }
  p.height_m = mean_h - p.rise_fwd * mean_u - p.rise_left * mean_v + lift;
  p.unevenness_m = lift - sag;
  p.bearing_unevenness_m = lift - own_sag;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 3; ++j)
      if (g.h[i][j] - plane(i, j) > lift - kContactTolerance) ++p.contacts;
  p.one_face = i0 > 0 || i1 < 4;
  return p;
}

// Where a flat sole comes to rest on the terrain: the plane of the whole sole, of its heel
// half or of its toe half, each raised onto the highest point, whichever touches the most
// ground (across the foot of a ramp the whole-sole plane touches at both ends; across the top
// of one, a half's plane lies on one face with the edge under the sole, where the whole-sole
// plane would balance on the edge).
RestingPlane restingPlane(const SoleHeights& g, bool convex_edge) {
  const RestingPlane whole = fitRows(g, 0, 4), heel = fitRows(g, 0, 2), toe = fitRows(g, 2, 4);
  // over a convex edge the whole-sole plane rocks on the edge, however many grid points of a
  // shallow slope lie within the contact tolerance: the sole rests on one face
  RestingPlane best = convex_edge ? (toe.contacts >= heel.contacts ? toe : heel) : whole;
  for (const RestingPlane* half : {&toe, &heel})
    if (half->contacts > best.contacts) best = *half;
  best.unevenness_m = whole.unevenness_m;  // (the whole sole's own bearing spread is the same)
  return best;
}

// Changes of slope under the sole's centre line, by second differences of the terrain 1 cm
// apart: where they lie along the sole [m], and whether any bends down (a convex edge, as
// at the top of a ramp; concave ones, as at its foot, bend up).
struct Edges {
  std::vector<double> at;
  bool convex = false;
};
Edges edgesUnder(const Eigen::Vector2d& c, const Eigen::Vector2d& fwd, const GroundHeight& terrain,
                 const FootholdOptions& sole) {
  constexpr double kStep = 0.01;       // [m]
  constexpr double kCurvature = 3e-4;  // [m] second difference that marks a kink
  const int n = static_cast<int>(std::lround(sole.half_length_m / kStep));
  auto h = [&](int i) {
    const Eigen::Vector2d q = c + (i * kStep) * fwd;
    return terrain(q.x(), q.y());
  };
  Edges e;
  for (int i = -n + 1; i < n; ++i) {
    const double bend = h(i + 1) - 2 * h(i) + h(i - 1);
    if (std::abs(bend) > kCurvature) e.at.push_back(i * kStep);
    if (bend < -kCurvature) e.convex = true;
  }
  return e;
}

// Terrain heights on the grid under a sole centred at c, heading fwd.
SoleHeights gridUnder(const Eigen::Vector2d& c, const Eigen::Vector2d& fwd,
                      const GroundHeight& terrain, const FootholdOptions& sole) {
  const Eigen::Vector2d left(-fwd.y(), fwd.x());
  SoleHeights grid;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double u = (i - 2) * 0.5 * sole.half_length_m, v = (j - 1) * sole.half_width_m;
      const Eigen::Vector2d q = c + u * fwd + v * left;
      grid.u[i] = u;
      grid.v[j] = v;
      grid.h[i][j] = terrain(q.x(), q.y());
    }
  }
  return grid;
}

// The ground under a sole centred at c, heading fwd: the changes of slope, and the plane the
// sole comes to rest on.
struct Ground {
  Edges edges;
  RestingPlane plane;
};
// [m] how far the ground under the sole's centre line and long edges, every 1 cm, rises above
// `plane` at most: a bump narrower than the grid's 5.5 cm spacing (a bar across the path) that
// the grid steps over
double bumpAbove(const RestingPlane& plane, const Eigen::Vector2d& c, const Eigen::Vector2d& fwd,
                 const GroundHeight& terrain, const FootholdOptions& sole) {
  constexpr double kStep = 0.01;  // [m]
  const Eigen::Vector2d left(-fwd.y(), fwd.x());
  const int n = static_cast<int>(std::lround(sole.half_length_m / kStep));
  double bump = 0.0;
  for (const double v : {-sole.half_width_m, 0.0, sole.half_width_m})
    for (int i = -n; i <= n; ++i) {
      const double u = i * kStep;
      const Eigen::Vector2d q = c + u * fwd + v * left;
      const double h = terrain(q.x(), q.y());
      bump = std::max(bump, h - (plane.height_m + plane.rise_fwd * u + plane.rise_left * v));
    }
  return bump;
}

Ground groundUnder(const Eigen::Vector2d& c, const Eigen::Vector2d& fwd,
                   const GroundHeight& terrain, const FootholdOptions& sole) {
  Ground g;
  g.edges = edgesUnder(c, fwd, terrain, sole);
  g.plane = restingPlane(gridUnder(c, fwd, terrain, sole), g.edges.convex);
  // A bump the grid missed that stands more than the unevenness allowed above the plane: the
  // sole would rest on it, not on the plane (a 2 cm bar 4 cm deep between two grid points: the
  // landing was planned flat on the floor, its swing sole 20 mm inside the bar)
  const double bump = bumpAbove(g.plane, c, fwd, terrain, sole);
  if (bump > kMaxFootholdUnevenness_m) {
    g.plane.unevenness_m = std::max(g.plane.unevenness_m, bump);
    g.plane.bearing_unevenness_m = std::max(g.plane.bearing_unevenness_m, bump);
  }
  return g;
}

// Resting on one face of an edge: the first and last points along the sole's centre line
// [m, from the sole centre] that bear on it.
std::pair<double, double> bearingSpan(const RestingPlane& plane, const Eigen::Vector2d& c,
                                      const Eigen::Vector2d& fwd, const GroundHeight& terrain,
                                      const FootholdOptions& sole) {
  constexpr double kStep = 0.01;  // [m]
  const int n = static_cast<int>(std::lround(sole.half_length_m / kStep));
  double first = 1e9, last = -1e9;
  for (int i = -n; i <= n; ++i) {
    const double u = i * kStep;
    const Eigen::Vector2d q = c + u * fwd;
    // a tighter tolerance than the grid's: next to a shallow edge the other face stays
    // within 2 mm of the plane for centimetres, without bearing any load
    constexpr double kBearing = 5e-4;  // [m]
    if (terrain(q.x(), q.y()) > plane.height_m + plane.rise_fwd * u - kBearing) {
      first = std::min(first, u);
      last = std::max(last, u);
    }
  }
  return {first, last};
}

// How far the ZMP point (support_point_x along the sole) lies from where the support under it
// ends [m]. Resting on one face of a convex edge, the support is the part of the sole touching
// that face (along the centre line, between its first and last bearing points): a ZMP point
// over the other face has nothing under it. Otherwise the sole bears on the whole of the
// ground under it and the distance is to the nearest change of slope, whose exact position
// the plan cannot count on.
double supportClearance(const Ground& ground, const Eigen::Vector2d& c, const Eigen::Vector2d& fwd,
                        const GroundHeight& terrain, const FootholdOptions& sole) {
  const RestingPlane& plane = ground.plane;
  if (!plane.one_face) {
    double nearest = 1e9;
    for (double u : ground.edges.at)
      nearest = std::min(nearest, std::abs(u - sole.support_point_x_m));
    return nearest;
  }
  const auto [first, last] = bearingSpan(plane, c, fwd, terrain, sole);
  return std::min(sole.support_point_x_m - first, last - sole.support_point_x_m);
}

// Whether the ground within `clearance` beyond the sole's end in `direction` (+1: ahead of the
// toe, -1: behind the heel) rises more than 1 cm above the plane the sole rests on.
// Ahead, a riser that close catches the toe when the foot lifts next (on 6 cm stairs a toe
// 1.7-2.4 cm from the riser caught the nosing; 2.5 cm cleared it). Behind, the foot has just
// come down past that riser's nosing, stepping down facing forward (or up walking backwards):
// off a 2 cm board a heel planned 5 mm from the riser landed a few millimetres back, against
// it, and the walk fell.
bool riserBeyond(int direction, double clearance, const Ground& ground, const Eigen::Vector2d& c,
                 const Eigen::Vector2d& fwd, const GroundHeight& terrain,
                 const FootholdOptions& sole) {
  constexpr double kRiser = 0.01, kStep = 0.005;  // [m]
  for (double g = kStep; g <= clearance + 1e-9; g += kStep) {
    const double u = direction * (sole.half_length_m + g);
    const Eigen::Vector2d q = c + u * fwd;
    if (terrain(q.x(), q.y()) > ground.plane.height_m + ground.plane.rise_fwd * u + kRiser)
      return true;
  }
  return false;
}
bool riserAhead(const Ground& ground, const Eigen::Vector2d& c, const Eigen::Vector2d& fwd,
                const GroundHeight& terrain, const FootholdOptions& sole) {
  return riserBeyond(+1, sole.riser_clearance_m, ground, c, fwd, terrain, sole);
}
bool riserBehind(const Ground& ground, const Eigen::Vector2d& c, const Eigen::Vector2d& fwd,
                 const GroundHeight& terrain, const FootholdOptions& sole) {
  return riserBeyond(-1, kHeelRiserClearance_m, ground, c, fwd, terrain, sole);
}

// The smallest forward shift of a landing (within ±6 cm) that puts its sole on ground that
// is one plane within 1 cm (not across a stair edge), keeps its ZMP point
// sole.edge_clearance_m (3 cm unless the walk says otherwise) inside the ground's support (a ZMP
// planned at or past an edge of the support has nothing around it to balance with) and, if
// asked, its toe sole.riser_clearance_m short of a riser. Without such a shift: the even one with
// the most clearance. Only where no shift puts the whole sole on one plane, as on treads
// shorter than the sole, the same for a sole resting on one face with its end over the edge
// (kept second: a whole sole that bears leaves the closed loop more room). 0 when none rests
// (the caller then refuses the landing).
double edgeClearShift(const FootPose& support, const StepParams& level, Side side,
                      const GroundHeight& terrain, const FootholdOptions& sole) {
  // how far the landing's ZMP point lies inside its support, moved by `shift`; nullopt where
  // the sole does not rest (across an edge, or with `overhang` not even on one face) or its toe
  // is short of a riser
  auto clearanceAt = [&](double shift, bool overhang) -> std::optional<double> {
    StepParams moved = level;
    moved.lx += shift;
    const FootPose flat = landingPose(support, moved, side);
    const double heading = flat.yaw();
    const Eigen::Vector2d fwd(std::cos(heading), std::sin(heading));
    const Ground ground = groundUnder(flat.p_W.head<2>(), fwd, terrain, sole);
    const double spread = overhang ? ground.plane.bearing_unevenness_m : ground.plane.unevenness_m;
    if (spread > kMaxFootholdUnevenness_m) return std::nullopt;
    if (sole.riser_clearance_m > 0 && (riserAhead(ground, flat.p_W.head<2>(), fwd, terrain, sole) ||
                                       riserBehind(ground, flat.p_W.head<2>(), fwd, terrain, sole)))
      return std::nullopt;
    return supportClearance(ground, flat.p_W.head<2>(), fwd, terrain, sole);
  };
  // Within 6 cm no landing keeps its ZMP point inside the support: the sole would stand on an
  // edge it cannot balance on (a 0.10 m step onto a 4 cm platform landed with its ZMP point 5.7
  // cm off the platform, and the walk fell). Further on, up to kMaxForwardShift_m, the sole
  // may rest wholly on the next face. Only on, the way the step goes (back for a step
  // backwards): shortened instead, every step onto the platform came back beside the other
  // foot, and the walk marked time before it; and so did 0.10 m steps backwards down 8 cm
  // stairs of 0.30 m treads while "on" meant +x only (17 steps in place at the top).
  const double onwards = level.lx < 0.0 ? -1.0 : 1.0;
  auto shiftAhead = [&]() -> std::optional<double> {
    for (int cm = 7; cm <= static_cast<int>(std::lround(100 * kMaxForwardShift_m)); ++cm)
      for (const bool overhang : {false, true}) {
        const std::optional<double> clearance = clearanceAt(onwards * 0.01 * cm, overhang);
        if (clearance && *clearance >= sole.edge_clearance_m) return onwards * 0.01 * cm;
      }
    return std::nullopt;
  };
  for (const bool overhang : {false, true}) {
    double best_shift = 0, best_clearance = -1e9;
    for (double shift :
         {0.0, 0.01, -0.01, 0.02, -0.02, 0.03, -0.03, 0.04, -0.04, 0.05, -0.05, 0.06, -0.06}) {
      const std::optional<double> clearance = clearanceAt(shift, overhang);
      if (!clearance) continue;
      if (*clearance >= sole.edge_clearance_m) return shift;
      if (*clearance > best_clearance) best_clearance = *clearance, best_shift = shift;
    }
    if (best_clearance > -1e9) {
      if (const std::optional<double> ahead = shiftAhead()) return *ahead;
      return best_shift;
    }
  }
  // Nothing within 6 cm rests (a bar under each): refused, naming the step. Moved ahead
  // instead, a 0.12 m step over a 4 cm bar became a 0.28 m one, which no shaping brings within
  // reach, and the refusal named the first step the shaping's last try broke, not that one.
  return 0.0;
}

}  // namespace

Foothold fitFoothold(const FootPose& support, const StepParams& level, Side side,
                     const GroundHeight& ground, const FootholdOptions& options) {
  Foothold out;
  StepParams moved = level;
  moved.lz = 0;
  if (options.keep_zmp_from_edges) out.lx_shift_m = edgeClearShift(support, moved, side, ground, options);
  moved.lx += out.lx_shift_m;
  const FootPose flat = landingPose(support, moved, side);
  const double heading = flat.yaw();
  const Eigen::Vector2d fwd(std::cos(heading), std::sin(heading));
  out.plane = groundUnder(flat.p_W.head<2>(), fwd, ground, options).plane;
  return out;
}

SoleGround groundUnderSole(const Eigen::Vector2d& centre, double heading_rad,
                           const GroundHeight& ground, const FootholdOptions& options) {
  const Eigen::Vector2d fwd(std::cos(heading_rad), std::sin(heading_rad));
  const Ground g = groundUnder(centre, fwd, ground, options);
  SoleGround out;
  out.plane = g.plane;
  out.support_clearance_m = supportClearance(g, centre, fwd, ground, options);
  out.bearing_from_m = -options.half_length_m;
  out.bearing_to_m = options.half_length_m;
  if (g.plane.one_face) {
    // (a centre line that touches neither face, between two grid points, keeps the whole sole)
    const auto [first, last] = bearingSpan(g.plane, centre, fwd, ground, options);
    if (first <= last) {
      out.bearing_from_m = first;
      out.bearing_to_m = last;
    }
  }
  out.riser_ahead = options.riser_clearance_m > 0 && riserAhead(g, centre, fwd, ground, options);
  out.riser_behind = options.riser_clearance_m > 0 && riserBehind(g, centre, fwd, ground, options);
  return out;
}

bool clearOfEdges(const SoleGround& ground, const FootholdOptions& options) {
  return !options.keep_zmp_from_edges ||
         (ground.support_clearance_m >= options.edge_clearance_m && !ground.riser_ahead &&
          !ground.riser_behind);
}

}  // namespace lag
