// The walk's phases in time, with and without a retimed step.
#include "lag/gait/gait_schedule.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace lag {
namespace {

constexpr double kStep_s = 0.8, kDouble_s = 0.2, kDt_s = 1e-3;

TEST(GaitScheduleTest, UniformStepsFollowOneAnother) {
  const GaitSchedule s(kStep_s, kDouble_s, 4);
  EXPECT_DOUBLE_EQ(s.singleSupportBegin(1), kStep_s);
  EXPECT_DOUBLE_EQ(s.doubleSupportBegin(2), kStep_s + kStep_s + 0.6);
  EXPECT_DOUBLE_EQ(s.endBegin(), 5 * kStep_s);
  const Phase p = s.at(kStep_s + kStep_s + 0.7);
  EXPECT_EQ(p.kind, PhaseKind::kDouble);
  EXPECT_EQ(p.step, 2);
  EXPECT_NEAR(p.t_s, 0.1, 1e-12);
}

// a retime of 0 extra is no retime: the phases are those of the gait bit for bit
TEST(GaitScheduleTest, RetimingToTheGaitsOwnLengthChangesNothing) {
  const GaitSchedule uniform(kStep_s, kDouble_s, 5);
  GaitSchedule same = uniform;
  same.retime(3, uniform.singleSupportTime());
  for (int k = 0; k * kDt_s < uniform.endBegin() + 0.5; ++k) {
    const Phase a = uniform.at(k * kDt_s), b = same.at(k * kDt_s);
    ASSERT_EQ(a.kind, b.kind);
    ASSERT_EQ(a.step, b.step);
    ASSERT_EQ(a.t_s, b.t_s);
  }
}

// step 2 lands 0.25 s early: its single support is 0.35 s, every later phase comes 0.25 s
// sooner and keeps its length, and the phases before are untouched
TEST(GaitScheduleTest, AnEarlyLandingBringsEveryLaterPhaseForward) {
  const GaitSchedule uniform(kStep_s, kDouble_s, 5);
  GaitSchedule early = uniform;
  early.retime(2, 0.35);
  EXPECT_DOUBLE_EQ(early.singleSupportTime(2), 0.35);
  EXPECT_DOUBLE_EQ(early.singleSupportTime(3), uniform.singleSupportTime());
  EXPECT_DOUBLE_EQ(early.doubleSupportBegin(2), uniform.doubleSupportBegin(2) - 0.25);
  EXPECT_DOUBLE_EQ(early.singleSupportBegin(4), uniform.singleSupportBegin(4) - 0.25);
  EXPECT_DOUBLE_EQ(early.endBegin(), uniform.endBegin() - 0.25);

  for (int k = 0; k * kDt_s < uniform.endBegin() + 0.5; ++k) {
    const double t = k * kDt_s;
    const Phase got = early.at(t);
    // (a tick on a boundary may fall either side of it by rounding)
    if (std::abs(t - early.doubleSupportBegin(2)) < 1e-9) continue;
    if (t < early.singleSupportBegin(2)) {
      const Phase want = uniform.at(t);
      ASSERT_EQ(got.kind, want.kind) << t;
      ASSERT_EQ(got.step, want.step) << t;
      ASSERT_EQ(got.t_s, want.t_s) << t;
    } else if (t < early.doubleSupportBegin(2)) {
      ASSERT_EQ(got.kind, PhaseKind::kSingle) << t;
      ASSERT_EQ(got.step, 2) << t;
      ASSERT_DOUBLE_EQ(got.duration_s, 0.35);
    } else {
      const Phase want = uniform.at(t + 0.25);
      ASSERT_EQ(got.kind, want.kind) << t;
      ASSERT_EQ(got.step, want.step) << t;
      ASSERT_NEAR(got.t_s, want.t_s, 1e-9) << t;
    }
  }
}

// two retimed steps, one later and one earlier: the shifts add up
TEST(GaitScheduleTest, RetimedStepsAddTheirShifts) {
  const GaitSchedule uniform(kStep_s, kDouble_s, 6);
  GaitSchedule s = uniform;
  s.retime(2, 0.7);  // 0.1 s later
  s.retime(4, 0.3);  // 0.3 s earlier
  EXPECT_NEAR(s.shiftBefore(3), 0.1, 1e-12);
  EXPECT_NEAR(s.shiftBefore(5), -0.2, 1e-12);
  const Phase in4 = s.at(s.singleSupportBegin(4) + 0.29);
  EXPECT_EQ(in4.kind, PhaseKind::kSingle);
  EXPECT_EQ(in4.step, 4);
  const Phase after4 = s.at(s.doubleSupportBegin(4) + 0.05);
  EXPECT_EQ(after4.kind, PhaseKind::kDouble);
  EXPECT_EQ(after4.step, 4);
  EXPECT_NEAR(after4.t_s, 0.05, 1e-9);
  EXPECT_NEAR(s.endBegin(), uniform.endBegin() - 0.2, 1e-12);
  EXPECT_EQ(s.at(s.endBegin() + 0.01).kind, PhaseKind::kEnd);
}

TEST(GaitScheduleTest, RefusesARetimeOutsideTheWalk) {
  GaitSchedule s(kStep_s, kDouble_s, 3);
  EXPECT_THROW(s.retime(0, 0.3), std::invalid_argument);
  EXPECT_THROW(s.retime(4, 0.3), std::invalid_argument);
  EXPECT_THROW(s.retime(2, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace lag
