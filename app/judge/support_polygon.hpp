// ZMP of a set of point contact forces and its signed distance to the support polygon
// (the convex hull of the contact points). Pure geometry: no MuJoCo, so it can be tested
// on hand-computed contact sets.
#pragma once

#include <Eigen/Core>

#include <vector>

namespace rh1 {

struct PointContact {
  Eigen::Vector3d p_W;  // [m] contact point, world frame
  Eigen::Vector3d f_W;  // [N] force the world exerts on the robot, world frame
};

struct Zmp {
  bool valid = false;       // false when the contacts carry no vertical load
  Eigen::Vector2d p{0, 0};  // [m] on the horizontal plane z = height
  double height = 0;        // [m] support height: normal-load-weighted mean contact height
  double fz = 0;            // [N] total vertical force
};

// Point where the horizontal moment of the contact forces vanishes, on the horizontal plane
// at the support height (DESIGN.md). Feet at different heights and slopes are handled
// because each force's moment arm includes its height above that plane.
Zmp computeZmp(const std::vector<PointContact>& contacts);

// Convex hull of 2-D points, counter-clockwise, no repeated or collinear vertices; the points
// are snapped to a micrometre grid first (the vertices are the snapped points).
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);
// The same into `hull`, snapping and sorting `points` in place: no allocation once both have
// grown to the contact count (the judges' tick).
void convexHull(std::vector<Eigen::Vector2d>& points, std::vector<Eigen::Vector2d>& hull);

// Signed distance from `p` to the convex polygon `hull` (counter-clockwise): positive
// inside (distance to the nearest edge), zero on an edge, negative outside. A hull of one
// or two points has no inside: the result is minus the distance to the point or segment.
double signedDistance(const std::vector<Eigen::Vector2d>& hull, const Eigen::Vector2d& p);

}  // namespace rh1
