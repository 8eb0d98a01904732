#include "lag/footsteps/footsteps.hpp"

#include <cstring>
#include <vector>

#include <gtest/gtest.h>

namespace lag {
namespace {

// every expected number below was worked out by hand from eq. 14, not by the code under test
constexpr double kTol = 1e-9;

FootPose at(double x, double y, double z = 0.0) {
  FootPose p;
  p.p_W = {x, y, z};
  return p;
}

void expectAt(const Footstep& foot, Side side, double x, double y, double z, double yaw) {
  EXPECT_EQ(foot.side, side);
  EXPECT_NEAR(foot.pose.p_W.x(), x, kTol);
  EXPECT_NEAR(foot.pose.p_W.y(), y, kTol);
  EXPECT_NEAR(foot.pose.p_W.z(), z, kTol);
  EXPECT_NEAR(foot.pose.yaw(), yaw, kTol);
}

class FootstepsTest : public ::testing::Test {
 protected:
  const FootPose left0 = at(0.0, 0.09);
  const FootPose right0 = at(0.0, -0.09);
};

TEST_F(FootstepsTest, StartsFromTheStandingFeet) {
  const std::vector<Footstep> feet = planFootsteps(left0, right0, Side::kLeft, {});
  ASSERT_EQ(feet.size(), 2u);
  expectAt(feet[0], Side::kLeft, 0.0, 0.09, 0.0, 0.0);
  expectAt(feet[1], Side::kRight, 0.0, -0.09, 0.0, 0.0);
}

TEST_F(FootstepsTest, Straight) {
  const std::vector<Footstep> feet =
      planFootsteps(left0, right0, Side::kLeft, std::vector<StepParams>(3, {0.1, 0.18}));
  ASSERT_EQ(feet.size(), 5u);
  expectAt(feet[2], Side::kLeft, 0.1, 0.09, 0.0, 0.0);
  expectAt(feet[3], Side::kRight, 0.2, -0.09, 0.0, 0.0);
  expectAt(feet[4], Side::kLeft, 0.3, 0.09, 0.0, 0.0);
}

TEST_F(FootstepsTest, FirstSwingRight) {
  const std::vector<Footstep> feet =
      planFootsteps(left0, right0, Side::kRight, std::vector<StepParams>(2, {0.1, 0.18}));
  expectAt(feet[0], Side::kRight, 0.0, -0.09, 0.0, 0.0);
  expectAt(feet[1], Side::kLeft, 0.0, 0.09, 0.0, 0.0);
  expectAt(feet[2], Side::kRight, 0.1, -0.09, 0.0, 0.0);
  expectAt(feet[3], Side::kLeft, 0.2, 0.09, 0.0, 0.0);
}

TEST_F(FootstepsTest, LateralToTheLeft) {
  // wide step with the left foot, then close up with the right: 7 cm per pair
  const std::vector<StepParams> steps{{0.0, 0.25}, {0.0, 0.18}, {0.0, 0.25}, {0.0, 0.18}};
  const std::vector<Footstep> feet = planFootsteps(left0, right0, Side::kLeft, steps);
  expectAt(feet[2], Side::kLeft, 0.0, 0.16, 0.0, 0.0);
  expectAt(feet[3], Side::kRight, 0.0, -0.02, 0.0, 0.0);
  expectAt(feet[4], Side::kLeft, 0.0, 0.23, 0.0, 0.0);
  expectAt(feet[5], Side::kRight, 0.0, 0.05, 0.0, 0.0);
}

TEST_F(FootstepsTest, Diagonal) {
  const std::vector<StepParams> steps{{0.1, 0.22}, {0.1, 0.18}, {0.1, 0.22}, {0.1, 0.18}};
  const std::vector<Footstep> feet = planFootsteps(left0, right0, Side::kLeft, steps);
  expectAt(feet[2], Side::kLeft, 0.1, 0.13, 0.0, 0.0);
  expectAt(feet[3], Side::kRight, 0.2, -0.05, 0.0, 0.0);
  expectAt(feet[4], Side::kLeft, 0.3, 0.17, 0.0, 0.0);
  expectAt(feet[5], Side::kRight, 0.4, -0.01, 0.0, 0.0);
}

TEST_F(FootstepsTest, TurningLeft) {
  // P^n = P^{n-1} + Rz(n·10°)·(0.1, ±0.18)
  const double d = 10.0 * kPi / 180.0;
  const std::vector<Footstep> feet = planFootsteps(
      left0, right0, Side::kLeft, std::vector<StepParams>(3, {0.1, 0.18, 0, 0, 0, d}));
  expectAt(feet[2], Side::kLeft, 0.067224103321, 0.104630213309, 0.0, d);
  expectAt(feet[3], Side::kRight, 0.222756991198, -0.030312444100, 0.0, 2 * d);
  expectAt(feet[4], Side::kLeft, 0.219359531577, 0.175572128581, 0.0, 3 * d);
}

TEST_F(FootstepsTest, ClimbingAndTiltedLandings) {
  const std::vector<StepParams> steps{{0.2, 0.18, 0.05, 0.01, -0.1, 0.0},
                                      {0.2, 0.18, 0.05, 0.0, 0.0, 0.0}};
  const std::vector<Footstep> feet = planFootsteps(left0, right0, Side::kLeft, steps);
  expectAt(feet[2], Side::kLeft, 0.2, 0.09, 0.05, 0.0);
  expectAt(feet[3], Side::kRight, 0.4, -0.09, 0.10, 0.0);
  EXPECT_NEAR(feet[2].pose.rpy.x(), 0.01, kTol);
  EXPECT_NEAR(feet[2].pose.rpy.y(), -0.1, kTol);
  EXPECT_NEAR(feet[3].pose.rpy.y(), 0.0, kTol);
}

TEST_F(FootstepsTest, ClosingStepPutsTheFeetSideBySide) {
  const std::vector<StepParams> steps{{0.1, 0.18}, {0.15, 0.18}, {0.0, 0.18}};
  const std::vector<Footstep> feet = planFootsteps(left0, right0, Side::kLeft, steps);
  expectAt(feet[3], Side::kRight, 0.25, -0.09, 0.0, 0.0);
  expectAt(feet[4], Side::kLeft, 0.25, 0.09, 0.0, 0.0);
}

TEST_F(FootstepsTest, ThirtySixTurnsOfTenDegreesCloseTheCircle) {
  const double d = 10.0 * kPi / 180.0;
  const std::vector<Footstep> feet = planFootsteps(
      left0, right0, Side::kLeft, std::vector<StepParams>(36, {0.1, 0.18, 0, 0, 0, d}));
  // the heading is 360°, and the forward and the alternating lateral offsets both sum to zero
  // over a full turn, so the 36th landing (a right foot) is back where the right foot stood
  expectAt(feet.back(), Side::kRight, 0.0, -0.09, 0.0, 2 * kPi);
  EXPECT_NEAR(feet[19].pose.yaw(), kPi, kTol);
}

}  // namespace
}  // namespace lag

namespace lag {
namespace {

// rotationFromRpy keeps its last few results: whatever the order of the calls, each is the
// three angle-axis rotations' product to the last bit (-0 and +0 kept apart).
TEST(RotationFromRpy, RepeatedAndInterleavedCallsGiveTheSameBitsAsAFreshProduct) {
  auto fresh = [](const Eigen::Vector3d& rpy) {
    return Eigen::Matrix3d((Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                            Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                            Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                               .toRotationMatrix());
  };
  const std::vector<Eigen::Vector3d> poses = {
      {0, 0, 0},       {0, 0, -0.0},    {0.1, -0.2, 0.3}, {0, 0.1745, 1.0},
      {0.05, 0, -2.0}, {0, 0, 0.5},     {0.1, -0.2, 0.3}, {-0.3, 0.2, 3.0}};
  for (int round = 0; round < 3; ++round)
    for (size_t i = 0; i < poses.size(); ++i) {
      const Eigen::Vector3d& rpy = poses[(i * (round + 1)) % poses.size()];
      const Eigen::Matrix3d R = rotationFromRpy(rpy), expected = fresh(rpy);
      EXPECT_EQ(std::memcmp(R.data(), expected.data(), sizeof(double) * 9), 0)
          << rpy.transpose() << " in round " << round;
    }
}

}  // namespace
}  // namespace lag
