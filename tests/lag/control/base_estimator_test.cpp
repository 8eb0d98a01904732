// The base estimator on the Rh-1 read from the MJCF: its COM velocity is the supporting soles'
// own kinematics, not the drift of an anchor that moves from one sole to the other.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "lag/control/base_estimator.hpp"
#include "lag/whole_body/support_torques.hpp"
#include "tests/lag/mujoco_models.hpp"

namespace rh1::testing {
namespace {

constexpr double kDt = 0.001;

struct Rh1 : FloatingRh1 {
  lag::FootSites feet = lag::FootSites::fromTree(lag.tree);
};

// the soles' poses with the base at the origin, level: where they stand if the plan is right
std::pair<lag::FootPose, lag::FootPose> solesOf(const Rh1& m, const lag::Configuration& c) {
  lag::Configuration at_origin = c;
  at_origin.X_WB = Eigen::Isometry3d::Identity();
  lag::TreeKinematics kin;
  lag::forwardKinematics(m.lag.tree, at_origin, kin, false);
  lag::FootPose left, right;
  left.p_W = lag::framePose(kin, m.lag.tree.site(m.feet.left).frame).translation();
  right.p_W = lag::framePose(kin, m.lag.tree.site(m.feet.right).frame).translation();
  return {left, right};
}

TEST(BaseEstimator, AStillRobotKeepsNoVelocityWhileItsWeightMovesOntoASoleThePlanHasElsewhere) {
  const Rh1 m;
  lag::BaseEstimator estimator(m.lag.tree, m.lag.tree.requireBody("torso"), m.feet.left,
                               m.feet.right, kDt);
  auto [left, right] = solesOf(m, m.home);
  // the left foot stands 2 cm further out than the plan has it, as one that touched down early
  // short of a landing the stepping then moved on
  left.p_W.y() += 0.02;
  const Eigen::Matrix3d level = Eigen::Matrix3d::Identity();
  const lag::BaseEstimate first =
      estimator.update(m.home.q, level, left, right, lag::SupportPhase::kRight);
  // a 0.1 s double support: the weight moves from the right sole to the left one
  const int ticks = 100;
  double peak_speed = 0.0;
  for (int k = 1; k <= ticks; ++k) {
    const double right_share = 1.0 - static_cast<double>(k) / ticks;
    const lag::BaseEstimate& e = estimator.update(m.home.q, level, left, right,
                                                  lag::SupportPhase::kDouble, right_share);
    peak_speed = std::max(peak_speed, e.v_W_com.norm());
  }
  // the position follows the anchor over (the plan's frame is the left sole's now) ...
  EXPECT_NEAR(estimator.estimate().p_W_com.y() - first.p_W_com.y(), 0.02, 1e-9);
  // ... but nothing moved: the 0.2 m/s a difference of positions would make is not there
  EXPECT_LT(peak_speed, 1e-9);
}

TEST(BaseEstimator, ItsVelocityIsTheStanceLegsKinematics) {
  const Rh1 m;
  lag::BaseEstimator estimator(m.lag.tree, m.lag.tree.requireBody("torso"), m.feet.left,
                               m.feet.right, kDt);
  const auto [left, right] = solesOf(m, m.home);
  // the hips roll the body sideways over the left foot at a steady rate
  const int hip_roll = m.lag.tree.jointIndex("l_hip_roll");
  const double rate = 0.2;  // [rad/s]
  auto at = [&](int k) {
    lag::Configuration c = m.home;
    c.q[hip_roll] += rate * k * kDt;
    return c;
  };
  const int ticks = 300;  // ten times the 30 Hz low-pass's time constant
  for (int k = 0; k <= ticks; ++k)
    estimator.update(at(k).q, Eigen::Matrix3d::Identity(), left, right, lag::SupportPhase::kLeft);
  // the COM's velocity over the left sole held still, by a central difference of the model
  auto comOverLeftSole = [&](int k) {
    lag::Configuration c = at(k);
    c.X_WB = Eigen::Isometry3d::Identity();
    lag::TreeKinematics kin;
    lag::forwardKinematics(m.lag.tree, c, kin, false);
    return Eigen::Vector3d(lag::centerOfMass(m.lag.tree, kin) -
                           lag::framePose(kin, m.lag.tree.site(m.feet.left).frame).translation());
  };
  const Eigen::Vector3d expected = (comOverLeftSole(ticks + 1) - comOverLeftSole(ticks - 1)) / (2 * kDt);
  ASSERT_GT(expected.norm(), 0.01);
  EXPECT_LT((estimator.estimate().v_W_com - expected).norm(), 0.01 * expected.norm());
}

}  // namespace
}  // namespace rh1::testing
