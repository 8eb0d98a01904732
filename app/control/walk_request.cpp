#include "app/control/walk_request.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "lag/math/angles.hpp"
#include "app/core/errors.hpp"

namespace rh1 {
namespace {
constexpr double kDeg = lag::kRadPerDeg;
// [m] terrain under a sole farther than this from one plane: the sole would straddle an edge
constexpr double kMaxUnevenness = 0.01;
constexpr double kContactTolerance = 0.002;  // [m] a grid point this near the plane touches it

// Terrain heights on a 5 (along the sole) x 3 (across) grid, u and v from the sole centre.
struct SoleHeights {
  double u[5], v[3], h[5][3];
};

struct RestingPlane {
  double height = 0;                   // [m] at the sole centre
  double rise_fwd = 0, rise_left = 0;  // slopes along and across the sole
  double unevenness = 0;               // [m] spread of the terrain about the plane
  int contacts = 0;                    // grid points touching it
  bool one_face = false;               // a half's plane: the sole rests on one face of an edge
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
  double lift = -1e9, sag = 1e9;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 3; ++j) {
      lift = std::max(lift, g.h[i][j] - plane(i, j));
      sag = std::min(sag, g.h[i][j] - plane(i, j));
    }
  }
  p.height = mean_h - p.rise_fwd * mean_u - p.rise_left * mean_v + lift;
  p.unevenness = lift - sag;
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
  best.unevenness = whole.unevenness;
  return best;
}

// Changes of slope under the sole's centre line, by second differences of the terrain 1 cm
// apart: where they lie along the sole [m], and whether any bends down (a convex edge, as
// at the top of a ramp; concave ones, as at its foot, bend up).
struct Edges {
  std::vector<double> at;
  bool convex = false;
};
Edges edgesUnder(const Eigen::Vector2d& c, const Eigen::Vector2d& fwd, const TerrainHeight& terrain,
                 const SoleSize& sole) {
  constexpr double kStep = 0.01;       // [m]
  constexpr double kCurvature = 3e-4;  // [m] second difference that marks a kink
  const int n = static_cast<int>(std::lround(sole.half_length / kStep));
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
                      const TerrainHeight& terrain, const SoleSize& sole) {
  const Eigen::Vector2d left(-fwd.y(), fwd.x());
  SoleHeights grid;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double u = (i - 2) * 0.5 * sole.half_length, v = (j - 1) * sole.half_width;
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
Ground groundUnder(const Eigen::Vector2d& c, const Eigen::Vector2d& fwd,
                   const TerrainHeight& terrain, const SoleSize& sole) {
  Ground g;
  g.edges = edgesUnder(c, fwd, terrain, sole);
  g.plane = restingPlane(gridUnder(c, fwd, terrain, sole), g.edges.convex);
  return g;
}

// How far the ZMP point (support_point_x along the sole) lies from where the support under it
// ends [m]. Resting on one face of a convex edge, the support is the part of the sole touching
// that face (along the centre line, between its first and last bearing points): a ZMP point
// over the other face has nothing under it. Otherwise the sole bears on the whole of the
// ground under it and the distance is to the nearest change of slope, whose exact position
// the plan cannot count on.
double supportClearance(const Ground& ground, const Eigen::Vector2d& c, const Eigen::Vector2d& fwd,
                        const TerrainHeight& terrain, const SoleSize& sole) {
  constexpr double kStep = 0.01;  // [m]
  const RestingPlane& plane = ground.plane;
  if (!plane.one_face) {
    double nearest = 1e9;
    for (double u : ground.edges.at)
      nearest = std::min(nearest, std::abs(u - sole.support_point_x));
    return nearest;
  }
  const int n = static_cast<int>(std::lround(sole.half_length / kStep));
  double first = 1e9, last = -1e9;
  for (int i = -n; i <= n; ++i) {
    const double u = i * kStep;
    const Eigen::Vector2d q = c + u * fwd;
    // a tighter tolerance than the grid's: next to a shallow edge the other face stays
    // within 2 mm of the plane for centimetres, without bearing any load
    constexpr double kBearing = 5e-4;  // [m]
    if (terrain(q.x(), q.y()) > plane.height + plane.rise_fwd * u - kBearing) {
      first = std::min(first, u);
      last = std::max(last, u);
    }
  }
  return std::min(sole.support_point_x - first, last - sole.support_point_x);
}

// Whether the ground within sole.riser_clearance ahead of the toe rises more than 1 cm above
// the plane the sole rests on: a riser that close catches the toe when the foot lifts next
// (on 6 cm stairs a toe 1.7-2.4 cm from the riser caught the nosing; 2.5 cm cleared it).
bool riserAhead(const Ground& ground, const Eigen::Vector2d& c, const Eigen::Vector2d& fwd,
                const TerrainHeight& terrain, const SoleSize& sole) {
  constexpr double kRiser = 0.01, kStep = 0.005;  // [m]
  for (double g = kStep; g <= sole.riser_clearance + 1e-9; g += kStep) {
    const double u = sole.half_length + g;
    const Eigen::Vector2d q = c + u * fwd;
    if (terrain(q.x(), q.y()) > ground.plane.height + ground.plane.rise_fwd * u + kRiser)
      return true;
  }
  return false;
}

// The smallest forward shift of a landing (within ±6 cm) that puts its sole on ground that
// is one plane within 1 cm (not across a stair edge), keeps its ZMP point
// sole.edge_clearance (3 cm unless the walk says otherwise) inside the ground's support (a ZMP
// planned at or past an edge of the support has nothing around it to balance with) and, if
// asked, its toe sole.riser_clearance short of a riser. Without such a shift: the even one with
// the most clearance, or 0 when none is even (the caller then refuses the landing).
double edgeClearShift(const lag::FootPose& support, const lag::StepParams& level, lag::Side side,
                      const TerrainHeight& terrain, const SoleSize& sole) {
  double best_shift = 0, best_clearance = -1e9;
  for (double shift :
       {0.0, 0.01, -0.01, 0.02, -0.02, 0.03, -0.03, 0.04, -0.04, 0.05, -0.05, 0.06, -0.06}) {
    lag::StepParams moved = level;
    moved.lx += shift;
    const lag::FootPose flat = lag::landingPose(support, moved, side);
    const double heading = flat.yaw();
    const Eigen::Vector2d fwd(std::cos(heading), std::sin(heading));
    const Ground ground = groundUnder(flat.p_W.head<2>(), fwd, terrain, sole);
    if (ground.plane.unevenness > kMaxUnevenness) continue;
    const double clearance = supportClearance(ground, flat.p_W.head<2>(), fwd, terrain, sole);
    if (sole.riser_clearance > 0 && riserAhead(ground, flat.p_W.head<2>(), fwd, terrain, sole))
      continue;
    if (clearance >= sole.edge_clearance) return shift;
    if (clearance > best_clearance) best_clearance = clearance, best_shift = shift;
  }
  return best_shift;
}

}  // namespace

lag::GaitParams gaitParams(const GaitSpec& gait, double home_com_height, double dt,
                           double toe_offset) {
  lag::GaitParams p;
  p.step_time_s = gait.step_time;
  p.double_support_s = gait.double_support;
  p.com_height_m = gait.com_height.value_or(home_com_height);
  p.swing_height_m = gait.swing_height;
  p.swing_vertical_fraction = gait.swing_vertical;
  p.preview_s = gait.preview;
  p.dt_s = dt;
  p.toe_off.max_pitch_rad = gait.toe_off_deg * kDeg;
  p.toe_off.toe_offset_m = toe_offset;
  p.toe_off.peak_fraction = gait.toe_off_peak;
  p.toe_off.end_fraction = gait.toe_off_end;
  p.toe_off.lead_s = gait.toe_off_lead;
  p.toe_off.reversed = gait.toe_off_reversed;
  p.zmp_offset_x_m = gait.zmp_offset_x;
  p.com_height_lag_s = gait.com_height_lag;
  p.torso_lean.up = gait.torso_lean_up;
  p.torso_lean.down = gait.torso_lean_down;
  p.torso_lean.stairs = gait.torso_lean_stairs_deg * kDeg;
  return p;
}

std::vector<PlannedStep> expandSteps(const WalkSpec& walk) {
  std::vector<PlannedStep> out;
  for (const StepSpec& s : walk.steps) {
    PlannedStep p;
    p.params.lx = s.lx;
    p.params.ly = s.ly;
    p.params.lz = s.lz.value_or(0.0);
    p.params.yaw = s.yaw_deg * kDeg;
    p.params.roll = s.roll_deg.value_or(0.0) * kDeg;
    p.params.pitch = -s.pitch_deg.value_or(0.0) * kDeg;
    p.lz_given = s.lz.has_value();
    p.roll_given = s.roll_deg.has_value();
    p.pitch_given = s.pitch_deg.has_value();
    p.line = s.line;
    for (int r = 0; r < s.repeat; ++r) out.push_back(p);
  }
  return out;
}

void followTerrain(std::vector<PlannedStep>& steps, size_t first, const lag::FootPose& left0,
                   const lag::FootPose& right0, lag::Side first_swing, const TerrainHeight& terrain,
                   const SoleSize& sole, const std::string& file) {
  // feet[0]: the first swing foot standing, feet[1]: the first support foot (lag's layout)
  std::vector<lag::FootPose> feet = {first_swing == lag::Side::kLeft ? left0 : right0,
                                     first_swing == lag::Side::kLeft ? right0 : left0};
  lag::Side side = first_swing;
  for (size_t n = 0; n < steps.size(); ++n) {
    const lag::FootPose& support = feet.back();
    lag::StepParams& p = steps[n].params;
    if (n >= first) {
      // where the sole lands on level ground, then the terrain under it: a least-squares plane
      // through a 5 x 3 grid of heights over the sole, raised until no terrain point is above
      // it (so the sole rests on the surface, also across a change of slope)
      lag::StepParams level = p;
      level.lz = 0;
      if (sole.keep_zmp_from_edges) level.lx += edgeClearShift(support, level, side, terrain, sole);
      p.lx = level.lx;
      const lag::FootPose flat = lag::landingPose(support, level, side);
      const double heading = flat.yaw();
      const Eigen::Vector2d fwd(std::cos(heading), std::sin(heading));
      const RestingPlane plane = groundUnder(flat.p_W.head<2>(), fwd, terrain, sole).plane;
      if (plane.unevenness > kMaxUnevenness) {
        throw InputError(
            fileLine(file, steps[n].line),
            "step " + std::to_string(n + 1) + " lands across a terrain edge (" +
                std::to_string(static_cast<int>(std::lround(plane.unevenness * 1000))) +
                " mm of unevenness under the sole): lengthen or shorten the steps "
                "before it, or give its lz");
      }
      const double rise_fwd = plane.rise_fwd, rise_left = plane.rise_left;
      if (!steps[n].lz_given) p.lz = plane.height - support.p_W.z();
      if (!steps[n].pitch_given) p.pitch = -std::atan(rise_fwd);
      if (!steps[n].roll_given) p.roll = std::atan(rise_left);
    }
    feet.push_back(lag::landingPose(support, p, side));
    side = lag::opposite(side);
  }
}

lag::StepCommand stepCommand(const CommandEvent& c) {
  lag::StepCommand out;
  out.lx = c.lx;
  out.ly = c.ly;
  out.lz = c.lz;
  if (c.yaw_deg) out.yaw = *c.yaw_deg * kDeg;
  if (c.roll_deg) out.roll = *c.roll_deg * kDeg;
  if (c.pitch_deg) out.pitch = -*c.pitch_deg * kDeg;
  return out;
}

bool isClosingStep(const std::vector<PlannedStep>& steps, size_t index) {
  return index + 1 == steps.size() && steps[index].params.lx == 0 && steps[index].params.yaw == 0;
}

}  // namespace rh1
