// The walk's phases in time.
#include "lag/gait/gait_schedule.hpp"

#include <gtest/gtest.h>

namespace lag {
namespace {

TEST(GaitScheduleTest, StepsFollowOneAnother) {
  const GaitSchedule s(0.8, 0.2, 4);
  EXPECT_DOUBLE_EQ(s.singleSupportBegin(1), 0.8);
  EXPECT_DOUBLE_EQ(s.doubleSupportBegin(2), 0.8 + 0.8 + 0.6);
  EXPECT_DOUBLE_EQ(s.endBegin(), 5 * 0.8);
  const Phase p = s.at(0.8 + 0.8 + 0.7);
  EXPECT_EQ(p.kind, PhaseKind::kDouble);
  EXPECT_EQ(p.step, 2);
  EXPECT_NEAR(p.t_s, 0.1, 1e-12);
}

}  // namespace
}  // namespace lag
