#include "lag/gait/swing_trajectory.hpp"

#include <stdexcept>

#include <gtest/gtest.h>

namespace lag {
namespace {

constexpr double kTol = 1e-9;

FootPose pose(double x, double y, double z, double roll, double pitch, double yaw) {
  FootPose p;
  p.p_W = {x, y, z};
  p.rpy = {roll, pitch, yaw};
  return p;
}

class SwingTrajectoryTest : public ::testing::Test {
 protected:
  const double T = 0.6;  // [s]
  const double h = 0.04;
  const FootPose start = pose(0.0, 0.09, 0.0, 0.0, 0.0, 0.1);
  const FootPose goal = pose(0.3, 0.11, 0.06, 0.02, -0.05, 0.3);
  const SwingTrajectory swing{start, goal, T, h};
};

TEST_F(SwingTrajectoryTest, LiftsAndLandsAtRest) {
  const FootState lift = swing.evaluate(0.0);
  const FootState land = swing.evaluate(T);
  EXPECT_TRUE(lift.pose.p_W.isApprox(start.p_W, kTol));
  EXPECT_TRUE(lift.pose.rpy.isApprox(start.rpy, kTol));
  EXPECT_LT((land.pose.p_W - goal.p_W).norm(), kTol);
  EXPECT_LT((land.pose.rpy - goal.rpy).norm(), kTol);
  for (int i = 0; i < 6; ++i) {
    for (double t : {0.0, T}) {
      const QuinticState s = swing.axis(i).evaluate(t);
      EXPECT_NEAR(s.vel, 0.0, kTol) << "axis " << i << " t " << t;
      EXPECT_NEAR(s.acc, 0.0, kTol) << "axis " << i << " t " << t;
    }
  }
  EXPECT_LT(land.v_W.norm(), kTol);
  EXPECT_LT(land.rpy_rate.norm(), kTol);
}

TEST_F(SwingTrajectoryTest, EveryAxisIsC2AtHalfTime) {
  for (int i = 0; i < 6; ++i) {
    const QuinticState climb = swing.axis(i).zone(1).evaluate(T / 2);
    const QuinticState land = swing.axis(i).zone(2).evaluate(0.0);
    EXPECT_NEAR(climb.pos, land.pos, kTol) << "axis " << i;
    EXPECT_NEAR(climb.vel, land.vel, kTol) << "axis " << i;
    EXPECT_NEAR(climb.acc, land.acc, kTol) << "axis " << i;
  }
}

TEST_F(SwingTrajectoryTest, ReachesTheApexAboveTheHigherFootAtHalfTime) {
  const FootState mid = swing.evaluate(T / 2);
  EXPECT_NEAR(mid.pose.p_W.z(), 0.06 + h, kTol);
  EXPECT_NEAR(mid.v_W.z(), 0.0, kTol);
  EXPECT_NEAR(swing.apexHeight(), 0.10, kTol);
  // never above the apex, never below the lower end
  for (int k = 0; k <= 600; ++k) {
    const double z = swing.evaluate(k * T / 600).pose.p_W.z();
    EXPECT_LE(z, 0.10 + kTol);
    EXPECT_GE(z, -kTol);
  }
}

TEST_F(SwingTrajectoryTest, HorizontalMidpointIsHalfwayAtTheMinimumJerkSpeed) {
  const FootState mid = swing.evaluate(T / 2);
  EXPECT_NEAR(mid.pose.p_W.x(), 0.15, kTol);
  EXPECT_NEAR(mid.pose.p_W.y(), 0.10, kTol);
  EXPECT_NEAR(mid.v_W.x(), 15.0 / 8.0 * 0.3 / T, kTol);
  EXPECT_NEAR(mid.pose.rpy.z(), 0.2, kTol);
}

TEST_F(SwingTrajectoryTest, VelocityIsTheDerivativeOfPosition) {
  const double dt = 1e-6;
  for (double t : {0.1, 0.29, 0.31, 0.5}) {
    const FootState a = swing.evaluate(t - dt), b = swing.evaluate(t + dt);
    const Eigen::Vector3d fd = (b.pose.p_W - a.pose.p_W) / (2 * dt);
    EXPECT_LT((swing.evaluate(t).v_W - fd).norm(), 1e-6);
  }
}

TEST(SwingYawTest, GoesTheShortWayRound) {
  // from +172° to −172° is +16° across ±180°, not −344°
  const double a = 3.0, b = -3.0;
  const SwingTrajectory swing(pose(0, 0, 0, 0, 0, a), pose(0.1, 0, 0, 0, 0, b), 0.6, 0.03);
  const double short_way = 2 * kPi - 6.0;
  EXPECT_NEAR(swing.evaluate(0.6).pose.rpy.z(), a + short_way, kTol);
  EXPECT_NEAR(wrapAngle(swing.evaluate(0.6).pose.rpy.z() - b), 0.0, kTol);
  double previous = a;
  for (int k = 1; k <= 60; ++k) {
    const double yaw = swing.evaluate(k * 0.01).pose.rpy.z();
    EXPECT_GE(yaw, previous - kTol);
    previous = yaw;
  }
}

TEST(WrapAngleTest, MapsToHalfOpenInterval) {
  EXPECT_NEAR(wrapAngle(kPi), kPi, 1e-15);
  EXPECT_NEAR(wrapAngle(-kPi), kPi, 1e-15);
  EXPECT_NEAR(wrapAngle(3 * kPi / 2), -kPi / 2, 1e-12);
  EXPECT_NEAR(wrapAngle(-7.0), -7.0 + 2 * kPi, 1e-12);
}

// Between levels the foot first rises (a step up) or last comes down (a step down) alone for
// the asked share of the swing, so a toe lifting near a riser clears its nosing first.
TEST(SwingTrajectoryBetweenLevels, StepUpRisesBeforeItMovesAndStepDownMovesBeforeItDrops) {
  const double T = 1.0, f = 0.2;
  const FootPose low = pose(0.0, 0.09, 0.0, 0.0, 0.0, 0.0);
  const FootPose high = pose(0.3, 0.07, 0.1, 0.0, 0.0, 0.2);
  const SwingTrajectory up(low, high, T, 0.03, f);
  EXPECT_NEAR(up.moveBegin(), f * T, kTol);
  EXPECT_NEAR(up.moveEnd(), T, kTol);
  for (double t = 0.0; t <= f * T + 1e-12; t += 0.01) {
    const FootState s = up.evaluate(t);
    EXPECT_NEAR(s.pose.p_W.x(), 0.0, kTol) << t;
    EXPECT_NEAR(s.pose.p_W.y(), 0.09, kTol) << t;
    EXPECT_NEAR(s.pose.yaw(), 0.0, kTol) << t;
    EXPECT_NEAR(s.v_W.x(), 0.0, kTol) << t;
  }
  EXPECT_GT(up.evaluate(f * T).pose.p_W.z(), 0.03);  // well up before it moves
  // then the same minimum-jerk glide, in the time left: halfway at its middle
  EXPECT_NEAR(up.evaluate(f * T + 0.5 * (1 - f) * T).pose.p_W.x(), 0.15, kTol);
  EXPECT_NEAR(up.evaluate(f * T + 0.5 * (1 - f) * T).v_W.x(), 15.0 / 8.0 * 0.3 / ((1 - f) * T),
              1e-9);
  EXPECT_TRUE(up.evaluate(T).pose.p_W.isApprox(high.p_W, kTol));
  // the vertical axis is the all-axes swing's
  const SwingTrajectory plain(low, high, T, 0.03);
  for (double t = 0.0; t <= T; t += 0.05)
    EXPECT_NEAR(up.evaluate(t).pose.p_W.z(), plain.evaluate(t).pose.p_W.z(), kTol) << t;

  const SwingTrajectory down(high, low, T, 0.03, f);
  EXPECT_NEAR(down.moveBegin(), 0.0, kTol);
  EXPECT_NEAR(down.moveEnd(), (1 - f) * T, kTol);
  for (double t = (1 - f) * T; t <= T + 1e-12; t += 0.01) {
    EXPECT_NEAR(down.evaluate(t).pose.p_W.x(), 0.0, kTol) << t;
    EXPECT_NEAR(down.evaluate(t).v_W.x(), 0.0, kTol) << t;
  }
  // on one level nothing changes
  const FootPose ahead = pose(0.3, 0.09, 0.005, 0.0, 0.0, 0.0);
  const SwingTrajectory level(low, ahead, T, 0.03, f);
  const SwingTrajectory level_plain(low, ahead, T, 0.03);
  EXPECT_EQ(level.moveBegin(), 0.0);
  for (double t = 0.0; t <= T; t += 0.05)
    EXPECT_TRUE(level.evaluate(t).pose.p_W.isApprox(level_plain.evaluate(t).pose.p_W, kTol));
  EXPECT_THROW(SwingTrajectory(low, high, T, 0.03, 0.5), std::invalid_argument);
  EXPECT_THROW(SwingTrajectory(low, high, T, 0.03, -0.1), std::invalid_argument);
}

}  // namespace
}  // namespace lag
