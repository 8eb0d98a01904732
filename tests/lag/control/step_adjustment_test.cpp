// The stepping strategy: when it moves a landing and by how much, and the planner's flying
// foot blending onto the moved landing with its motion continuous.
#include "lag/control/step_adjustment.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "lag/planning/gait_planner.hpp"

namespace lag {
namespace {

constexpr double kOmega = 3.61;  // [1/s] sqrt(9.81 / 0.753)

TEST(StepAdjustment, WalkingNoiseMovesNothing) {
  StepAdjustmentGains g;
  EXPECT_FALSE(landingAdjustment(g, kOmega, {0.005, -0.004}, 0.6, 0.0, {0, 0}, true));
}

TEST(StepAdjustment, APushMovesTheLandingByThePredictedErrorWithinItsLimits) {
  StepAdjustmentGains g;
  // 2 cm to the left, 0.3 s before touchdown, left foot flying: outward
  const auto shift = landingAdjustment(g, kOmega, {0.0, 0.02}, 0.3, 0.0, {0, 0}, true);
  ASSERT_TRUE(shift);
  EXPECT_NEAR(shift->y(), g.gain * 0.02 * std::exp(kOmega * 0.3), 1e-12);
  EXPECT_NEAR(shift->x(), 0.0, 1e-12);
  // the same error with the right foot flying is inward: at most 3 cm
  const auto inward = landingAdjustment(g, kOmega, {0.0, 0.05}, 0.5, 0.0, {0, 0}, false);
  ASSERT_TRUE(inward);
  EXPECT_NEAR(inward->y(), g.max_inward_m, 1e-12);
  // forward, heading 90 deg (walking along +y): the walk's x is the world's y
  const auto ahead = landingAdjustment(g, kOmega, {0.0, 0.5}, 0.5, M_PI / 2, {0, 0}, true);
  ASSERT_TRUE(ahead);
  EXPECT_NEAR(ahead->y(), g.max_forward_m, 1e-9);
}

TEST(StepAdjustment, OnlyTheRestOfAnAppliedShiftAndNothingNearTouchdown) {
  StepAdjustmentGains g;
  const Eigen::Vector2d wanted(0.0, g.gain * 0.02 * std::exp(kOmega * 0.3));
  EXPECT_FALSE(landingAdjustment(g, kOmega, {0.0, 0.02}, 0.3, 0.0, wanted, true));  // done
  const auto rest = landingAdjustment(g, kOmega, {0.0, 0.02}, 0.3, 0.0, {0.0, 0.01}, true);
  ASSERT_TRUE(rest);
  EXPECT_NEAR(rest->y(), wanted.y() - 0.01, 1e-12);
  EXPECT_FALSE(landingAdjustment(g, kOmega, {0.0, 0.05}, 0.1, 0.0, {0, 0}, true));  // too late
}

TEST(StepAdjustment, ABackwardMoveIsKeptWhenAskedAsThePredictionShrinks) {
  StepAdjustmentGains g;
  // pushed backwards, heading 90 deg (walking along +y): 8 cm back already, and the same 5 cm
  // error now 0.15 s before touchdown asks for only 0.6 * 0.05 * e^{0.54} = 5.16 cm back
  const Eigen::Vector2d applied(0.0, -0.08);
  const Eigen::Vector2d error(0.0, -0.05);
  const auto back = landingAdjustment(g, kOmega, error, 0.15, M_PI / 2, applied, true);
  ASSERT_TRUE(back);  // by default the landing comes forward again
  EXPECT_NEAR(back->y(), -g.gain * 0.05 * std::exp(kOmega * 0.15) + 0.08, 1e-12);
  EXPECT_FALSE(landingAdjustment(g, kOmega, error, 0.15, M_PI / 2, applied, true, true));
  // kept, it still moves further back, to the 10 cm limit (0.6 * 0.05 * e^{1.44} = 12.7 cm)
  const auto further = landingAdjustment(g, kOmega, error, 0.4, M_PI / 2, applied, true, true);
  ASSERT_TRUE(further);
  EXPECT_NEAR(further->y(), -g.max_forward_m + 0.08, 1e-12);
  EXPECT_NEAR(further->x(), 0.0, 1e-12);
  // a landing moved ahead is not held (only backward moves are)
  const auto ahead = landingAdjustment(g, kOmega, {0.0, 0.02}, 0.15, M_PI / 2, {0.0, 0.08}, true, true);
  ASSERT_TRUE(ahead);
  EXPECT_LT(ahead->y(), 0.0);
}

TEST(StepAdjustment, PlannerBlendsTheFlyingFootOntoTheMovedLanding) {
  GaitParams params;
  WalkRequest walk;
  walk.left0.p_W = {0, 0.09, 0};
  walk.right0.p_W = {0, -0.09, 0};
  walk.steps.assign(4, {0.1, 0.18});
  walk.steps.push_back({0.0, 0.18});
  GaitPlanner planner(params, walk);
  const std::vector<Footstep> before = planner.footsteps();
  // mid swing of step 2 (the right foot): start 0.8 + 0.8 + 0.3
  GaitSample last;
  while (planner.time() < 1.9 - 1e-9) last = planner.step();
  ASSERT_EQ(last.phase.kind, PhaseKind::kSingle);
  EXPECT_NEAR(planner.timeToLanding(), 0.3, 2e-3);
  const Eigen::Vector2d shift(0.03, -0.02);
  planner.shiftSwingLanding(Eigen::Vector3d(shift.x(), shift.y(), 0.0));
  // the landing and every later footstep moved; earlier ones did not
  const std::vector<Footstep>& after = planner.footsteps();
  EXPECT_LT((after[2].pose.p_W - before[2].pose.p_W).norm(), 1e-12);
  for (size_t i = 3; i < after.size(); ++i)
    EXPECT_LT((after[i].pose.p_W.head<2>() - before[i].pose.p_W.head<2>() - shift).norm(), 1e-9)
        << i;
  // the swing foot continues smoothly and lands on the moved spot
  double worst_jump = 0;
  GaitSample s = planner.step();
  worst_jump = std::max(worst_jump, (s.right.pose.p_W - last.right.pose.p_W).norm());
  while (s.phase.kind == PhaseKind::kSingle) {
    const GaitSample next = planner.step();
    worst_jump = std::max(worst_jump, (next.right.pose.p_W - s.right.pose.p_W).norm());
    s = next;
  }
  EXPECT_LT(worst_jump, 2e-3);  // [m] a tick; the swing moves ~1 mm a tick at mid swing
  EXPECT_LT((s.right.pose.p_W - after[3].pose.p_W).norm(), 1e-9);
  // outside single support it refuses
  EXPECT_THROW(planner.shiftSwingLanding(Eigen::Vector3d(shift.x(), shift.y(), 0.0)), std::logic_error);
}

}  // namespace
}  // namespace lag
