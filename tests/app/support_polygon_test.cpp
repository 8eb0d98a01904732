// ZMP and support-polygon math on hand-computed contact sets.
#include <gtest/gtest.h>

#include "app/support_polygon.hpp"

namespace rh1 {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// The four corners of a 0.22 x 0.13 sole centred at (cx, cy), each carrying fz [N].
std::vector<PointContact> sole(double cx, double cy, double fz, double z = 0) {
  std::vector<PointContact> c;
  for (double sx : {-0.11, 0.11})
    for (double sy : {-0.065, 0.065})
      c.push_back({Vector3d(cx + sx, cy + sy, z), Vector3d(0, 0, fz)});
  return c;
}

std::vector<Vector2d> points(const std::vector<PointContact>& c) {
  std::vector<Vector2d> p;
  for (const auto& x : c) p.emplace_back(x.p_W.x(), x.p_W.y());
  return p;
}

TEST(Zmp, OneFootEvenLoadIsItsCentre) {
  const Zmp z = computeZmp(sole(0.3, 0.09, 100));
  ASSERT_TRUE(z.valid);
  EXPECT_NEAR(z.p.x(), 0.3, 1e-12);
  EXPECT_NEAR(z.p.y(), 0.09, 1e-12);
  EXPECT_NEAR(z.fz, 400, 1e-9);
}

TEST(Zmp, UnevenLoadMovesTowardsTheLoadedCorner) {
  // 300 N on the front-left corner (0.11, 0.065), 100 N on each of the others:
  // x = (0.11*300 + 0.11*100 - 0.11*100 - 0.11*100) / 600 = 0.11*200/600
  auto c = sole(0, 0, 100);
  c[3].f_W.z() = 300;
  const Zmp z = computeZmp(c);
  EXPECT_NEAR(z.p.x(), 0.11 * 200.0 / 600.0, 1e-12);
  EXPECT_NEAR(z.p.y(), 0.065 * 200.0 / 600.0, 1e-12);
}

TEST(Zmp, TwoFeetAtDifferentLoads) {
  // left sole at y=+0.09 with 3 x the right's load: y = (0.09*3 - 0.09*1)/4 = 0.045
  auto c = sole(0, 0.09, 150);
  for (const auto& r : sole(0, -0.09, 50)) c.push_back(r);
  const Zmp z = computeZmp(c);
  EXPECT_NEAR(z.p.y(), 0.045, 1e-12);
  EXPECT_NEAR(z.p.x(), 0.0, 1e-12);
}

TEST(Zmp, HorizontalForceAboveThePlaneShiftsIt) {
  // one contact at height 0.1 above the other, pushing +x with 50 N; both 100 N vertical.
  // Support height h = 0.05; px = (0*100 + 0*100 - (0-0.05)*0 - (0.1-0.05)*50)/200
  std::vector<PointContact> c = {{Vector3d(0, 0, 0), Vector3d(0, 0, 100)},
                                 {Vector3d(0, 0, 0.1), Vector3d(50, 0, 100)}};
  const Zmp z = computeZmp(c);
  EXPECT_NEAR(z.height, 0.05, 1e-12);
  EXPECT_NEAR(z.p.x(), -0.05 * 50 / 200.0, 1e-12);
}

TEST(Zmp, NoLoadIsInvalid) {
  EXPECT_FALSE(computeZmp({}).valid);
  EXPECT_FALSE(computeZmp(sole(0, 0, 0)).valid);
}

TEST(SupportPolygon, HullOfTwoStaggeredSolesHasSixVertices) {
  auto c = sole(0, 0.09, 1);
  for (const auto& r : sole(0.1, -0.09, 1)) c.push_back(r);
  const auto hull = convexHull(points(c));
  // staggered feet: the inner corners (two per sole) drop out, except where they are on
  // the hull; hand count gives 6 here
  EXPECT_EQ(hull.size(), 6u);
}

TEST(SupportPolygon, MarginInsideOnEdgeOutside) {
  const auto hull = convexHull(points(sole(0, 0, 1)));
  ASSERT_EQ(hull.size(), 4u);
  // centre: nearest edge is the side at 0.065
  EXPECT_NEAR(signedDistance(hull, Vector2d(0, 0)), 0.065, 1e-12);
  // 0.1 forward: 0.01 from the toe
  EXPECT_NEAR(signedDistance(hull, Vector2d(0.1, 0)), 0.01, 1e-12);
  // on the toe edge
  EXPECT_NEAR(signedDistance(hull, Vector2d(0.11, 0.02)), 0.0, 1e-12);
  // 3 cm behind the heel
  EXPECT_NEAR(signedDistance(hull, Vector2d(-0.14, 0)), -0.03, 1e-12);
  // diagonal outside the corner (0.11, 0.065) by (0.03, 0.04): distance 0.05
  EXPECT_NEAR(signedDistance(hull, Vector2d(0.14, 0.105)), -0.05, 1e-12);
}

TEST(SupportPolygon, TwoFeetDoubleSupportMarginBetweenThem) {
  auto c = sole(0, 0.09, 1);
  for (const auto& r : sole(0, -0.09, 1)) c.push_back(r);
  const auto hull = convexHull(points(c));
  ASSERT_EQ(hull.size(), 4u);  // a 0.22 x 0.31 rectangle
  // the point between the feet is inside the polygon even though no foot is under it
  EXPECT_NEAR(signedDistance(hull, Vector2d(0, 0)), 0.11, 1e-12);
}

TEST(SupportPolygon, DegenerateHulls) {
  const std::vector<Vector2d> line = {{0, 0}, {1, 0}, {0.5, 0}};
  const auto hull = convexHull(line);
  ASSERT_EQ(hull.size(), 2u);
  EXPECT_NEAR(signedDistance(hull, Vector2d(0.5, 0.2)), -0.2, 1e-12);
  EXPECT_NEAR(signedDistance(convexHull({{1, 1}}), Vector2d(1, 2)), -1.0, 1e-12);
}

}  // namespace
}  // namespace rh1
