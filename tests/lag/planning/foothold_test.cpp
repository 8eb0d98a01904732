// Where a sole comes to rest: closed-form planes on slopes, the unevenness that marks a sole
// across a stair edge (and the overhang over a nosing that still rests), and the shift that
// keeps the ZMP point off a change of slope.
#include <gtest/gtest.h>

#include <cmath>

#include "lag/planning/foothold.hpp"
#include "lag/math/angles.hpp"

namespace lag {
namespace {

FootPose standingAt(double x, double y) {
  FootPose p;
  p.p_W = Eigen::Vector3d(x, y, 0);
  return p;
}

StepParams forward(double lx) {
  StepParams s;
  s.lx = lx;
  s.ly = 0.18;
  return s;
}

TEST(Foothold, APlaneGroundGivesItsOwnHeightAndSlopes) {
  // z = 0.05 + x tan 4° + y tan 2°: the resting plane is the ground itself
  const double tx = std::tan(degToRad(4)), ty = std::tan(degToRad(2));
  const GroundHeight ground = [&](double x, double y) { return 0.05 + x * tx + y * ty; };
  const Foothold f = fitFoothold(standingAt(0, -0.09), forward(0.2), Side::kLeft, ground, {});
  EXPECT_TRUE(f.even());
  EXPECT_EQ(f.lx_shift_m, 0.0);
  // the left landing: 0.2 ahead and 0.18 to the left of the right support at y = -0.09
  EXPECT_NEAR(f.plane.height_m, 0.05 + 0.2 * tx + 0.09 * ty, 1e-12);
  EXPECT_NEAR(f.plane.rise_fwd, tx, 1e-12);
  EXPECT_NEAR(f.plane.rise_left, ty, 1e-12);
  EXPECT_NEAR(f.plane.unevenness_m, 0.0, 1e-12);
  EXPECT_FALSE(f.plane.one_face);
}

TEST(Foothold, ASoleAcrossAStepEdgeIsUneven) {
  // a 5 cm step at x = 0.2, under the middle of the landing sole
  const GroundHeight ground = [](double x, double) { return x > 0.2 ? 0.05 : 0.0; };
  const Foothold f = fitFoothold(standingAt(0, -0.09), forward(0.2), Side::kLeft, ground, {});
  EXPECT_FALSE(f.even());
  EXPECT_GT(f.plane.unevenness_m, kMaxFootholdUnevenness_m);
  // resting on the step's top (the highest ground), not hanging below it
  EXPECT_NEAR(f.plane.height_m, 0.05, 1e-12);
}

TEST(Foothold, TheShiftKeepsTheZmpPointClearOfAChangeOfSlope) {
  // flat, then rising at 5° from x = 0.2: a landing centred on the kink has its ZMP point on it
  const double t = std::tan(degToRad(5));
  const GroundHeight ground = [&](double x, double) { return x > 0.2 ? (x - 0.2) * t : 0.0; };
  FootholdOptions options;
  options.keep_zmp_from_edges = true;
  options.edge_clearance_m = 0.03;
  const Foothold f = fitFoothold(standingAt(0, -0.09), forward(0.2), Side::kLeft, ground, options);
  EXPECT_GE(std::abs(f.lx_shift_m), 0.03 - 1e-12);
  EXPECT_LE(std::abs(f.lx_shift_m), 0.06 + 1e-12);
  options.keep_zmp_from_edges = false;
  EXPECT_EQ(fitFoothold(standingAt(0, -0.09), forward(0.2), Side::kLeft, ground, options).lx_shift_m,
            0.0);
}

}  // namespace
}  // namespace lag

namespace lag {
namespace {

// The ground under a sole placed anywhere (a landing moved to catch a push): a plane's own
// height and slopes, a ZMP point's distance to a change of slope, a riser ahead of the toe or
// behind the heel.
TEST(Foothold, GroundUnderASoleGivesThePlaneTheClearanceAndARiserAhead) {
  const double t = std::tan(degToRad(5));
  const GroundHeight ramp = [&](double x, double) { return 0.02 + x * t; };
  FootholdOptions options;
  const SoleGround on_ramp = groundUnderSole({0.5, 0.1}, 0.0, ramp, options);
  EXPECT_NEAR(on_ramp.plane.height_m, 0.02 + 0.5 * t, 1e-12);
  EXPECT_NEAR(on_ramp.plane.rise_fwd, t, 1e-12);
  EXPECT_GT(on_ramp.support_clearance_m, 1.0);  // no change of slope anywhere under it
  EXPECT_FALSE(on_ramp.riser_ahead);            // not asked for

  // flat, then 5° up from x = 0.2: a ZMP point 1 cm before the kink is 1 cm from it
  const GroundHeight kink = [&](double x, double) { return x > 0.2 ? (x - 0.2) * t : 0.0; };
  options.support_point_x_m = -0.03;
  const SoleGround near_kink = groundUnderSole({0.22, 0.0}, 0.0, kink, options);
  EXPECT_NEAR(near_kink.support_clearance_m, 0.01, 0.006);  // the edges are found on a grid

  // a 5 cm riser 2 cm ahead of the toe (sole half length 0.11)
  options.riser_clearance_m = 0.025;
  const GroundHeight riser = [](double x, double) { return x > 0.13 ? 0.05 : 0.0; };
  EXPECT_TRUE(groundUnderSole({0.0, 0.0}, 0.0, riser, options).riser_ahead);
  EXPECT_FALSE(groundUnderSole({-0.05, 0.0}, 0.0, riser, options).riser_ahead);
  // behind the heel: 5 mm from it is too near, 2.5 cm clear
  const GroundHeight riser_behind = [](double x, double) { return x < -0.115 ? 0.05 : 0.0; };
  EXPECT_TRUE(groundUnderSole({0.0, 0.0}, 0.0, riser_behind, options).riser_behind);
  EXPECT_FALSE(groundUnderSole({0.0, 0.0}, 0.0, riser_behind, options).riser_ahead);
  EXPECT_FALSE(groundUnderSole({0.02, 0.0}, 0.0, riser_behind, options).riser_behind);
}

TEST(Foothold, OnOneFaceOfAConvexEdgeOnlyThePartOnThatFaceBears) {
  FootholdOptions options;  // a 0.22 m sole
  // level ground on a box, its edge at x = 0; beyond it a 10° slope falls away
  const double t = std::tan(degToRad(10));
  const GroundHeight top = [&](double x, double) { return x < 0 ? x * t : 0.0; };
  // sole centre 4 cm past the edge: its heel overhangs the slope by 7 cm
  const SoleGround heel_over = groundUnderSole({0.04, 0.0}, 0.0, top, options);
  EXPECT_TRUE(heel_over.plane.one_face);
  EXPECT_NEAR(heel_over.bearing_from_m, -0.04, 0.0101);  // found on a 1 cm grid
  EXPECT_NEAR(heel_over.bearing_to_m, 0.11, 1e-12);
  // facing the other way, the toe overhangs
  const SoleGround toe_over = groundUnderSole({0.04, 0.0}, kPi, top, options);
  EXPECT_NEAR(toe_over.bearing_from_m, -0.11, 1e-12);
  EXPECT_NEAR(toe_over.bearing_to_m, 0.04, 0.0101);
  // wholly on the level top the whole sole bears
  const SoleGround on_top = groundUnderSole({0.2, 0.0}, 0.0, top, options);
  EXPECT_NEAR(on_top.bearing_from_m, -0.11, 1e-12);
  EXPECT_NEAR(on_top.bearing_to_m, 0.11, 1e-12);
}

TEST(Foothold, AToeOverAStairNosingRestsOnTheTreadAndBearsUpToTheNosing) {
  // a 5 cm step down at x = 0.3; a left landing 0.22 ahead of a support at x = 0 lands its
  // sole centre at 0.22, its toe 3 cm past the nosing
  const GroundHeight stair = [](double x, double) { return x < 0.3 ? 0.0 : -0.05; };
  const Foothold f = fitFoothold(standingAt(0, -0.09), forward(0.22), Side::kLeft, stair, {});
  EXPECT_FALSE(f.even());  // the whole sole is not on one plane ...
  EXPECT_GT(f.plane.unevenness_m, 0.04);
  EXPECT_TRUE(f.rests());  // ... but the part on the tread is flat, the toe over lower ground
  EXPECT_NEAR(f.plane.bearing_unevenness_m, 0.0, 1e-12);
  EXPECT_TRUE(f.plane.one_face);
  EXPECT_NEAR(f.plane.height_m, 0.0, 1e-12);
  EXPECT_NEAR(f.plane.rise_fwd, 0.0, 1e-12);
  const SoleGround g = groundUnderSole({0.22, 0.09}, 0.0, stair, {});
  EXPECT_NEAR(g.bearing_from_m, -0.11, 1e-12);
  EXPECT_NEAR(g.bearing_to_m, 0.08, 0.0101);  // the nosing, on the 1 cm grid
  // the sole's centre past the nosing: its heel half would hang over the tread below while
  // its toe half bears, the plane fitted to the toe half is lifted by the tread behind
  const Foothold past = fitFoothold(standingAt(0, -0.09), forward(0.33), Side::kLeft, stair, {});
  EXPECT_FALSE(past.rests());
}

TEST(Foothold, TheShiftPrefersAWholeSoleThatBearsToAnOverhang) {
  // the same nosing, with room behind it: a landing whose toe would overhang by 3 cm moves
  // back until the whole sole is on the tread, toe included
  const GroundHeight stair = [](double x, double) { return x < 0.3 ? 0.0 : -0.05; };
  FootholdOptions options;
  options.keep_zmp_from_edges = true;
  const Foothold f =
      fitFoothold(standingAt(0, -0.09), forward(0.22), Side::kLeft, stair, options);
  EXPECT_TRUE(f.even());
  EXPECT_LE(f.lx_shift_m, -0.03 + 1e-12);
  // on a 0.20 m tread (nosings at x = 0.125 and 0.325) no shift puts the whole sole on one
  // plane. A landing centred at 0.33, past the nosing, rests nowhere; 4 cm back, the first
  // shift whose ZMP point (the sole centre) is 3 cm inside the part on the tread, it rests on
  // the tread with its toe 2.5 cm over the nosing
  const GroundHeight short_tread = [](double x, double) {
    return x < 0.125 ? 0.0 : (x < 0.325 ? -0.05 : -0.10);
  };
  const Foothold on_short =
      fitFoothold(standingAt(0, -0.09), forward(0.33), Side::kLeft, short_tread, options);
  EXPECT_NEAR(on_short.lx_shift_m, -0.04, 1e-12);
  EXPECT_FALSE(on_short.even());
  EXPECT_TRUE(on_short.rests());
  EXPECT_NEAR(on_short.plane.height_m, -0.05, 1e-12);
}

// A 0.10 m step onto a 4 cm platform whose edge falls under the middle of the sole: within
// 6 cm either way the sole straddles the edge, or its toe comes short of the riser by less than
// asked. It moves ahead, onto the platform, by as little as puts its ZMP point the edge
// clearance inside. Where nothing ahead rests either (treads shorter than the sole), the
// nearest best of the 6 cm stands.
TEST(Foothold, AStepOntoAPlatformNoNearShiftClearsMovesAheadOntoIt) {
  const GroundHeight platform = [](double x, double) { return x >= 1.0 ? 0.04 : 0.0; };
  FootholdOptions options;
  options.keep_zmp_from_edges = true;
  options.edge_clearance_m = 0.03;
  options.support_point_x_m = -0.075;
  options.riser_clearance_m = 0.025;
  const Foothold f =
      fitFoothold(standingAt(0.845, -0.09), forward(0.10), Side::kLeft, platform, options);
  EXPECT_GT(f.lx_shift_m, 0.06);
  EXPECT_LE(f.lx_shift_m, kMaxForwardShift_m + 1e-12);
  EXPECT_TRUE(f.even());
  EXPECT_NEAR(f.plane.height_m, 0.04, 1e-12);
  const double zmp_point = 0.945 + f.lx_shift_m + options.support_point_x_m;
  EXPECT_GE(zmp_point, 1.0 + options.edge_clearance_m - 1e-9);
  EXPECT_LT(zmp_point, 1.0 + options.edge_clearance_m + 0.01 + 1e-9);  // the least such shift

  const GroundHeight short_treads = [](double x, double) {
    return x < 1.0 ? 0.0 : 0.04 * (1 + std::floor((x - 1.0) / 0.12));
  };
  const Foothold g =
      fitFoothold(standingAt(0.845, -0.09), forward(0.10), Side::kLeft, short_treads, options);
  EXPECT_LE(std::abs(g.lx_shift_m), 0.06 + 1e-12);
}

// Stepping down facing forward off a 2 cm board that ends at x = 1: the landing's heel
// planned 5 mm past the riser behind it (off the board the walk fell, the heel come down a few
// millimetres back, against the riser). Asked to keep risers clear, the landing moves ahead by
// the least that leaves the heel 1 cm of room; not asked, or below a riser of 1 cm or less, it
// stays.
TEST(Foothold, ALandingBelowARiserKeepsItsHeelClearOfIt) {
  const GroundHeight board = [](double x, double) { return x <= 1.0 ? 0.02 : 0.0; };
  FootholdOptions options;
  options.keep_zmp_from_edges = true;
  options.support_point_x_m = -0.02;
  // heel 1.005: the centre 0.90 + 0.215, less the sole's 0.11
  const Foothold unasked =
      fitFoothold(standingAt(0.90, -0.09), forward(0.215), Side::kLeft, board, options);
  EXPECT_NEAR(unasked.lx_shift_m, 0.0, 1e-12);
  EXPECT_NEAR(unasked.plane.height_m, 0.0, 1e-12);

  options.riser_clearance_m = 0.025;
  const Foothold f =
      fitFoothold(standingAt(0.90, -0.09), forward(0.215), Side::kLeft, board, options);
  EXPECT_NEAR(f.lx_shift_m, 0.01, 1e-12);
  EXPECT_TRUE(f.even());
  EXPECT_NEAR(f.plane.height_m, 0.0, 1e-12);

  const GroundHeight low_board = [](double x, double) { return x <= 1.0 ? 0.008 : 0.0; };
  EXPECT_NEAR(
      fitFoothold(standingAt(0.90, -0.09), forward(0.215), Side::kLeft, low_board, options)
          .lx_shift_m,
      0.0, 1e-12);
}

// Backwards down 8 cm stairs of 0.30 m treads in 0.10 m steps, facing away from them: from the
// top tread's end (the edge at x = -0.3) a landing 0.10 m back straddles the edge, and nothing
// within 6 cm either way keeps its ZMP point inside a support. It moves on the way the step
// goes, back onto the tread below; moved +x instead, it came back onto the top tread beside
// the other foot, and the walk marked time there.
TEST(Foothold, AStepBackwardsThatNoNearShiftClearsMovesOnBackwards) {
  const GroundHeight stairs = [](double x, double) { return x >= -0.3 ? 0.32 : 0.24; };
  FootholdOptions options;
  options.keep_zmp_from_edges = true;
  options.edge_clearance_m = 0.03;
  options.support_point_x_m = -0.07;  // between levels the rules' point, behind the ankle
  options.riser_clearance_m = 0.025;
  const Foothold f =
      fitFoothold(standingAt(-0.195, -0.09), forward(-0.10), Side::kLeft, stairs, options);
  EXPECT_LT(f.lx_shift_m, -0.06);
  EXPECT_GE(f.lx_shift_m, -kMaxForwardShift_m - 1e-12);
  EXPECT_NEAR(f.plane.height_m, 0.24, 1e-12);
  EXPECT_TRUE(f.rests());
}

// A 2 cm bar, 4 cm deep, across the path under a sole, between the points of the 5 x 3 grid
// the resting plane is fitted on (a sole centred at 0.875: grid rows at 0.765, 0.82, 0.875,
// 0.93 and 0.985): the sole would stand on the bar, so it does not rest flat on the floor.
// Without the bar it does.
TEST(Foothold, ABarNarrowerThanTheGridUnderTheSoleIsSeen) {
  const GroundHeight bar = [](double x, double) { return x >= 0.88 && x <= 0.92 ? 0.02 : 0.0; };
  const GroundHeight floor = [](double, double) { return 0.0; };
  FootholdOptions options;
  const SoleGround on_bar = groundUnderSole({0.875, 0.09}, 0.0, bar, options);
  EXPECT_NEAR(on_bar.plane.unevenness_m, 0.02, 1e-9);
  EXPECT_NEAR(on_bar.plane.bearing_unevenness_m, 0.02, 1e-9);
  const SoleGround on_floor = groundUnderSole({0.875, 0.09}, 0.0, floor, options);
  EXPECT_EQ(on_floor.plane.unevenness_m, 0.0);
  EXPECT_EQ(on_floor.plane.height_m, 0.0);
  // a landing there is not kept flat on the floor: moved (here ahead, past the bar) or refused
  options.keep_zmp_from_edges = true;
  options.support_point_x_m = -0.045;
  const Foothold f =
      fitFoothold(standingAt(0.755, -0.09), forward(0.12), Side::kLeft, bar, options);
  const double heel = 0.875 + f.lx_shift_m - options.half_length_m;
  EXPECT_TRUE(!f.rests() || heel > 0.92) << f.lx_shift_m;
}

}  // namespace
}  // namespace lag
