// Where a sole comes to rest on uneven ground: the plane it lands on (height, slopes along
// and across the sole), and the small forward shift of a landing that keeps its ZMP point off
// an edge of the ground's support and its toe short of a riser. The ground is any height
// field; the bench gives it MuJoCo ray casts, a robot would give it its terrain map.
#pragma once

#include <functional>

#include "lag/footsteps/foot_pose.hpp"
#include "lag/footsteps/footsteps.hpp"

namespace lag {

// The ground's height under a point (x, y) [m], from whatever knows the terrain.
using GroundHeight = std::function<double(double x, double y)>;
// [m] a height the ground exceeds nowhere over the rectangle [x_min, x_max] x [y_min, y_max]
// (+infinity: unknown). It lets a scan skip what cannot reach the ground without asking the
// height under every point.
using GroundCeiling =
    std::function<double(double x_min, double x_max, double y_min, double y_max)>;

// [m] ground under a sole farther than this from one plane: the sole would straddle an edge
inline constexpr double kMaxFootholdUnevenness_m = 0.01;
// [m] a landing is moved on, the way its step goes, by up to this (instead of 6 cm either way)
// when no nearer one keeps its ZMP point inside the ground's support: the step reaches onto the
// next face
inline constexpr double kMaxForwardShift_m = 0.20;

struct FootholdOptions {
  // the sole's rectangle, centred on the sole frame
  double half_length_m = 0.11, half_width_m = 0.065;
  double support_point_x_m = 0;  // where the ZMP reference lies, forward of the sole centre
  // move a landing by up to 6 cm so that its ZMP point keeps edge_clearance_m inside the
  // ground's support (from a change of slope, or from a convex edge's end of the face it
  // rests on)
  bool keep_zmp_from_edges = false;
  double edge_clearance_m = 0.03;
  // with keep_zmp_from_edges: the ground this far ahead of the toe must not rise more than
  // 1 cm above the sole (a riser), so the next swing can lift the toe clear of the nosing;
  // 0: off
  double riser_clearance_m = 0;
};

// The plane a flat sole comes to rest on: the least-squares plane through a 5 x 3 grid of
// heights over the sole, raised until no ground point is above it (so the sole rests on the
// surface, also across a change of slope), or the plane of its heel or toe half when that
// touches more ground (on one face of an edge).
struct RestingPlane {
  double height_m = 0;                 // at the sole centre
  double rise_fwd = 0, rise_left = 0;  // slopes along and across the sole
  double unevenness_m = 0;             // spread of the ground about the whole sole's plane
  // the same under the part it rests on: on one face of a convex edge (one_face), its heel or
  // toe half; the rest of the sole may overhang lower ground, as a toe over a stair's nosing
  double bearing_unevenness_m = 0;
  int contacts = 0;                    // grid points touching it
  // a heel or toe half's plane, which touches more ground than the whole sole's: the sole
  // rests on one face of an edge (or of a kink the whole-sole plane bridges)
  bool one_face = false;
  // the sole rests on it: the ground it bears on is within kMaxFootholdUnevenness_m of it
  bool rests() const { return bearing_unevenness_m <= kMaxFootholdUnevenness_m; }
};

// The ground under a step's landing from `support`, the step laid out on level ground
// (level.lz is ignored).
struct Foothold {
  double lx_shift_m = 0;  // the forward shift chosen (0 unless keep_zmp_from_edges)
  RestingPlane plane;     // under the shifted landing
  // the whole sole on one plane
  bool even() const { return plane.unevenness_m <= kMaxFootholdUnevenness_m; }
  // the sole rests on one plane, the whole of it or one face of an edge with the rest over
  // lower ground: what bears is flat, and the plan's support is that part (groundUnderSole)
  bool rests() const { return plane.rests(); }
};
Foothold fitFoothold(const FootPose& support, const StepParams& level, Side side,
                     const GroundHeight& ground, const FootholdOptions& options);

// The ground under a sole centred at `centre` [m] heading `heading_rad`, as a landing fitted
// there would meet it: the plane it rests on, and how far its ZMP point
// (options.support_point_x_m) lies from where that support ends (a change of slope, or the end
// of the face it rests on) [m]. For a landing moved after it was fitted (a step that catches a
// push).
struct SoleGround {
  RestingPlane plane;
  double support_clearance_m = 0;
  // [m, along the sole from its centre] the part of the sole that bears: the whole sole,
  // or, resting on one face of an edge, from its first to its last point touching that face
  // (found every 1 cm along the sole's centre line); always from <= to
  double bearing_from_m = 0, bearing_to_m = 0;
  bool riser_ahead = false;  // a riser within options.riser_clearance_m of the toe (0: unchecked)
  bool riser_behind = false;  // a riser 1 cm or less behind the heel (unchecked as riser_ahead)
};
SoleGround groundUnderSole(const Eigen::Vector2d& centre, double heading_rad,
                           const GroundHeight& ground, const FootholdOptions& options);
// Whether a sole on `ground` keeps what a landing on followed terrain keeps from edges
// (options.keep_zmp_from_edges): its ZMP point options.edge_clearance_m inside the support, and
// no riser near its toe or heel. True when edges are not kept. For landings placed after the
// fit (moved by the stepping, or offered in a refusal).
bool clearOfEdges(const SoleGround& ground, const FootholdOptions& options);

}  // namespace lag
