// The plan's support is the part of each standing sole that bears: closed-form margins of a
// ZMP over a sole on level ground, over one whose heel overhangs the top edge of a slope, and
// over one raising its heel, on level ground and with its toe over the top edge of a slope; and
// where the other sole's centre of pressure must be while one bears on its toe.
#include <gtest/gtest.h>

#include <cmath>

#include "app/plan/planned_support.hpp"
#include "lag/math/angles.hpp"

namespace rh1 {
namespace {

// the Rh-1's sole: 0.22 m x 0.13 m, centred on the sole frame
lag::SoleRectangle rh1Sole() {
  lag::SoleRectangle s;
  s.half_length_m = 0.11;
  s.half_width_m = 0.065;
  return s;
}

// single support on the left foot, standing still at (x, 0) on level ground
lag::GaitSample leftStandsAt(double x, double pitch = 0.0) {
  lag::GaitSample s;
  s.support = lag::SupportPhase::kLeft;
  s.left.pose.p_W = Eigen::Vector3d(x, 0, 0);
  s.left.pose.rpy = Eigen::Vector3d(0, pitch, 0);
  return s;
}

// level ground on a plateau from x = 0 on; behind it a 10° slope falls away (a ramp's top)
const lag::GroundHeight kRampTop = [](double x, double) {
  return x < 0 ? x * std::tan(lag::degToRad(10)) : 0.0;
};
const lag::GroundHeight kLevel = [](double, double) { return 0.0; };

TEST(PlannedSupport, OnLevelGroundTheWholeSoleBears) {
  const lag::FootholdOptions ground;
  PlannedSupport support(kLevel, ground, rh1Sole());
  // 2 cm ahead of the heel edge at -0.07: the heel edge is the nearest
  EXPECT_NEAR(support.margin(leftStandsAt(0.04), {-0.05, 0.0}), 0.02, 1e-12);
  EXPECT_NEAR(support.bearingPart(0).first, -0.11, 1e-12);
}

TEST(PlannedSupport, AHeelOverTheTopEdgeOfASlopeBearsNothing) {
  const lag::FootholdOptions ground;
  PlannedSupport support(kRampTop, ground, rh1Sole());
  // the sole centre 4 cm past the edge: its heel, back to x = -0.07, hangs over the slope
  const lag::GaitSample sample = leftStandsAt(0.04);
  // 2 cm ahead of the edge: inside what bears, by 2 cm (the edge found on a 1 cm grid)
  EXPECT_NEAR(support.margin(sample, {0.02, 0.0}), 0.02, 0.0101);
  // over the overhanging heel: outside, although it is under the sole
  EXPECT_LT(support.margin(sample, {-0.03, 0.0}), -0.02);
  EXPECT_NEAR(support.bearingPart(0).first, -0.04, 0.0101);
}

TEST(PlannedSupport, AFootRaisingItsHeelBearsOnlyAlongTheFrontOfWhatBore) {
  const lag::FootholdOptions ground;
  PlannedSupport support(kLevel, ground, rh1Sole());
  support.margin(leftStandsAt(0.0), {0.0, 0.0});  // stands still, flat
  lag::GaitSample rising = leftStandsAt(0.0, lag::degToRad(3));
  rising.left.rpy_rate = Eigen::Vector3d(0, 1.0, 0);  // turning toe-down: no longer still
  // the support is the toe line at x = 0.11: a ZMP on it has no margin (to the hull's
  // micrometre grid), one behind it is out
  EXPECT_NEAR(support.margin(rising, {0.11 * std::cos(lag::degToRad(3)), 0.0}), 0.0, 1e-6);
  EXPECT_LT(support.margin(rising, {0.05, 0.0}), -0.05);
}

// a ramp rising at 10° to x = 0 and level beyond it: a sole standing on the ramp with its
// centre 3 cm short of the top has its toe over the level plateau, lower than the ramp's plane
const double kRise = std::tan(lag::degToRad(10));
const lag::GroundHeight kRampUpToPlateau = [](double x, double) {
  return x < 0 ? x * kRise : 0.0;
};

// the left foot standing on that ramp (pitched toe-up by 10°, lag's pitch −10°), turned
// toe-down from there by `turned`
lag::GaitSample leftOnRampTop(double turned) {
  lag::GaitSample s = leftStandsAt(-0.03, -lag::degToRad(10) + turned);
  s.left.pose.p_W.z() = -0.03 * kRise;
  if (turned != 0.0) s.left.rpy_rate = Eigen::Vector3d(0, 1.0, 0);
  return s;
}

TEST(PlannedSupport, AHeelRisingOffAnEdgeUnderTheSoleBearsOnlyUntilItClearsTheContactsGive) {
  const lag::FootholdOptions ground;
  PlannedSupport support(kRampUpToPlateau, ground, rh1Sole());
  support.margin(leftOnRampTop(0.0), {-0.05, 0.0});  // stands still on the ramp
  // what bears: from the heel (x = -0.14) to the top edge (x = 0, on the 1 cm grid)
  EXPECT_NEAR(support.bearingPart(0).second, 0.03, 0.0101);
  const Eigen::Vector2d behind_edge(-0.05, 0.0);
  // standing, and turned by 0.1° (the heel 0.2 mm up, within the contact's 0.5 mm): the heel
  // still bears and a ZMP 5 cm behind the edge is inside
  EXPECT_GT(support.margin(leftOnRampTop(0.0), behind_edge), 0.04);
  EXPECT_GT(support.margin(leftOnRampTop(lag::degToRad(0.1)), behind_edge), 0.04);
  // turned by 0.3° (0.7 mm): only the edge bears, and that ZMP is outside by the 5 cm
  EXPECT_LT(support.margin(leftOnRampTop(lag::degToRad(0.3)), behind_edge), -0.035);
}

TEST(PlannedSupport, OnLevelGroundAHeelTurnedLessThanADegreeStillBears) {
  const lag::FootholdOptions ground;
  PlannedSupport support(kLevel, ground, rh1Sole());
  support.margin(leftStandsAt(0.0), {0.0, 0.0});
  lag::GaitSample rising = leftStandsAt(0.0, lag::degToRad(0.5));
  rising.left.rpy_rate = Eigen::Vector3d(0, 1.0, 0);
  // the toe patch's compliance keeps the heel loaded: the ZMP at the sole centre keeps the
  // half-width to the sides
  EXPECT_NEAR(support.margin(rising, {0.0, 0.0}), 0.065, 1e-3);
}

// both feet down on level ground, still: the left at (0, 0.09), the right 0.2 m ahead at
// (0.2, -0.09), the plan's split `right_share`; the left heel turned toe-down by `turned`
lag::GaitSample bothStand(double right_share, double turned = 0.0) {
  lag::GaitSample s;
  s.support = lag::SupportPhase::kDouble;
  s.right_share = right_share;
  s.left.pose.p_W = Eigen::Vector3d(0, 0.09, 0);
  s.left.pose.rpy = Eigen::Vector3d(0, turned, 0);
  if (turned != 0.0) s.left.rpy_rate = Eigen::Vector3d(0, 1.0, 0);
  s.right.pose.p_W = Eigen::Vector3d(0.2, -0.09, 0);
  return s;
}

TEST(PlannedSupport, WhileOneSoleBearsOnItsToeTheOtherMustMakeTheRestOfTheZmp) {
  const lag::FootholdOptions ground;
  PlannedSupport support(kLevel, ground, rh1Sole());
  support.margin(bothStand(0.5), {0.1, 0.0});  // both stand still, flat
  // no heel up: nothing to say
  EXPECT_TRUE(std::isinf(support.toeBearingMargin(bothStand(0.6), {0.15, -0.02})));
  // the left heel 3° up: 0.4 of the load on its toe line at x = 0.11·cos 3°, so 0.6 on the
  // right sole must be at x = (0.15 − 0.4·0.11·cos 3°) / 0.6 = 0.1768, 8.7 cm ahead of its heel
  const double toe_x = 0.11 * std::cos(lag::degToRad(3));
  const lag::GaitSample rising = bothStand(0.6, lag::degToRad(3));
  support.margin(rising, {0.15, -0.02});
  EXPECT_NEAR(support.toeBearingMargin(rising, {0.15, -0.02}),
              (0.15 - 0.4 * toe_x) / 0.6 - 0.09, 1e-9);
  // 0.8 on the toe with the ZMP at x = 0.10: the right sole would have to bear 2.9 cm behind
  // its heel, the split and the ZMP cannot both hold
  const lag::GaitSample early = bothStand(0.2, lag::degToRad(3));
  support.margin(early, {0.10, 0.0});
  EXPECT_NEAR(support.toeBearingMargin(early, {0.10, 0.0}), (0.10 - 0.8 * toe_x) / 0.2 - 0.09,
              1e-9);
  EXPECT_LT(support.toeBearingMargin(early, {0.10, 0.0}), -0.029);
  // the same heel lowering (after a landing on the toe): not counted
  lag::GaitSample lowering = early;
  lowering.left.rpy_rate = Eigen::Vector3d(0, -1.0, 0);
  EXPECT_TRUE(std::isinf(support.toeBearingMargin(lowering, {0.10, 0.0})));
}

}  // namespace
}  // namespace rh1
