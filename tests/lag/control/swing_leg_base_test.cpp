// The flying leg's IK base: the plan's pelvis moved by the sagittal part of the estimate's
// departure from it, and by nothing else; and the lateral part on top, for a foot pushed out.
#include "lag/control/swing_leg_base.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace lag {
namespace {

constexpr double kHeading = 0.5;  // [rad] a walk not along the world's axes

Eigen::Isometry3d planPelvis() {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(kHeading, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
               Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitY()).toRotationMatrix();  // a lean
  X.translation() = Eigen::Vector3d(0.4, -0.2, 0.72);
  return X;
}

Eigen::Vector3d forward() { return {std::cos(kHeading), std::sin(kHeading), 0.0}; }
Eigen::Vector3d sideways() { return {-std::sin(kHeading), std::cos(kHeading), 0.0}; }

// the rotation taking a to b, as a rotation vector
Eigen::Vector3d rotationBetween(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::AngleAxisd r(b * a.transpose());
  return r.angle() * r.axis();
}

TEST(SagittalSwingBase, NoShareIsThePlansPelvis) {
  Eigen::Isometry3d estimate = planPelvis();
  estimate.translation() += Eigen::Vector3d(0.03, 0.02, -0.01);
  estimate.linear() = Eigen::AngleAxisd(0.05, sideways()).toRotationMatrix() * estimate.linear();
  const Eigen::Isometry3d X = sagittalSwingBase(planPelvis(), estimate, kHeading, 0.0);
  EXPECT_TRUE(X.isApprox(planPelvis(), 1e-12));
}

TEST(SagittalSwingBase, TakesTheShiftAlongTheHeadingAndNotAcrossOrUp) {
  Eigen::Isometry3d estimate = planPelvis();
  estimate.translation() += 0.04 * forward() + 0.03 * sideways() + Eigen::Vector3d(0, 0, -0.01);
  const Eigen::Isometry3d X = sagittalSwingBase(planPelvis(), estimate, kHeading, 1.0);
  EXPECT_TRUE(X.translation().isApprox(planPelvis().translation() + 0.04 * forward(), 1e-12));
  EXPECT_TRUE(X.linear().isApprox(planPelvis().linear(), 1e-12));
  // half the share, half the shift
  const Eigen::Isometry3d half = sagittalSwingBase(planPelvis(), estimate, kHeading, 0.5);
  EXPECT_TRUE(half.translation().isApprox(planPelvis().translation() + 0.02 * forward(), 1e-12));
}

TEST(SagittalSwingBase, TakesThePitchAndNotTheRollOrTheYaw) {
  const Eigen::Matrix3d plan = planPelvis().linear();
  Eigen::Isometry3d pitched = planPelvis();
  pitched.linear() = Eigen::AngleAxisd(0.06, sideways()).toRotationMatrix() * plan;
  const Eigen::Isometry3d X = sagittalSwingBase(planPelvis(), pitched, kHeading, 1.0);
  EXPECT_TRUE(X.linear().isApprox(pitched.linear(), 1e-12));
  EXPECT_TRUE(X.translation().isApprox(planPelvis().translation(), 1e-12));
  const Eigen::Isometry3d half = sagittalSwingBase(planPelvis(), pitched, kHeading, 0.5);
  EXPECT_TRUE(rotationBetween(plan, half.linear()).isApprox(0.03 * sideways(), 1e-12));

  Eigen::Isometry3d rolled = planPelvis();
  rolled.linear() = Eigen::AngleAxisd(0.06, forward()).toRotationMatrix() * plan;
  EXPECT_TRUE(sagittalSwingBase(planPelvis(), rolled, kHeading, 1.0).linear().isApprox(plan, 1e-12));
  Eigen::Isometry3d turned = planPelvis();
  turned.linear() = Eigen::AngleAxisd(0.06, Eigen::Vector3d::UnitZ()).toRotationMatrix() * plan;
  EXPECT_TRUE(sagittalSwingBase(planPelvis(), turned, kHeading, 1.0).linear().isApprox(plan, 1e-12));
}

TEST(SagittalSwingBase, OfAPitchAndARollOnlyThePitchIsKept) {
  // small tilts nearly commute: the kept rotation is the pitch to second order in the roll
  const Eigen::Matrix3d plan = planPelvis().linear();
  Eigen::Isometry3d tilted = planPelvis();
  tilted.linear() = Eigen::AngleAxisd(0.04, sideways()).toRotationMatrix() *
                    Eigen::AngleAxisd(0.03, forward()).toRotationMatrix() * plan;
  const Eigen::Vector3d kept =
      rotationBetween(plan, sagittalSwingBase(planPelvis(), tilted, kHeading, 1.0).linear());
  EXPECT_NEAR(kept.dot(sideways()), 0.04, 1e-3);
  EXPECT_NEAR(kept.dot(forward()), 0.0, 1e-12);
  EXPECT_NEAR(kept.z(), 0.0, 1e-12);
}

TEST(LateralSwingBase, NoShareIsTheBaseItIsGiven) {
  Eigen::Isometry3d base = planPelvis();
  base.translation() += 0.01 * forward();
  Eigen::Isometry3d estimate = planPelvis();
  estimate.translation() += 0.03 * sideways();
  estimate.linear() = Eigen::AngleAxisd(0.05, forward()).toRotationMatrix() * estimate.linear();
  EXPECT_TRUE(lateralSwingBase(base, planPelvis(), estimate, kHeading, 0.0).isApprox(base, 1e-12));
}

TEST(LateralSwingBase, TakesTheRollAndTheShiftAcrossAndNotThePitchOrTheShiftAlong) {
  const Eigen::Matrix3d plan = planPelvis().linear();
  Eigen::Isometry3d estimate = planPelvis();
  estimate.translation() += 0.04 * forward() + 0.03 * sideways() + Eigen::Vector3d(0, 0, -0.01);
  estimate.linear() = Eigen::AngleAxisd(0.06, forward()).toRotationMatrix() * plan;
  const Eigen::Isometry3d X = lateralSwingBase(planPelvis(), planPelvis(), estimate, kHeading, 1.0);
  EXPECT_TRUE(X.translation().isApprox(planPelvis().translation() + 0.03 * sideways(), 1e-12));
  EXPECT_TRUE(X.linear().isApprox(estimate.linear(), 1e-12));
  const Eigen::Isometry3d half =
      lateralSwingBase(planPelvis(), planPelvis(), estimate, kHeading, 0.5);
  EXPECT_TRUE(half.translation().isApprox(planPelvis().translation() + 0.015 * sideways(), 1e-12));
  EXPECT_TRUE(rotationBetween(plan, half.linear()).isApprox(0.03 * forward(), 1e-12));

  Eigen::Isometry3d pitched = planPelvis();
  pitched.linear() = Eigen::AngleAxisd(0.06, sideways()).toRotationMatrix() * plan;
  EXPECT_TRUE(lateralSwingBase(planPelvis(), planPelvis(), pitched, kHeading, 1.0)
                  .linear()
                  .isApprox(plan, 1e-12));
}

// On top of the sagittal base: the pitch and the shift along from it, the roll and the shift
// across from this, together the estimate's pose but for its yaw and height
TEST(LateralSwingBase, OnTheSagittalBaseGivesTheEstimateButItsYawAndHeight) {
  const Eigen::Matrix3d plan = planPelvis().linear();
  Eigen::Isometry3d estimate = planPelvis();
  estimate.translation() += 0.04 * forward() + 0.03 * sideways() + Eigen::Vector3d(0, 0, -0.01);
  estimate.linear() = Eigen::AngleAxisd(0.03, forward()).toRotationMatrix() *
                      Eigen::AngleAxisd(0.04, sideways()).toRotationMatrix() * plan;
  const Eigen::Isometry3d sagittal = sagittalSwingBase(planPelvis(), estimate, kHeading, 1.0);
  const Eigen::Isometry3d X = lateralSwingBase(sagittal, planPelvis(), estimate, kHeading, 1.0);
  EXPECT_TRUE(X.translation().isApprox(
      planPelvis().translation() + 0.04 * forward() + 0.03 * sideways(), 1e-12));
  // small tilts nearly commute: to second order
  EXPECT_LT(rotationBetween(estimate.linear(), X.linear()).norm(), 2e-3);
}

}  // namespace
}  // namespace lag
