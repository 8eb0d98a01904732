// The analytic leg IK against forward kinematics on the Rh-1 tree read from the MJCF.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "app/world/lag_model_adapter.hpp"
#include "lag/model/kinematic_tree.hpp"
#include "lag/model/leg_ik.hpp"
#include "tests/lag/mujoco_models.hpp"

namespace rh1 {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

class LegIk : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = testing::loadFloatingRh1();
    lag_ = std::make_unique<LagModel>(buildLagModel(model_.get(), "rh1.xml"));
    for (const char* side : {"l_", "r_"})
      legs_.push_back(
          lag::LegChain::fromTree(tree(), lag::legJointNames(side), std::string(side) + "sole"));
  }
  const lag::KinematicTree& tree() const { return lag_->tree; }
  Eigen::Isometry3d solePose(const lag::Configuration& c, const lag::LegChain& leg) {
    lag::forwardKinematics(tree(), c, kin_);
    return lag::framePose(kin_, leg.sole);
  }
  ModelPtr model_;
  std::unique_ptr<LagModel> lag_;
  std::vector<lag::LegChain> legs_;
  lag::TreeKinematics kin_;
};

TEST_F(LegIk, GeometryComesFromTheModel) {
  // mjcf/README.md: hip centre 0.09 m to the side and 0.08 m below the pelvis, thigh 0.30 m,
  // shank 0.28 m, ankle 0.11 m above the sole centre and 0.045 m behind it
  EXPECT_LT((legs_[0].p_BH - Eigen::Vector3d(0, 0.09, -0.08)).norm(), 1e-12);
  EXPECT_LT((legs_[1].p_BH - Eigen::Vector3d(0, -0.09, -0.08)).norm(), 1e-12);
  EXPECT_NEAR(legs_[0].thigh_m, 0.30, 1e-12);
  EXPECT_NEAR(legs_[0].shank_m, 0.28, 1e-12);
  EXPECT_LT(
      (legs_[0].sole.X_LF.translation() - legs_[0].p_LA - Eigen::Vector3d(0.045, 0, -0.11)).norm(),
      1e-12);
}

TEST_F(LegIk, InverseOfForwardKinematicsIsTheConfiguration) {
  std::mt19937 rng(21);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    lag::Configuration c = testing::randomConfiguration(tree(), rng);
    for (const lag::LegChain& leg : legs_) {
      // a straight knee is the IK's singularity (dq/d|hip−ankle| is infinite there): keep 2°
      c.q[leg.joints[3]] = std::max(c.q[leg.joints[3]], 2 * kDeg);
      const lag::LegIkResult ik = lag::solveLegIk(tree(), leg, c.X_WB, solePose(c, leg));
      ASSERT_TRUE(ik.reachable);
      EXPECT_EQ(ik.out_of_range, -1);
      for (int k = 0; k < 6; ++k)
        ASSERT_NEAR(ik.q[k], c.q[leg.joints[k]], 1e-9)
            << tree().joint(leg.joints[k]).name << " trial " << trial;
      ++checked;
    }
  }
  EXPECT_EQ(checked, 1000);
}

TEST_F(LegIk, ForwardKinematicsOfTheSolutionIsTheTarget) {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  lag::Configuration c = lag::Configuration();
  c.q = Eigen::VectorXd::Zero(tree().numJoints());
  for (int trial = 0; trial < 200; ++trial) {
    c.X_WB.setIdentity();
    c.X_WB.translation() = Eigen::Vector3d(u(rng), u(rng), 0.7 + 0.05 * u(rng));
    c.X_WB.linear() =
        lag::expRotation(Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized(), 0.3 * u(rng));
    for (const lag::LegChain& leg : legs_) {
      // a target around a bent-knee stance below the hip (ankle 0.49 m below it, reach
      // 0.58 m): ±3 cm, ±10° about any axis
      Eigen::Isometry3d X_WS = Eigen::Isometry3d::Identity();
      X_WS.translation() = c.X_WB * (leg.p_BH + Eigen::Vector3d(0.045, 0, -0.60)) +
                           0.03 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      X_WS.linear() =
          c.X_WB.linear() * lag::expRotation(Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized(),
                                             10 * kDeg * u(rng));
      const lag::LegIkResult ik = lag::solveLegIk(tree(), leg, c.X_WB, X_WS);
      ASSERT_TRUE(ik.reachable);
      lag::setLegAngles(leg, ik, c.q);
      const Eigen::Isometry3d X = solePose(c, leg);
      ASSERT_LT((X.translation() - X_WS.translation()).norm(), 1e-9) << "trial " << trial;
      ASSERT_LT((X.linear() - X_WS.linear()).norm(), 1e-9) << "trial " << trial;
    }
  }
}

TEST_F(LegIk, ReportsATargetBeyondReachAndPointsTheLegAtIt) {
  const lag::LegChain& leg = legs_[0];
  lag::Configuration c;
  c.q = Eigen::VectorXd::Zero(tree().numJoints());
  Eigen::Isometry3d X_WS = solePose(c, leg);  // straight leg: exactly at full reach
  X_WS.translation() += Eigen::Vector3d(0.03, 0.0, -0.10);
  const lag::LegIkResult ik = lag::solveLegIk(tree(), leg, c.X_WB, X_WS);
  EXPECT_FALSE(ik.reachable);
  EXPECT_DOUBLE_EQ(ik.q[3], 0.0);  // knee clamped straight
  const Eigen::Vector3d ankle_target = X_WS * (leg.sole.X_LF.inverse() * leg.p_LA);
  const double distance = (ankle_target - leg.p_BH).norm();
  EXPECT_NEAR(ik.reach_error_m, distance - (leg.thigh_m + leg.shank_m), 1e-12);
  // the straight leg lies along the line from the hip to the target ankle
  lag::setLegAngles(leg, ik, c.q);
  lag::forwardKinematics(tree(), c, kin_);
  const Eigen::Vector3d ankle = kin_.X_WL[leg.foot_body] * leg.p_LA;
  EXPECT_LT(((ankle - leg.p_BH).normalized() - (ankle_target - leg.p_BH).normalized()).norm(),
            1e-12);
}

TEST_F(LegIk, NamesTheJointOutOfRange) {
  const lag::LegChain& leg = legs_[1];
  lag::Configuration c;
  c.q = Eigen::VectorXd::Zero(tree().numJoints());
  c.q[leg.joints[3]] = 40 * kDeg;
  c.q[leg.joints[4]] = -20 * kDeg;
  c.q[leg.joints[0]] = 25 * kDeg;  // hip yaw: Table I allows ±15°
  const lag::LegIkResult ik = lag::solveLegIk(tree(), leg, c.X_WB, solePose(c, leg));
  EXPECT_TRUE(ik.reachable);
  ASSERT_EQ(ik.out_of_range, 0);
  EXPECT_EQ(tree().joint(leg.joints[ik.out_of_range]).name, "r_hip_yaw");
  EXPECT_NEAR(ik.q[0], 25 * kDeg, 1e-12);  // not clamped
}

TEST_F(LegIk, CosinesAndSinesAreThoseOfTheAngles) {
  // what the whole-body reference's COM iterations read instead of the angles
  std::mt19937 rng(23);
  std::vector<Eigen::Vector2d> cos_sin(static_cast<size_t>(tree().numJoints()));
  for (int trial = 0; trial < 200; ++trial) {
    lag::Configuration c = testing::randomConfiguration(tree(), rng, 0.3);
    for (const lag::LegChain& leg : legs_) {
      // out of reach too: the clamped knee and the leg pointed at the target
      const Eigen::Isometry3d X_WS =
          Eigen::Translation3d(Eigen::Vector3d(testing::randomVector(3, 0.05, rng))) *
          solePose(c, leg);
      const lag::LegIkTarget target = lag::legIkTarget(leg, X_WS);
      const lag::LegIkResult ik = lag::solveLegIk(tree(), leg, c.X_WB, target);
      lag::legJointCosSin(leg, c.X_WB, target, cos_sin);
      for (int k = 0; k < 6; ++k) {
        const Eigen::Vector2d& e = cos_sin[static_cast<size_t>(leg.joints[k])];
        EXPECT_NEAR(e.x(), std::cos(ik.q[k]), 1e-12) << "trial " << trial << " joint " << k;
        EXPECT_NEAR(e.y(), std::sin(ik.q[k]), 1e-12) << "trial " << trial << " joint " << k;
      }
    }
  }
}

TEST(LegIkGeometry, RejectsALegWhoseHipAxesDoNotMeet) {
  // a hand-built leg whose hip roll axis passes 1 cm below the hip yaw axis' pitch point
  const lag::SpatialInertia link{1.0, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity() * 1e-3};
  for (const double offset : {0.0, 0.01}) {
    lag::KinematicTree tree("base", link, true);
    int parent = 0;
    const Eigen::Vector3d axes[6] = {Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
                                     Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitY(),
                                     Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
    const Eigen::Vector3d points[6] = {{0, 0.1, -0.1}, {0, 0.1, -0.1 - offset}, {0, 0.1, -0.1},
                                       {0, 0.1, -0.4}, {0, 0.1, -0.7},          {0, 0.1, -0.7}};
    const auto names = lag::legJointNames("l_");
    for (int k = 0; k < 6; ++k) {
      Eigen::Isometry3d M = Eigen::Isometry3d::Identity();
      M.translation() = points[k];
      parent = tree.addBody("link" + std::to_string(k), parent, M, link);
      tree.addRevoluteJoint(parent, names[k], axes[k], points[k]);
    }
    tree.addSite("l_sole", parent, Eigen::Isometry3d(Eigen::Translation3d(0.04, 0, -0.1)));
    if (offset == 0.0) {
      const lag::LegChain leg = lag::LegChain::fromTree(tree, names, "l_sole");
      EXPECT_NEAR(leg.thigh_m, 0.3, 1e-12);
    } else {
      EXPECT_THROW(lag::LegChain::fromTree(tree, names, "l_sole"), std::invalid_argument);
    }
  }
}

}  // namespace
}  // namespace rh1
