// Toe-off: the foot turns about its toe, the pitch rises from 0 and returns to 0, and the
// heel rise before lift-off (lead) keeps the toe where it stands.
#include "lag/gait/toe_off.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "lag/planning/gait_planner.hpp"

namespace lag {
namespace {

constexpr double kDeg = kPi / 180.0;

FootState flatAt(double x) {
  FootState s;
  s.pose.p_W = {x, 0.09, 0.0};
  return s;
}

Eigen::Vector3d toe(const FootState& s, double offset) {
  return s.pose.p_W + s.pose.R_W() * Eigen::Vector3d(offset, 0, 0);
}

ToeOff leadingToeOff() {
  ToeOff p;
  p.max_pitch_rad = 12 * kDeg;
  p.peak_fraction = 0.3;
  p.end_fraction = 0.7;
  p.lead_s = 0.1;
  return p;
}

TEST(ToeOff, PitchRisesFromTheLeadPeaksAndEndsFlat) {
  const ToeOff p = leadingToeOff();
  const double T = 0.5;
  EXPECT_NEAR(applyToeOff(flatAt(0), -0.1, T, p).pose.rpy.y(), 0.0, 1e-12);
  EXPECT_NEAR(applyToeOff(flatAt(0), -0.2, T, p).pose.rpy.y(), 0.0, 1e-12);
  EXPECT_GT(applyToeOff(flatAt(0), -0.05, T, p).pose.rpy.y(), 0.0);
  EXPECT_NEAR(applyToeOff(flatAt(0), 0.3 * T, T, p).pose.rpy.y(), 12 * kDeg, 1e-9);
  EXPECT_NEAR(applyToeOff(flatAt(0), 0.7 * T, T, p).pose.rpy.y(), 0.0, 1e-12);
  // continuous through lift-off, rising all the way from the lead to the peak
  double last = -1;
  for (double t = -0.1; t <= 0.3 * T; t += 0.005) {
    const double pitch = applyToeOff(flatAt(0), t, T, p).pose.rpy.y();
    EXPECT_GE(pitch, last - 1e-12) << t;
    last = pitch;
  }
}

TEST(ToeOff, HeelRiseBeforeLiftOffKeepsTheToeOnTheGround) {
  const ToeOff p = leadingToeOff();
  const FootState standing = flatAt(0.3);
  for (double t = -0.1; t < 0; t += 0.01) {
    const FootState s = applyToeOff(standing, t, 0.5, p);
    EXPECT_LT((toe(s, p.toe_offset_m) - toe(standing, p.toe_offset_m)).norm(), 1e-12) << t;
    // the heel is up, and the rates are those of the pose (central differences)
    const FootState a = applyToeOff(standing, t - 1e-6, 0.5, p);
    const FootState b = applyToeOff(standing, t + 1e-6, 0.5, p);
    EXPECT_LT((s.v_W - (b.pose.p_W - a.pose.p_W) / 2e-6).norm(), 1e-5) << t;
    EXPECT_NEAR(s.rpy_rate.y(), (b.pose.rpy.y() - a.pose.rpy.y()) / 2e-6, 1e-5) << t;
  }
}

TEST(ToeOff, PlannerRaisesTheTrailingHeelInTheDoubleSupportBeforeItsSwing) {
  GaitParams params;
  params.step_time_s = 0.6;
  params.double_support_s = 0.1;
  params.toe_off = leadingToeOff();
  WalkRequest walk;
  walk.left0.p_W = {0, 0.09, 0};
  walk.right0.p_W = {0, -0.09, 0};
  walk.steps = {{0.15, 0.18}, {0.15, 0.18}, {0.15, 0.18}, {0.0, 0.18}};
  GaitPlanner planner(params, walk);
  // step 2 (right foot) lifts at start 0.6 + 0.6 = 1.2 s; its heel rises from 1.1 s
  const std::vector<Footstep> feet = planner.footsteps();
  int heel_up_ticks = 0;
  while (planner.time() < 1.2 - 1e-9) {
    const GaitSample s = planner.step();
    if (s.t_s < 1.1 - 1e-9) {
      EXPECT_NEAR(s.right.pose.rpy.y(), 0.0, 1e-12) << s.t_s;
      continue;
    }
    EXPECT_EQ(s.support, SupportPhase::kDouble) << s.t_s;
    if (s.right.pose.rpy.y() > 1e-6) ++heel_up_ticks;
    const Eigen::Vector3d toe_now =
        s.right.pose.p_W + s.right.pose.R_W() * Eigen::Vector3d(0.11, 0, 0);
    EXPECT_LT((toe_now - (feet[1].pose.p_W + Eigen::Vector3d(0.11, 0, 0))).norm(), 1e-9);
  }
  EXPECT_GT(heel_up_ticks, 90);
  // the last foot to land stands flat to the end: no step follows it
  while (!planner.finished()) {
    const GaitSample s = planner.step();
    if (s.phase.kind == PhaseKind::kEnd) {
      EXPECT_NEAR(s.left.pose.rpy.y(), 0.0, 1e-12);
      EXPECT_NEAR(s.right.pose.rpy.y(), 0.0, 1e-12);
    }
  }
}

TEST(ToeOff, ReversedIsTheProfileInReverseTimeAndLowersTheHeelAfterTheLanding) {
  ToeOff forward = leadingToeOff(), reversed = leadingToeOff();
  reversed.reversed = true;
  const double T = 0.5;
  for (double t = -0.1; t <= T + 1e-9; t += 0.01) {
    EXPECT_NEAR(applyToeOff(flatAt(0), T - t, T, reversed).pose.rpy.y(),
                applyToeOff(flatAt(0), t, T, forward).pose.rpy.y(), 1e-12)
        << t;
  }
  // lifts flat, lands on its toe, its heel down lead_s after the landing
  EXPECT_NEAR(applyToeOff(flatAt(0), 0.0, T, reversed).pose.rpy.y(), 0.0, 1e-12);
  EXPECT_GT(applyToeOff(flatAt(0), T, T, reversed).pose.rpy.y(), 1e-3);
  EXPECT_NEAR(applyToeOff(flatAt(0), T + 0.1, T, reversed).pose.rpy.y(), 0.0, 1e-12);
}

// 0.6 s steps, 0.1 s double support, the leading toe-off reversed (toe-first landings)
GaitParams reversedToeOffGait() {
  GaitParams params;
  params.step_time_s = 0.6;
  params.double_support_s = 0.1;
  params.toe_off = leadingToeOff();
  params.toe_off.reversed = true;
  return params;
}

TEST(ToeOff, ReversedPlannerLowersTheLandedHeelInsteadOfRaisingTheTrailingOne) {
  GaitParams params = reversedToeOffGait();
  WalkRequest walk;
  walk.left0.p_W = {0, 0.09, 0};
  walk.right0.p_W = {0, -0.09, 0};
  walk.steps = {{-0.15, 0.18}, {-0.15, 0.18}, {-0.15, 0.18}, {0.0, 0.18}};
  GaitPlanner planner(params, walk);
  // step 1 (left foot) lands at 0.6 + 0.5 = 1.1 s on its toe; its heel is down by 1.2 s,
  // where the right foot lifts flat
  const std::vector<Footstep> feet = planner.footsteps();
  int heel_up_ticks = 0;
  while (planner.time() < 1.2 - 1e-9) {
    const GaitSample s = planner.step();
    if (s.t_s < 1.1 - 1e-9) continue;
    EXPECT_NEAR(s.right.pose.rpy.y(), 0.0, 1e-12) << s.t_s;  // no heel rise before lift-off
    if (s.left.pose.rpy.y() > 1e-6) ++heel_up_ticks;
    const Eigen::Vector3d toe_now =
        s.left.pose.p_W + s.left.pose.R_W() * Eigen::Vector3d(0.11, 0, 0);
    EXPECT_LT((toe_now - (feet[2].pose.p_W + Eigen::Vector3d(0.11, 0, 0))).norm(), 1e-9);
  }
  EXPECT_GT(heel_up_ticks, 90);
}

TEST(ToeOff, StanceHeelRiseKeepsTheToeFirstLandingAndAddsTheHeelRiseBeforeLiftOff) {
  ToeOff reversed = leadingToeOff();
  reversed.reversed = true;
  ToeOff both = reversed;
  both.stance_heel_rise = true;
  const double T = 0.5;
  // reversed alone lifts flat; with the stance heel rise the heel is up before lift-off
  EXPECT_NEAR(applyToeOff(flatAt(0), -0.05, T, reversed).pose.rpy.y(), 0.0, 1e-12);
  EXPECT_GT(applyToeOff(flatAt(0), -0.05, T, both).pose.rpy.y(), 1e-3);
  // both land on the toe and have the heel down lead_s after the landing
  EXPECT_GE(applyToeOff(flatAt(0), T, T, both).pose.rpy.y(),
            applyToeOff(flatAt(0), T, T, reversed).pose.rpy.y() - 1e-12);
  EXPECT_NEAR(applyToeOff(flatAt(0), T + 0.1, T, both).pose.rpy.y(), 0.0, 1e-12);
  EXPECT_NEAR(applyToeOff(flatAt(0), -0.1, T, both).pose.rpy.y(), 0.0, 1e-12);
  // never turned past the peak, and continuous over the whole profile
  double last = 0.0;
  for (double t = -0.1; t <= T + 0.1 + 1e-9; t += 0.001) {
    const double pitch = applyToeOff(flatAt(0), t, T, both).pose.rpy.y();
    EXPECT_LE(pitch, 12 * kDeg + 1e-12) << t;
    EXPECT_LT(std::abs(pitch - last), 0.01) << t;
    last = pitch;
  }
}

TEST(ToeOff, StanceHeelRisePlannerRaisesTheTrailingHeelOnlyWhileBothFeetStand) {
  GaitParams params = reversedToeOffGait();
  params.toe_off.stance_heel_rise = true;
  WalkRequest walk;
  walk.left0.p_W = {0, 0.09, 0};
  walk.right0.p_W = {0, -0.09, 0};
  walk.steps = {{0.25, 0.18, -0.05}, {0.05, 0.18}, {0.25, 0.18, -0.05}, {0.0, 0.18}};
  GaitPlanner planner(params, walk);
  // step 2 (right foot) lifts at 1.2 s: its heel rises from 1.1 s, in the double support
  int heel_up_ticks = 0;
  while (planner.time() < 1.2 - 1e-9) {
    const GaitSample s = planner.step();
    if (s.right.pose.rpy.y() > 1e-6) {
      ++heel_up_ticks;
      EXPECT_EQ(s.support, SupportPhase::kDouble) << s.t_s;  // never a heel up in single support
      EXPECT_GE(s.t_s, 1.1 - 1e-9);
    }
  }
  EXPECT_GT(heel_up_ticks, 90);
}

}  // namespace
}  // namespace lag
