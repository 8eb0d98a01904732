// lag's forward kinematics and Jacobians on SE(3) against MuJoCo's, on the Rh-1.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include <Eigen/Geometry>

#include "app/world/lag_model_adapter.hpp"
#include "lag/model/kinematic_tree.hpp"
#include "lag/model/leg_ik.hpp"
#include "lag/model/moving_part_com.hpp"
#include "lag/math/se3.hpp"
#include "tests/lag/mujoco_models.hpp"

namespace rh1 {
namespace {

using testing::loadFloatingRh1;
using testing::randomConfiguration;
using testing::randomVector;

constexpr double kTol = 1e-9;

Eigen::Isometry3d mjPose(const double* pos, const double* mat) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(mat);
  X.translation() = Eigen::Vector3d(pos[0], pos[1], pos[2]);
  return X;
}

class LagKinematics : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = loadFloatingRh1();
    data_ = makeData(model_.get());
    lag_ = std::make_unique<LagModel>(buildLagModel(model_.get(), "rh1.xml"));
  }
  // MuJoCo at the same configuration: poses, and what mj_jac* read (cdof, subtree COMs)
  void mujocoAt(const lag::Configuration& c) {
    writeQpos(*lag_, c, data_->qpos);
    mj_kinematics(model_.get(), data_.get());
    mj_comPos(model_.get(), data_.get());
  }
  ModelPtr model_;
  DataPtr data_;
  std::unique_ptr<LagModel> lag_;
};

TEST_F(LagKinematics, TreeHasTheWholeRobot) {
  const lag::KinematicTree& t = lag_->tree;
  EXPECT_TRUE(t.floating());
  EXPECT_EQ(t.numJoints(), 21);
  EXPECT_EQ(t.nv(), model_->nv);
  EXPECT_EQ(t.numBodies(), model_->nbody - 1);
  EXPECT_NEAR(t.totalMass(), mj_getTotalmass(model_.get()), 1e-12);
  for (int j = 0; j < t.numJoints(); ++j) EXPECT_EQ(lag_->dof_adr[j], t.dof(j)) << t.joint(j).name;
  EXPECT_GE(t.siteIndex("l_sole"), 0);
  EXPECT_GE(t.siteIndex("r_sole"), 0);
}

TEST_F(LagKinematics, ForwardKinematicsMatchesMujocoBodiesAndSites) {
  std::mt19937 rng(1);
  lag::TreeKinematics kin;
  for (int trial = 0; trial < 100; ++trial) {
    // beyond the ranges too: the product of exponentials holds for any angle
    const lag::Configuration c = randomConfiguration(lag_->tree, rng, 0.5);
    lag::forwardKinematics(lag_->tree, c, kin);
    mujocoAt(c);
    for (int i = 0; i < lag_->tree.numBodies(); ++i) {
      const int b = lag_->mj_body[i];
      const Eigen::Isometry3d X = mjPose(data_->xpos + 3 * b, data_->xmat + 9 * b);
      ASSERT_LT((kin.X_WL[i].translation() - X.translation()).norm(), kTol)
          << lag_->tree.body(i).name << " trial " << trial;
      ASSERT_LT((kin.X_WL[i].linear() - X.linear()).norm(), kTol) << lag_->tree.body(i).name;
    }
    for (int k = 0; k < lag_->tree.numSites(); ++k) {
      const int s = lag_->mj_site[k];
      const Eigen::Isometry3d X = mjPose(data_->site_xpos + 3 * s, data_->site_xmat + 9 * s);
      const Eigen::Isometry3d X_WF = lag::framePose(kin, lag_->tree.site(k).frame);
      ASSERT_LT((X_WF.translation() - X.translation()).norm(), kTol) << lag_->tree.site(k).name;
      ASSERT_LT((X_WF.linear() - X.linear()).norm(), kTol) << lag_->tree.site(k).name;
    }
  }
}

TEST_F(LagKinematics, WorldAlignedJacobianMatchesMjJacBodyAndMjJacSite) {
  std::mt19937 rng(2);
  lag::TreeKinematics kin;
  lag::Jacobian J;
  const int nv = model_->nv;
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp(3, nv), jacr(3, nv);
  for (int trial = 0; trial < 20; ++trial) {
    const lag::Configuration c = randomConfiguration(lag_->tree, rng);
    lag::forwardKinematics(lag_->tree, c, kin);
    mujocoAt(c);
    for (int i = 0; i < lag_->tree.numBodies(); ++i) {
      lag::worldAlignedJacobian(lag_->tree, kin, {i, Eigen::Isometry3d::Identity()}, J);
      mj_jacBody(model_.get(), data_.get(), jacp.data(), jacr.data(), lag_->mj_body[i]);
      ASSERT_LT((J.topRows<3>() - jacr).cwiseAbs().maxCoeff(), kTol) << lag_->tree.body(i).name;
      ASSERT_LT((J.bottomRows<3>() - jacp).cwiseAbs().maxCoeff(), kTol) << lag_->tree.body(i).name;
    }
    for (int k = 0; k < lag_->tree.numSites(); ++k) {
      lag::worldAlignedJacobian(lag_->tree, kin, lag_->tree.site(k).frame, J);
      mj_jacSite(model_.get(), data_.get(), jacp.data(), jacr.data(), lag_->mj_site[k]);
      ASSERT_LT((J.topRows<3>() - jacr).cwiseAbs().maxCoeff(), kTol) << lag_->tree.site(k).name;
      ASSERT_LT((J.bottomRows<3>() - jacp).cwiseAbs().maxCoeff(), kTol) << lag_->tree.site(k).name;
    }
  }
}

TEST_F(LagKinematics, MovingPartComEqualsTheFullKinematicsCom) {
  // the whole-body reference's COM: legs and base moving, the rest posed once
  const lag::KinematicTree& tree = lag_->tree;
  std::vector<int> legs;
  for (const char* side : {"l_", "r_"})
    for (const std::string& name : lag::legJointNames(side))
      legs.push_back(tree.requireJoint(name));
  lag::MovingPartCom com(tree, legs);
  std::mt19937 rng(6);
  lag::TreeKinematics kin;
  for (int posture = 0; posture < 10; ++posture) {
    const lag::Configuration still = randomConfiguration(tree, rng, 0.5);
    com.setPosture(still.q);
    for (int trial = 0; trial < 10; ++trial) {
      // new base pose and leg angles, the other joints as posed
      lag::Configuration c = randomConfiguration(tree, rng, 0.5);
      for (int j = 0; j < tree.numJoints(); ++j)
        if (std::find(legs.begin(), legs.end(), j) == legs.end()) c.q[j] = still.q[j];
      lag::forwardKinematics(tree, c, kin, /*with_screws=*/false);
      EXPECT_LT((com.at(c.X_WB, c.q) - lag::centerOfMass(tree, kin)).norm(), 1e-12)
          << "posture " << posture << " trial " << trial;
    }
  }
  // a new posture that moves one still joint only: the others' cached poses stay right
  lag::Configuration c = randomConfiguration(tree, rng, 0.5);
  com.setPosture(c.q);
  c.q[tree.requireJoint("l_shoulder_pitch")] += 0.3;
  com.setPosture(c.q);
  lag::forwardKinematics(tree, c, kin, /*with_screws=*/false);
  EXPECT_LT((com.at(c.X_WB, c.q) - lag::centerOfMass(tree, kin)).norm(), 1e-12);
  // a fixed base stays where the tree welds it, whatever X_WB says
  const ModelPtr fixed_model = testing::loadFixedBaseRh1();
  const LagModel fixed = buildLagModel(fixed_model.get(), "rh1.xml");
  lag::MovingPartCom fixed_com(fixed.tree, {0, 1, 2});
  const lag::Configuration f = randomConfiguration(fixed.tree, rng);
  fixed_com.setPosture(f.q);
  lag::forwardKinematics(fixed.tree, f, kin, /*with_screws=*/false);
  EXPECT_LT((fixed_com.at(f.X_WB, f.q) - lag::centerOfMass(fixed.tree, kin)).norm(), 1e-12);
  EXPECT_THROW(lag::MovingPartCom(tree, {tree.numJoints()}), std::invalid_argument);
}

// the configuration moved by h along generalized velocity direction e_k (base: translation in
// world axes, rotation about base axes, as v is defined)
lag::Configuration displaced(const lag::KinematicTree& tree, const lag::Configuration& c, int k,
                             double h) {
  lag::Configuration d = c;
  if (tree.floating() && k < 3) {
    d.X_WB.translation()[k] += h;
  } else if (tree.floating() && k < 6) {
    d.X_WB.linear() = c.X_WB.linear() * lag::expRotation(Eigen::Vector3d::Unit(k - 3), h);
  } else {
    d.q[k - tree.baseDofs()] += h;
  }
  return d;
}

TEST_F(LagKinematics, BodyAndSpatialJacobiansAreDerivativesOfForwardKinematics) {
  std::mt19937 rng(3);
  const lag::KinematicTree& tree = lag_->tree;
  lag::TreeKinematics kin, kp, km;
  lag::Jacobian Jb, Js;
  const double h = std::cbrt(std::numeric_limits<double>::epsilon());  // central differences
  const double tol = std::sqrt(std::numeric_limits<double>::epsilon());
  for (int trial = 0; trial < 5; ++trial) {
    const lag::Configuration c = randomConfiguration(tree, rng);
    lag::forwardKinematics(tree, c, kin);
    for (const int site :
         {tree.requireSite("l_sole"), tree.requireSite("r_ft"), tree.requireSite("imu")}) {
      const lag::Frame& f = tree.site(site).frame;
      lag::bodyJacobian(tree, kin, f, Jb);
      lag::spatialJacobian(tree, kin, f.body, Js);
      const Eigen::Isometry3d X = lag::framePose(kin, f);
      // the spatial twist is the body twist carried to the world: V_s = Ad_X V_b
      EXPECT_LT((Js - lag::adjoint(X) * Jb).cwiseAbs().maxCoeff(), 1e-12);
      for (int k = 0; k < tree.nv(); ++k) {
        lag::forwardKinematics(tree, displaced(tree, c, k, h), kp);
        lag::forwardKinematics(tree, displaced(tree, c, k, -h), km);
        const Eigen::Isometry3d Xp = lag::framePose(kp, f), Xm = lag::framePose(km, f);
        // body twist: X⁻¹·dX, to second order in h
        lag::Vector6d Vb;
        Vb.head<3>() = lag::logRotation(Xm.linear().transpose() * Xp.linear()) / (2 * h);
        Vb.tail<3>() = X.linear().transpose() * (Xp.translation() - Xm.translation()) / (2 * h);
        EXPECT_LT((Vb - Jb.col(k)).cwiseAbs().maxCoeff(), tol * (1 + Jb.col(k).norm()))
            << tree.site(site).name << " column " << k;
      }
    }
  }
}

TEST(LagScrews, ProductOfExponentialsOfALegEqualsTheTree) {
  // the tree's recursion against the textbook formula along one chain
  const ModelPtr m = loadFloatingRh1();
  const LagModel lag = buildLagModel(m.get(), "rh1.xml");
  const lag::KinematicTree& tree = lag.tree;
  std::mt19937 rng(4);
  const lag::Configuration c = randomConfiguration(tree, rng);
  lag::TreeKinematics kin;
  lag::forwardKinematics(tree, c, kin);
  const int foot = tree.requireBody("r_foot");
  std::vector<lag::Vector6d> S;
  std::vector<double> theta;
  for (int b = foot; b > 0; b = tree.body(b).parent) {
    S.insert(S.begin(), tree.joint(tree.body(b).joint).S_B);
    theta.insert(theta.begin(), c.q[tree.body(b).joint]);
  }
  const Eigen::Isometry3d X =
      c.X_WB * lag::productOfExponentials(S, Eigen::Map<Eigen::VectorXd>(theta.data(), 6),
                                          tree.body(foot).M_BL);
  EXPECT_LT((X.matrix() - kin.X_WL[foot].matrix()).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(LagScrews, ExpOfTwistIsTheFlowOfItsScrew) {
  // a turn about the line through p along ω moves p nowhere and rotates about ω
  const Eigen::Vector3d w = Eigen::Vector3d(1, 2, -0.5).normalized(), p(0.3, -0.2, 0.7);
  lag::Vector6d S;
  S << w, p.cross(w);
  const Eigen::Isometry3d X = lag::expTwist(S, 0.8);
  EXPECT_LT((X * p - p).norm(), 1e-15);
  EXPECT_LT((X.linear() - Eigen::AngleAxisd(0.8, w).toRotationMatrix()).norm(), 1e-15);
  EXPECT_LT((lag::logRotation(X.linear()) - 0.8 * w).norm(), 1e-14);
  // prismatic: a pure translation
  lag::Vector6d T;
  T << 0, 0, 0, 0, 1, 0;
  EXPECT_LT((lag::expTwist(T, 0.25).translation() - Eigen::Vector3d(0, 0.25, 0)).norm(), 1e-15);
  // the adjoint against its definition [Ad_X V] = X [V] X⁻¹
  const lag::Vector6d V = (lag::Vector6d() << 0.1, -0.3, 0.2, 1.0, 0.5, -2.0).finished();
  Eigen::Matrix4d hat = Eigen::Matrix4d::Zero();
  hat.topLeftCorner<3, 3>() = lag::skew(V.head<3>());
  hat.topRightCorner<3, 1>() = V.tail<3>();
  const Eigen::Matrix4d conj = X.matrix() * hat * X.inverse().matrix();
  const lag::Vector6d AdV = lag::adjoint(X) * V;
  EXPECT_LT((lag::skew(AdV.head<3>()) - conj.topLeftCorner<3, 3>()).norm(), 1e-14);
  EXPECT_LT((AdV.tail<3>() - conj.topRightCorner<3, 1>()).norm(), 1e-14);
  EXPECT_LT((lag::transformTwist(X, V) - AdV).norm(), 1e-14);
  EXPECT_LT((lag::transformTwistInverse(X, AdV) - V).norm(), 1e-14);
}

TEST(LagScrews, WrittenOutProductsEqualEigens) {
  // the kinematics' inline products against Eigen's Isometry3d arithmetic
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto randomPose = [&] {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    X.translation() = Eigen::Vector3d(u(rng), u(rng), u(rng));
    return X;
  };
  for (int trial = 0; trial < 100; ++trial) {
    const Eigen::Isometry3d A = randomPose(), B = randomPose();
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    EXPECT_LT((lag::compose(A, B).matrix() - (A * B).matrix()).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT(
        (lag::composeInverse(A, B).matrix() - (A.inverse() * B).matrix()).cwiseAbs().maxCoeff(),
        1e-15);
    EXPECT_LT((lag::transformPoint(A, p) - A * p).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((lag::rotate(A, p) - A.linear() * p).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((lag::rotateBack(A, p) - A.linear().transpose() * p).cwiseAbs().maxCoeff(), 1e-15);
    // a joint's prepared motion M·exp([S]θ) against the exponential, for any axis and angle
    const Eigen::Vector3d w = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    lag::Vector6d S;
    S << w, Eigen::Vector3d(u(rng), u(rng), u(rng)).cross(w);  // a turn about a line
    const double theta = 4.0 * u(rng);
    EXPECT_LT((lag::RevoluteMotion(S, A)(theta).matrix() - (A * lag::expTwist(S, theta)).matrix())
                  .cwiseAbs()
                  .maxCoeff(),
              1e-14);
    EXPECT_EQ(lag::RevoluteMotion(S, A)(theta).matrix().row(3), Eigen::RowVector4d(0, 0, 0, 1));
    EXPECT_EQ(lag::RevoluteMotion(S, A).at(std::cos(theta), std::sin(theta)).matrix(),
              lag::RevoluteMotion(S, A)(theta).matrix());
    S.tail<3>() += 0.1 * w;  // a screw with pitch is no joint's turn
    EXPECT_THROW(lag::RevoluteMotion{S}, std::invalid_argument);
    // the last row stays (0 0 0 1): these are still rigid motions
    EXPECT_EQ(lag::compose(A, B).matrix().row(3), Eigen::RowVector4d(0, 0, 0, 1));
    EXPECT_EQ(lag::composeInverse(A, B).matrix().row(3), Eigen::RowVector4d(0, 0, 0, 1));
  }
}

}  // namespace
}  // namespace rh1
