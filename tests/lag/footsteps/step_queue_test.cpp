#include "lag/footsteps/step_queue.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

namespace lag {
namespace {

FootPose at(double x, double y) {
  FootPose p;
  p.p_W = {x, y, 0.0};
  return p;
}

class StepQueueTest : public ::testing::Test {
 protected:
  StepQueue queue{at(0, 0.09), at(0, -0.09), Side::kLeft,
                  std::vector<StepParams>(5, {0.1, 0.18, 0.0, 0.0, 0.0, 0.05})};
};

TEST_F(StepQueueTest, CommandReplacesNamedFieldsOfStepsNotStarted) {
  queue.markStarted(2);
  StepCommand command;
  command.lx = 0.15;
  command.yaw = -0.05;
  queue.apply(command);
  for (int i = 0; i < 2; ++i) {
    EXPECT_DOUBLE_EQ(queue.steps()[i].lx, 0.1);
    EXPECT_DOUBLE_EQ(queue.steps()[i].yaw, 0.05);
  }
  for (int i = 2; i < 5; ++i) {
    EXPECT_DOUBLE_EQ(queue.steps()[i].lx, 0.15);
    EXPECT_DOUBLE_EQ(queue.steps()[i].yaw, -0.05);
    EXPECT_DOUBLE_EQ(queue.steps()[i].ly, 0.18);  // not named: kept
  }
}

TEST_F(StepQueueTest, StartedLandingsNeverMove) {
  queue.markStarted(3);
  const Footstep third = queue.footsteps()[4];
  StepCommand command;
  command.lx = 0.3;
  queue.apply(command);
  EXPECT_TRUE(queue.footsteps()[4].pose.p_W.isApprox(third.pose.p_W, 0.0));
  // the next landing is 0.3 ahead of the third along the (new) heading
  const Footstep& fourth = queue.footsteps()[5];
  EXPECT_NEAR((fourth.pose.p_W - third.pose.p_W).head<2>().norm(), std::hypot(0.3, 0.18), 1e-12);
}

TEST_F(StepQueueTest, StartedCountNeverGoesBack) {
  queue.markStarted(3);
  queue.markStarted(1);
  EXPECT_EQ(queue.numStarted(), 3);
  EXPECT_THROW(queue.markStarted(6), std::out_of_range);
}

TEST_F(StepQueueTest, ReplaceFutureMayChangeTheCount) {
  queue.markStarted(1);
  queue.replaceFuture({{0.2, 0.18}, {0.0, 0.18}});
  ASSERT_EQ(queue.numSteps(), 3);
  EXPECT_DOUBLE_EQ(queue.steps()[0].lx, 0.1);
  EXPECT_DOUBLE_EQ(queue.steps()[1].lx, 0.2);
  EXPECT_EQ(queue.footsteps().size(), 5u);
}

}  // namespace
}  // namespace lag
