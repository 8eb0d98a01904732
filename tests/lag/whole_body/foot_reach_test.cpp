// A foot out of its leg's reach is reported in the leg's own terms: on a leg built by hand
// (hip at the base, a 0.30 m thigh and a 0.28 m shank along the hip's vertical), a foot whose
// ankle is placed a known distance from the hip gives that distance and the reach, closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "lag/model/kinematic_tree.hpp"
#include "lag/model/leg_ik.hpp"
#include "lag/whole_body/foot_reach.hpp"

namespace lag {
namespace {

constexpr double kThigh_m = 0.30, kShank_m = 0.28, kSoleBelowAnkle_m = 0.05;
const Eigen::Vector3d kHip_B(0.0, -0.09, 0.0);

Eigen::Isometry3d at(const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = p;
  return X;
}

// a right leg on a fixed base: yaw, roll, pitch at the hip, the knee, pitch and roll at the ankle
KinematicTree rightLeg() {
  SpatialInertia link;
  link.mass = 1.0;
  link.I_C = 0.01 * Eigen::Matrix3d::Identity();
  KinematicTree tree("pelvis", link, /*floating=*/false);
  const Eigen::Vector3d knee = kHip_B - Eigen::Vector3d(0, 0, kThigh_m);
  const Eigen::Vector3d ankle = knee - Eigen::Vector3d(0, 0, kShank_m);
  const std::array<std::string, 6> names = legJointNames("r_");
  const Eigen::Vector3d axes[6] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
                                   Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(),
                                   Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  const Eigen::Vector3d points[6] = {kHip_B, kHip_B, kHip_B, knee, ankle, ankle};
  int parent = 0;
  for (int k = 0; k < 6; ++k) {
    parent = tree.addBody(names[static_cast<size_t>(k)] + "_link", parent, at(points[k]), link);
    tree.addRevoluteJoint(parent, names[static_cast<size_t>(k)], axes[k], points[k]);
  }
  tree.addSite("r_sole", parent, at(Eigen::Vector3d(0, 0, -kSoleBelowAnkle_m)));
  return tree;
}

// the sole pose (level) that puts the ankle centre at hip + offset
Eigen::Isometry3d soleWithAnkleAt(const Eigen::Vector3d& offset) {
  return at(kHip_B + offset - Eigen::Vector3d(0, 0, kSoleBelowAnkle_m));
}

GaitSample sampleAt(int step, double t_s) {
  GaitSample s;
  s.phase.step = step;
  s.t_s = t_s;
  return s;
}

class FootReach : public ::testing::Test {
 protected:
  KinematicTree tree_ = rightLeg();
  LegChain leg_ = LegChain::fromTree(tree_, legJointNames("r_"), "r_sole");
};

TEST_F(FootReach, TheLegIsReadAsBuilt) {
  EXPECT_NEAR(leg_.thigh_m, kThigh_m, 1e-12);
  EXPECT_NEAR(leg_.shank_m, kShank_m, 1e-12);
  EXPECT_LT((leg_.p_BH - kHip_B).norm(), 1e-12);
}

TEST_F(FootReach, AFootBeyondTheLegsLengthIsReportedWithItsDistanceAndTheReach) {
  // 0.62 m out and down, sideways: 0.04 m past thigh + shank
  const Eigen::Vector3d offset(0.0, -0.30, -std::sqrt(0.62 * 0.62 - 0.30 * 0.30));
  const LegIkResult ik = solveLegIk(tree_, leg_, Eigen::Isometry3d::Identity(),
                                    soleWithAnkleAt(offset));
  ASSERT_FALSE(ik.reachable);
  const std::optional<UnreachableFoot> foot = unreachableFoot(ik, Side::kRight, sampleAt(3, 2.5));
  ASSERT_TRUE(foot);
  EXPECT_EQ(foot->step, 3);
  EXPECT_DOUBLE_EQ(foot->t_s, 2.5);
  EXPECT_EQ(foot->side, Side::kRight);
  EXPECT_NEAR(foot->distance_m, 0.62, 1e-12);
  EXPECT_NEAR(foot->reach_m, kThigh_m + kShank_m, 1e-12);
  EXPECT_FALSE(foot->tooNear());
  EXPECT_NEAR(ik.reach_error_m, 0.62 - 0.58, 1e-12);
}

TEST_F(FootReach, AFootNearerThanTheFoldedLegIsReportedTooNear) {
  const LegIkResult ik = solveLegIk(tree_, leg_, Eigen::Isometry3d::Identity(),
                                    soleWithAnkleAt(Eigen::Vector3d(0, 0, -0.01)));
  const std::optional<UnreachableFoot> foot = unreachableFoot(ik, Side::kRight, sampleAt(1, 0.5));
  ASSERT_TRUE(foot);
  EXPECT_NEAR(foot->distance_m, 0.01, 1e-12);
  EXPECT_NEAR(foot->reach_m, kThigh_m - kShank_m, 1e-12);
  EXPECT_TRUE(foot->tooNear());
}

TEST_F(FootReach, AFootWithinReachIsNoFinding) {
  // just inside thigh + shank: a bent knee, nothing to report
  const LegIkResult ik = solveLegIk(tree_, leg_, Eigen::Isometry3d::Identity(),
                                    soleWithAnkleAt(Eigen::Vector3d(0.05, 0, -0.57)));
  EXPECT_TRUE(ik.reachable);
  EXPECT_NEAR(ik.hip_to_ankle_m, std::hypot(0.05, 0.57), 1e-12);
  EXPECT_FALSE(unreachableFoot(ik, Side::kRight, sampleAt(1, 0.5)));
}

}  // namespace
}  // namespace lag
