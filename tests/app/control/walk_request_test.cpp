// Terrain following of the landings: plane fits on slopes, resting on a change of slope,
// refusing a sole across a stair edge.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "app/core/errors.hpp"
#include "app/walk/walk_request.hpp"
#include "lag/math/angles.hpp"

namespace rh1 {
namespace {

constexpr double kDeg = lag::kRadPerDeg;

std::vector<PlannedStep> straight(int n, double lx) {
  std::vector<PlannedStep> steps(static_cast<size_t>(n));
  for (auto& s : steps) {
    s.params.lx = lx;
    s.params.ly = 0.18;
    s.line = 7;
  }
  return steps;
}

lag::FootPose foot(double x, double y) {
  lag::FootPose p;
  p.p_W = Eigen::Vector3d(x, y, 0);
  return p;
}

TEST(FollowTerrain, SlopeGivesPitchAndRise) {
  // a 5 deg slope everywhere: z = x tan 5
  const double t = std::tan(5 * kDeg);
  auto steps = straight(2, 0.2);
  followTerrain(
      steps, 0, foot(0, 0.09), foot(0, -0.09), lag::Side::kLeft,
      [&](double x, double) { return x * t; }, lag::FootholdOptions{}, "f.xml");
  // first landing at x = 0.2 over a support at z = 0 (x = 0): lz = 0.2 tan 5
  EXPECT_NEAR(steps[0].params.lz, 0.2 * t, 1e-9);
  EXPECT_NEAR(steps[0].params.pitch, -5 * kDeg, 1e-9);  // lag: toe-down positive
  EXPECT_NEAR(steps[0].params.roll, 0, 1e-12);
  // the second lands at x = 0.4, 0.2 ahead of its support (the first landing, eq. 14)
  EXPECT_NEAR(steps[1].params.lz, 0.2 * t, 1e-9);
}

TEST(FollowTerrain, SoleAcrossAChangeOfSlopeRestsOnTheSurface) {
  // flat, then rising at 5 deg from x = 0.2: the landing at x = 0.2 straddles the kink
  const double t = std::tan(5 * kDeg);
  auto terrain = [&](double x, double) { return x > 0.2 ? (x - 0.2) * t : 0.0; };
  auto steps = straight(1, 0.2);
  const lag::FootholdOptions sole;
  followTerrain(steps, 0, foot(0, 0.09), foot(0, -0.09), lag::Side::kLeft, terrain, sole, "f.xml");
  const lag::StepParams& p = steps[0].params;
  EXPECT_LT(p.pitch, 0);  // toe up, less than the slope
  EXPECT_GT(p.pitch, -5 * kDeg);
  // no terrain point under the sole is above the sole's plane
  for (double u = -sole.half_length_m; u <= sole.half_length_m + 1e-12; u += 0.01) {
    const double sole_z = p.lz + std::tan(-p.pitch) * u;
    EXPECT_GE(sole_z, terrain(0.2 + u, 0) - 1e-9) << "u = " << u;
  }
}

TEST(FollowTerrain, SoleAcrossAStairEdgeIsRefusedNamingTheLine) {
  auto terrain = [](double x, double) { return x > 0.25 ? 0.06 : 0.0; };
  auto steps = straight(1, 0.25);
  try {
    followTerrain(steps, 0, foot(0, 0.09), foot(0, -0.09), lag::Side::kLeft, terrain, lag::FootholdOptions{},
                  "stairs.xml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("stairs.xml:7: step 1 lands across a terrain edge"));
    EXPECT_THAT(e.what(), ::testing::HasSubstr("60 mm apart in height at lx 0.25 m"));
    // the nearest lengths that rest: 1 cm longer its toe half stands on the stair with the
    // heel over the floor (a sole may rest on one face), 0.11 m shorter the whole sole (0.11 m
    // either side of its centre) on the floor
    EXPECT_THAT(e.what(), ::testing::HasSubstr("it would rest at lx 0.26 m (0.01 m longer) or "
                                               "lx 0.14 m (0.11 m shorter)"));
  }
}

TEST(FollowTerrain, GivenValuesOverrideTheTerrain) {
  auto steps = straight(1, 0.2);
  steps[0].lz_given = true;
  steps[0].params.lz = 0.03;
  followTerrain(
      steps, 0, foot(0, 0.09), foot(0, -0.09), lag::Side::kLeft, [](double x, double) { return x; },
      lag::FootholdOptions{}, "f.xml");
  EXPECT_DOUBLE_EQ(steps[0].params.lz, 0.03);
}

TEST(FollowTerrain, SoleAcrossTheTopOfARampLiesOnOneFace) {
  // rising at 5 deg up to x = 0.2, flat beyond: the landing at x = 0.2 has the convex edge
  // under its centre; it must lie on one face (touching along it), not balance on the edge
  const double t = std::tan(5 * kDeg);
  auto terrain = [&](double x, double) { return x < 0.2 ? x * t : 0.2 * t; };
  auto steps = straight(1, 0.2);
  const lag::FootholdOptions sole;
  followTerrain(steps, 0, foot(0, 0.09), foot(0, -0.09), lag::Side::kLeft, terrain, sole, "f.xml");
  const lag::StepParams& p = steps[0].params;
  int touching = 0;
  for (double u = -sole.half_length_m; u <= sole.half_length_m + 1e-12; u += sole.half_length_m / 2) {
    const double sole_z = p.lz + std::tan(-p.pitch) * u;
    EXPECT_GE(sole_z, terrain(0.2 + u, 0) - 1e-9) << "u = " << u;
    if (sole_z - terrain(0.2 + u, 0) < 1e-6) ++touching;
  }
  EXPECT_GE(touching, 3) << "lies along a face, pitch " << p.pitch;
}

// [m] where one 0.2 m step lands (lx, from a support at x = 0) once terrain following has
// fitted it to ground that kinks from flat to angle_deg up at x = 0.16, exactly under the
// planned landing's ZMP point (a sole whose ZMP point is 4 cm behind its centre)
double landingOverAKink(double angle_deg, bool keep_zmp_from_edges, double edge_clearance) {
  const double t = std::tan(angle_deg * kDeg);
  auto terrain = [&](double x, double) { return x > 0.16 ? (x - 0.16) * t : 0.0; };
  lag::FootholdOptions sole;
  sole.support_point_x_m = -0.04;
  sole.keep_zmp_from_edges = keep_zmp_from_edges;
  sole.edge_clearance_m = edge_clearance;
  auto steps = straight(1, 0.2);
  followTerrain(steps, 0, foot(0, 0.09), foot(0, -0.09), lag::Side::kLeft, terrain, sole, "f.xml");
  return steps[0].params.lx;
}

TEST(FollowTerrain, LandingIsMovedSoItsZmpPointKeepsClearOfAChangeOfSlope) {
  const double lx = landingOverAKink(5, true, 0.03);
  EXPECT_GE(std::abs(lx - 0.04 - 0.16), 0.03 - 1e-9) << "lx " << lx;
  EXPECT_LE(std::abs(lx - 0.2), 0.04 + 1e-9);
  // without the option the landing stays where the file put it
  EXPECT_DOUBLE_EQ(landingOverAKink(5, false, 0.03), 0.2);
}

TEST(FollowTerrain, AcrossTheTopOfARampTheZmpPointLiesOnTheFaceTheSoleRestsOn) {
  // up 5 deg to a flat top from x = 0.2: a landing centred at 0.23 rests on the top face
  // (heel over the slope, in the air), whose support begins at the edge; its ZMP point,
  // 4 cm behind the centre, would be 1 cm behind the edge
  const double t = std::tan(5 * kDeg);
  auto terrain = [&](double x, double) { return x < 0.2 ? x * t : 0.2 * t; };
  lag::FootholdOptions sole;
  sole.support_point_x_m = -0.04;
  sole.keep_zmp_from_edges = true;
  auto steps = straight(1, 0.23);
  followTerrain(steps, 0, foot(0, 0.09), foot(0, -0.09), lag::Side::kLeft, terrain, sole, "f.xml");
  const lag::StepParams& p = steps[0].params;
  const double zmp_x = p.lx - 0.04;
  if (std::abs(p.pitch) < 1e-3) {
    EXPECT_GE(zmp_x - 0.2, 0.03 - 0.01) << "on the top face, lx " << p.lx;  // 1 cm scan
  } else {
    EXPECT_GE(0.2 - zmp_x, 0.03 - 0.01) << "on the slope, lx " << p.lx;
  }
  EXPECT_LE(std::abs(p.lx - 0.23), 0.06 + 1e-9);
  EXPECT_NE(p.lx, 0.23);  // it had to move
}

TEST(FollowTerrain, EdgeClearanceIsTheWalks) {
  // over a 10° kink a wider clearance moves the landing's ZMP point further from it
  for (const double clearance : {0.03, 0.05}) {
    const double lx = landingOverAKink(10, true, clearance);
    EXPECT_GE(std::abs(lx - 0.04 - 0.16), clearance - 1e-9)
        << "clearance " << clearance << ", lx " << lx;
  }
}

TEST(FollowTerrain, RiserClearanceKeepsTheToeShortOfARiser) {
  // a 6 cm stair rising at x = 0.35: a landing centred at 0.23 has its toe (0.34) 1 cm short
  // of the riser; with a 3 cm riser clearance it moves back until the toe is 3 cm short,
  // without it stays
  auto terrain = [](double x, double) { return x >= 0.35 ? 0.06 : 0.0; };
  lag::FootholdOptions sole;
  sole.keep_zmp_from_edges = true;
  auto kept = straight(1, 0.23);
  followTerrain(kept, 0, foot(0, 0.09), foot(0, -0.09), lag::Side::kLeft, terrain, sole, "f.xml");
  EXPECT_DOUBLE_EQ(kept[0].params.lx, 0.23);

  sole.riser_clearance_m = 0.03;
  auto moved = straight(1, 0.23);
  followTerrain(moved, 0, foot(0, 0.09), foot(0, -0.09), lag::Side::kLeft, terrain, sole, "f.xml");
  const double toe = moved[0].params.lx + sole.half_length_m;
  EXPECT_LE(toe, 0.35 - 0.03 + 1e-9) << "lx " << moved[0].params.lx;
  EXPECT_GE(toe, 0.35 - 0.03 - 0.01 - 1e-9);   // the smallest 1 cm move that clears it
  EXPECT_NEAR(moved[0].params.lz, 0.0, 1e-9);  // still on the lower tread
}

}  // namespace
}  // namespace rh1
