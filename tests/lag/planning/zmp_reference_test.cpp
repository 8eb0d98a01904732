#include "lag/planning/zmp_reference.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace lag {
namespace {

FootPose at(double x, double y) {
  FootPose p;
  p.p_W = {x, y, 0.0};
  return p;
}

class ZmpReferenceTest : public ::testing::Test {
 protected:
  static constexpr double kStep_s = 0.8, kDouble_s = 0.2, kDt_s = 0.001;
  const double d = 10.0 * kPi / 180.0;
  const std::vector<StepParams> steps = std::vector<StepParams>(6, {0.1, 0.18, 0, 0, 0, d});
  const std::vector<Footstep> feet = planFootsteps(at(0, 0.09), at(0, -0.09), Side::kLeft, steps);
  const GaitSchedule schedule{kStep_s, kDouble_s, 6};
  const ZmpReference zmp{feet, schedule, Eigen::Vector2d(0.0, 0.0)};

  // [m] the largest move of the reference between ticks, through the walk and 1 s beyond
  double largestTickJump(const ZmpReference& reference) const {
    double max_jump = 0.0;
    Eigen::Vector2d previous = reference.at(0.0);
    for (double t = kDt_s; t < schedule.endBegin() + 1.0; t += kDt_s) {
      const Eigen::Vector2d p = reference.at(t);
      max_jump = std::max(max_jump, (p - previous).norm());
      previous = p;
    }
    return max_jump;
  }
};

TEST_F(ZmpReferenceTest, SitsOnTheSupportFootInSingleSupport) {
  for (int n = 1; n <= 6; ++n) {
    const Eigen::Vector2d support = feet[n].pose.p_W.head<2>();
    for (double t = schedule.singleSupportBegin(n); t < schedule.doubleSupportBegin(n);
         t += kDt_s) {
      ASSERT_LT((zmp.at(t) - support).norm(), 1e-12) << "step " << n << " t " << t;
    }
  }
}

TEST_F(ZmpReferenceTest, IsContinuous) {
  // the largest jump between ticks: a 0.2 m move spread over 0.2 s is 1 mm per tick
  EXPECT_LT(largestTickJump(zmp), 1.1e-3);
}

TEST_F(ZmpReferenceTest, PassesTheMedianPointAtMidDoubleSupport) {
  // eq. 15 by hand for step 1: P^0 + Rz(10°)·(0.1, 0.18)/2, P^0 = (0, −0.09)
  const double t = schedule.doubleSupportBegin(1) + kDouble_s / 2;
  EXPECT_NEAR(zmp.at(t).x(), 0.033612051661, 1e-9);
  EXPECT_NEAR(zmp.at(t).y(), 0.007315106654, 1e-9);
  // and for every other step through the median point as the paper defines it
  for (int n = 2; n < 6; ++n) {
    const double heading = feet[n + 1].pose.yaw();
    const Eigen::Vector3d half(steps[n - 1].lx / 2, (n % 2 == 1 ? 1 : -1) * steps[n - 1].ly / 2, 0);
    const Eigen::Vector2d median = (feet[n].pose.p_W + rotationZ(heading) * half).head<2>();
    const double t_mid = schedule.doubleSupportBegin(n) + kDouble_s / 2;
    EXPECT_LT((zmp.at(t_mid) - median).norm(), 1e-9) << "step " << n;
    EXPECT_LT((zmp.medianPoint(n) - median).norm(), 1e-9) << "step " << n;
  }
}

TEST_F(ZmpReferenceTest, StartsUnderTheCogAndReachesTheFirstSupport) {
  EXPECT_LT(zmp.at(0.0).norm(), 1e-12);
  EXPECT_LT(zmp.at(kStep_s - kDouble_s - kDt_s).norm(), 1e-12);
  EXPECT_LT((zmp.at(kStep_s) - feet[1].pose.p_W.head<2>()).norm(), 1e-12);
}

TEST_F(ZmpReferenceTest, EndsBetweenTheFinalFeetAndStays) {
  const Eigen::Vector2d mid = 0.5 * (feet[6].pose.p_W + feet[7].pose.p_W).head<2>();
  EXPECT_LT((zmp.finalPoint() - mid).norm(), 1e-12);
  EXPECT_LT((zmp.at(schedule.endBegin()) - mid).norm(), 1e-12);
  EXPECT_LT((zmp.at(schedule.endBegin() + 100.0) - mid).norm(), 1e-12);
}

TEST(ZmpReferenceNoStepsTest, StaysWhereTheRobotStands) {
  const std::vector<Footstep> feet = planFootsteps(at(0, 0.09), at(0, -0.09), Side::kLeft, {});
  const ZmpReference zmp(feet, GaitSchedule(0.8, 0.2, 0), Eigen::Vector2d(0.01, 0.0));
  EXPECT_LT((zmp.at(3.0) - Eigen::Vector2d(0.01, 0.0)).norm(), 1e-12);
}

// Inside the start's shift and every double support the change between consecutive ticks is
// the move's rate times the tick; holds, and ticks across a move's ends, have no rate.
TEST_F(ZmpReferenceTest, RampRateIsTheChangeBetweenTicksInsideAMove) {
  int inside = 0, outside = 0;
  Phase before = schedule.at(0.0);
  for (int k = 1; k * kDt_s < schedule.endBegin() + 0.5; ++k) {
    const Phase after = schedule.at(k * kDt_s);
    const std::optional<Eigen::Vector2d> rate = zmp.rampRateBetween(before, after);
    const Eigen::Vector2d change = zmp.at(after) - zmp.at(before);
    if (rate) {
      ++inside;
      EXPECT_LT((*rate * kDt_s - change).norm(), 1e-12) << "t = " << k * kDt_s;
      EXPECT_GT(rate->norm(), 0.0);
    } else {
      ++outside;
      if (after.kind == PhaseKind::kSingle && before.kind == PhaseKind::kSingle) {
        EXPECT_EQ(change.norm(), 0.0);
      }
    }
    before = after;
  }
  // 7 moves (the start's and 6 double supports) of 200 ticks, less their ends
  EXPECT_GT(inside, 7 * 190);
  EXPECT_GT(outside, 6 * 590);
}

// Ended early (GaitParams::zmp_transfer_early): each double support's move reaches the new
// support foot `early` before the double support ends, at the same points along the way
// scaled in time, and holds there; the start's shift the same with its own early end.
TEST_F(ZmpReferenceTest, AMoveEndedEarlyReachesTheNewSupportThenAndHolds) {
  std::vector<double> early(7, 0.05);
  early[0] = 0.08;
  const ZmpReference cut(feet, schedule, Eigen::Vector2d(0.0, 0.0), early);
  for (int n = 1; n < 6; ++n) {
    const double begin = schedule.doubleSupportBegin(n), d = kDouble_s - 0.05;
    const Eigen::Vector2d from = feet[n].pose.p_W.head<2>(), to = feet[n + 1].pose.p_W.head<2>();
    // a third into the shortened move, a third of the way (the paper's move, 0.2 s long, is a
    // quarter of the way there)
    EXPECT_LT((cut.at(begin + d / 3) - (from + (to - from) / 3)).norm(), 1e-12) << n;
    for (double t = begin + d; t < begin + kDouble_s - 1e-9; t += kDt_s)
      ASSERT_LT((cut.at(t) - to).norm(), 1e-12) << "step " << n << " t " << t;
    EXPECT_FALSE(cut.rampRate(schedule.at(begin + d + 0.01)));
    ASSERT_TRUE(cut.rampRate(schedule.at(begin + d / 2)));
    EXPECT_LT((*cut.rampRate(schedule.at(begin + d / 2)) - (to - from) / d).norm(), 1e-9);
  }
  // the start: still under the COM until its double support, on feet[1] 0.08 s before it ends
  EXPECT_LT(cut.at(kStep_s - kDouble_s - kDt_s).norm(), 1e-12);
  EXPECT_LT((cut.at(kStep_s - 0.08) - feet[1].pose.p_W.head<2>()).norm(), 1e-12);
  // the last double support, onto the final midpoint, as before
  EXPECT_LT((cut.at(schedule.endBegin()) - zmp.at(schedule.endBegin())).norm(), 1e-12);
  // none ended early: the paper's reference, bit for bit
  const ZmpReference none(feet, schedule, Eigen::Vector2d(0.0, 0.0), std::vector<double>(7, 0.0));
  for (double t = 0.0; t < schedule.endBegin() + 0.5; t += 0.0137)
    ASSERT_EQ(none.at(t), zmp.at(t)) << t;
}

TEST_F(ZmpReferenceTest, EarlyEndsNeedOnePerDoubleSupportEachShorterThanIt) {
  const Eigen::Vector2d o(0.0, 0.0);
  EXPECT_THROW(ZmpReference(feet, schedule, o, std::vector<double>(6, 0.0)),
               std::invalid_argument);
  EXPECT_THROW(ZmpReference(feet, schedule, o, std::vector<double>(7, kDouble_s)),
               std::invalid_argument);
  EXPECT_THROW(ZmpReference(feet, schedule, o, std::vector<double>(7, -0.01)),
               std::invalid_argument);
  EXPECT_NO_THROW(ZmpReference(feet, schedule, o, std::vector<double>(7, 0.15)));
}

}  // namespace
}  // namespace lag
