// The whole-body reference (COM-matching pelvis, leg IK) checked with MuJoCo's own COM, and
// the support torques checked against MuJoCo's M·v̇ + bias with the contact wrenches applied.
#include <gtest/gtest.h>

#include <random>

#include "app/world/lag_model_adapter.hpp"
#include "app/world/robot_model.hpp"
#include "lag/planning/gait_planner.hpp"
#include "lag/model/motion_rates.hpp"
#include "lag/whole_body/plan_checks.hpp"
#include "lag/whole_body/support_torques.hpp"
#include "lag/whole_body/whole_body_reference.hpp"
#include "tests/lag/mujoco_models.hpp"

namespace rh1 {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

class WholeBody : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = testing::loadFloatingRh1();
    data_ = makeData(model_.get());
    robot_ = readRobotModel(model_.get(), "rh1.xml");
    lag_ = std::make_unique<LagModel>(buildLagModel(model_.get(), "rh1.xml"));
    home_ = lagConfiguration(*lag_, model_->key_qpos + robot_.home_key * model_->nq);
    params_.q_nominal = home_.q;  // arms and waist as in the home keyframe
    params_.arm_swing_rad_per_m = 0.5;
    solver_ = std::make_unique<lag::WholeBodyReferenceSolver>(
        tree(), lag::WholeBodyLayout::fromTree(tree()), params_);
  }
  const lag::KinematicTree& tree() const { return lag_->tree; }
  // MuJoCo at a lag configuration
  void mujocoAt(const lag::Configuration& c) {
    writeQpos(*lag_, c, data_->qpos);
    mj_kinematics(model_.get(), data_.get());
    mj_comPos(model_.get(), data_.get());
  }
  Eigen::Vector3d mujocoCom() const {
    return Eigen::Vector3d(data_->subtree_com + 3 * robot_.root_body);
  }
  // a straight walk of `steps` steps of lx from the feet 0.18 m apart, the COM over them
  static lag::WalkRequest straightWalk(int steps, double lx, double com_height_m) {
    lag::WalkRequest walk;
    walk.left0 = foot(0, 0.09, 0, 0);
    walk.right0 = foot(0, -0.09, 0, 0);
    walk.p_W_com0 = {0.0, 0.0, com_height_m};
    walk.steps.assign(static_cast<size_t>(steps), lag::StepParams{lx, 0.18, 0.0, 0.0, 0.0, 0.0});
    return walk;
  }
  static lag::FootPose foot(double x, double y, double z, double yaw_deg, double pitch_deg = 0) {
    lag::FootPose f;
    f.p_W = {x, y, z};
    f.rpy = {0.0, pitch_deg * kDeg, yaw_deg * kDeg};
    return f;
  }
  ModelPtr model_;
  DataPtr data_;
  RobotModel robot_;
  std::unique_ptr<LagModel> lag_;
  lag::Configuration home_;
  lag::WholeBodyParams params_;
  std::unique_ptr<lag::WholeBodyReferenceSolver> solver_;
};

TEST_F(WholeBody, ModelComMatchesThePlannedCom) {
  struct Case {
    Eigen::Vector3d com;
    lag::FootPose left, right;
  };
  // home: the soles' centres 0.045 m ahead of the ankles, the COM 0.0285 m behind them
  const std::vector<Case> cases = {
      {{0.0165, 0.0, 0.741}, foot(0.045, 0.09, 0, 0), foot(0.045, -0.09, 0, 0)},
      {{0.07, 0.02, 0.745}, foot(0.045, 0.09, 0, 0), foot(0.145, -0.09, 0, 0)},
      {{1.0, 0.5, 0.76}, foot(1.0, 0.6, 0.04, 30), foot(1.05, 0.42, 0.0, 20)},
      {{0.38, 0.0, 0.78}, foot(0.4, 0.09, 0.05, -5, 4), foot(0.4, -0.09, 0.05, -5, 4)},
  };
  for (size_t i = 0; i < cases.size(); ++i) {
    const Case& k = cases[i];
    const lag::WholeBodyReference ref = solver_->solve(k.com, k.left, k.right);
    EXPECT_TRUE(ref.converged) << "case " << i;
    EXPECT_TRUE(ref.left.reachable && ref.right.reachable) << "case " << i;
    EXPECT_EQ(ref.left.out_of_range, -1) << "case " << i;
    EXPECT_EQ(ref.right.out_of_range, -1) << "case " << i;
    // MuJoCo's COM of the reference, not lag's
    mujocoAt(ref.config);
    EXPECT_LT((mujocoCom() - k.com).norm(), 1e-4) << "case " << i;
    EXPECT_LT((ref.p_W_com - k.com).norm(), 1e-6) << "case " << i;
    // the soles where the plan puts them, the pelvis upright on the mean heading
    for (const auto& [site, pose] :
         {std::pair{robot_.sole_sites[0], k.left}, std::pair{robot_.sole_sites[1], k.right}}) {
      EXPECT_LT((Eigen::Vector3d(data_->site_xpos + 3 * site) - pose.p_W).norm(), 1e-9);
      const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(
          data_->site_xmat + 9 * site);
      EXPECT_LT((R - pose.R_W()).norm(), 1e-9);
    }
    const Eigen::Matrix3d R_WB = ref.config.X_WB.linear();
    EXPECT_NEAR(R_WB(2, 2), 1.0, 1e-12);
    EXPECT_NEAR(std::atan2(R_WB(1, 0), R_WB(0, 0)), 0.5 * (k.left.yaw() + k.right.yaw()), 1e-12);
  }
}

TEST_F(WholeBody, LeaningPelvisKeepsTheComAndSitsTheHipsBack) {
  // on a 10° ramp (toe-up feet), upright and leaning 12° forward about the heading's y
  const Eigen::Vector3d com(0.40, 0.0, 0.80);
  const lag::FootPose l = foot(0.41, 0.09, 0.05, 20, -10), r = foot(0.41, -0.09, 0.05, 20, -10);
  const lag::WholeBodyReference upright = solver_->solve(com, l, r);
  const lag::WholeBodyReference leaning = solver_->solve(com, l, r, 12 * kDeg);
  ASSERT_TRUE(leaning.converged);
  mujocoAt(leaning.config);
  EXPECT_LT((mujocoCom() - com).norm(), 1e-4);
  for (const auto& [site, pose] :
       {std::pair{robot_.sole_sites[0], l}, std::pair{robot_.sole_sites[1], r}})
    EXPECT_LT((Eigen::Vector3d(data_->site_xpos + 3 * site) - pose.p_W).norm(), 1e-9);
  // the pelvis is pitched by the lean in its heading frame
  const Eigen::Matrix3d R_expected =
      lag::rotationZ(20 * kDeg) *
      Eigen::AngleAxisd(12 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
  EXPECT_LT((leaning.config.X_WB.linear() - R_expected).norm(), 1e-12);
  // the upper body's mass went forward, so the pelvis sits back, and the stance ankles bend
  // less (pitch closer to 0 from the dorsiflexed side)
  const Eigen::Vector2d fwd(std::cos(20 * kDeg), std::sin(20 * kDeg));
  EXPECT_LT(
      (leaning.config.X_WB.translation() - upright.config.X_WB.translation()).head<2>().dot(fwd),
      -0.02);
  const int ankle = tree().requireJoint("l_ankle_pitch");
  EXPECT_GT(leaning.config.q[ankle], upright.config.q[ankle] + 2 * kDeg);
}

TEST_F(WholeBody, ArmsCounterSwingTheFeet) {
  const lag::WholeBodyReference ref =
      solver_->solve({0.05, 0.0, 0.72}, foot(0, 0.09, 0, 0), foot(0.1, -0.09, 0, 0));
  const int l = tree().requireJoint("l_shoulder_pitch"),
            r = tree().requireJoint("r_shoulder_pitch");
  // right foot ahead: left arm forward (negative pitch), right arm back
  EXPECT_NEAR(ref.config.q[l] - home_.q[l], -0.05, 1e-12);
  EXPECT_NEAR(ref.config.q[r] - home_.q[r], 0.05, 1e-12);
}

// MuJoCo's side of the support equation: M·v̇ + bias + damping·q̇ − Σ J_siteᵀ F
Eigen::VectorXd mujocoActuatorForces(const mjModel* m, mjData* d, const LagModel& lag,
                                     const RobotModel& robot, const lag::Configuration& c,
                                     const Eigen::VectorXd& v, const Eigen::VectorXd& vd,
                                     const lag::SupportDynamics& out) {
  writeQpos(lag, c, d->qpos);
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = v[i];
  mj_forward(m, d);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(m->nv, m->nv);
  mj_fullM(m, M.data(), d->qM);
  Eigen::VectorXd f = M * vd + Eigen::Map<const Eigen::VectorXd>(d->qfrc_bias, m->nv);
  for (int i = 0; i < m->nv; ++i) f[i] += m->dof_damping[i] * v[i];
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp(3, m->nv), jacr(3, m->nv);
  for (int s = 0; s < 2; ++s) {
    const lag::Vector6d& F = s == 0 ? out.F_left : out.F_right;
    mj_jacSite(m, d, jacp.data(), jacr.data(), robot.sole_sites[s]);
    f -= jacr.transpose() * F.head<3>() + jacp.transpose() * F.tail<3>();
  }
  return f;
}

TEST_F(WholeBody, SupportTorquesBalanceMujocosDynamicsWithTheContactWrenches) {
  std::mt19937 rng(31);
  const lag::FootSites feet = lag::FootSites::fromTree(tree());
  lag::SupportWorkspace ws;
  lag::SupportDynamics out;
  for (const lag::SupportPhase support :
       {lag::SupportPhase::kLeft, lag::SupportPhase::kRight, lag::SupportPhase::kDouble}) {
    for (int trial = 0; trial < 5; ++trial) {
      lag::Configuration c = home_;
      c.q += testing::randomVector(tree().numJoints(), 0.2, rng);
      const Eigen::VectorXd v = testing::randomVector(tree().nv(), 1.0, rng);
      const Eigen::VectorXd vd = testing::randomVector(tree().nv(), 3.0, rng);
      lag::feedForwardTorques(tree(), feet, c, v, vd, support, ws, out);
      const Eigen::VectorXd f =
          mujocoActuatorForces(model_.get(), data_.get(), *lag_, robot_, c, v, vd, out);
      // the base needs nothing from actuators; the joints need exactly τ
      EXPECT_LT(f.head<6>().cwiseAbs().maxCoeff(), 1e-8) << "trial " << trial;
      EXPECT_LT(testing::relativeError(f.tail(21), out.tau), 1e-9) << "trial " << trial;
      if (support == lag::SupportPhase::kLeft) {
        EXPECT_TRUE(out.F_right.isZero());
      }
      if (support == lag::SupportPhase::kRight) {
        EXPECT_TRUE(out.F_left.isZero());
      }
    }
  }
}

TEST_F(WholeBody, DoubleSupportFollowsTheCentreOfPressure) {
  const lag::FootSites feet = lag::FootSites::fromTree(tree());
  lag::SupportWorkspace ws;
  lag::SupportDynamics out;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(tree().nv());
  const double weight = tree().totalMass() * 9.81;
  // COM over the midpoint: half the weight on each foot
  lag::WholeBodyReference ref =
      solver_->solve({0.045, 0.0, 0.72}, foot(0, 0.09, 0, 0), foot(0, -0.09, 0, 0));
  lag::feedForwardTorques(tree(), feet, ref.config, zero, zero, lag::SupportPhase::kDouble, ws,
                          out);
  EXPECT_NEAR(out.right_share, 0.5, 1e-3);
  EXPECT_NEAR(out.F_left[5], 0.5 * weight, 0.01 * weight);
  EXPECT_NEAR(out.F_right[5], 0.5 * weight, 0.01 * weight);
  EXPECT_NEAR(out.F_left[5] + out.F_right[5], weight, 1e-9 * weight);
  // COM over the left sole centre: the left foot carries it all
  ref = solver_->solve({0.045, 0.09, 0.72}, foot(0, 0.09, 0, 0), foot(0, -0.09, 0, 0));
  lag::feedForwardTorques(tree(), feet, ref.config, zero, zero, lag::SupportPhase::kDouble, ws,
                          out);
  EXPECT_NEAR(out.right_share, 0.0, 1e-4);
  EXPECT_NEAR(out.F_left[5], weight, 1e-3 * weight);
  EXPECT_LT(out.F_right.norm(), 1e-3 * weight);
  // three quarters of the way to the right foot
  ref = solver_->solve({0.045, -0.045, 0.72}, foot(0, 0.09, 0, 0), foot(0, -0.09, 0, 0));
  lag::feedForwardTorques(tree(), feet, ref.config, zero, zero, lag::SupportPhase::kDouble, ws,
                          out);
  EXPECT_NEAR(out.right_share, 0.75, 1e-3);
}

// A planned walk end to end: planner → whole-body reference → support torques → plan checks.
TEST_F(WholeBody, PlannedWalkIsWithinTheRobotsLimits) {
  lag::GaitParams gait;
  gait.com_height_m = 0.76;
  gait.swing_height_m = 0.02;
  const std::vector<lag::GaitSample> plan =
      lag::planWalk(gait, straightWalk(4, 0.06, gait.com_height_m));

  std::vector<lag::Configuration> motion;
  std::vector<lag::SupportPhase> support;
  double worst_com_error = 0;
  for (const lag::GaitSample& s : plan) {
    const lag::WholeBodyReference ref = solver_->solve(s);
    ASSERT_TRUE(ref.converged) << "t = " << s.t_s;
    ASSERT_TRUE(ref.left.reachable && ref.right.reachable) << "t = " << s.t_s;
    worst_com_error = std::max(worst_com_error, ref.com_error_m);
    motion.push_back(ref.config);
    support.push_back(s.support);
  }
  EXPECT_LT(worst_com_error, 1e-6);
  const std::vector<lag::SupportDynamics> torques =
      lag::supportTorques(tree(), lag::FootSites::fromTree(tree()), motion, support, gait.dt_s);
  const lag::MotionRates rates = lag::motionRates(tree(), motion, gait.dt_s);

  std::vector<lag::PlannedJointSample> joints;
  for (size_t k = 0; k < plan.size(); ++k)
    joints.push_back({plan[k].t_s, plan[k].phase.step, motion[k].q,
                      rates.v[k].tail(tree().numJoints()), torques[k].tau});
  const lag::JointLimits limits = lagJointLimits(*lag_, robot_);
  const std::optional<lag::PlanViolation> violation = lag::checkJointLimits(joints, limits);
  EXPECT_FALSE(violation) << violation->message();
  const lag::SoleRectangle sole = soleRectangle(model_.get(), robot_, "rh1.xml");
  const std::optional<lag::PlanViolation> clash = lag::checkSwingFootClearance(plan, sole);
  EXPECT_FALSE(clash) << clash->message();

  // the support knee carries the body in single support (the paper's Fig. 5)
  const int knee = tree().requireJoint("l_knee_pitch");
  double peak = 0;
  for (const auto& t : torques) peak = std::max(peak, std::abs(t.tau[knee]));
  EXPECT_GT(peak, 10.0);
  EXPECT_LT(peak, limits.nominal_torque[knee]);
}

// The controller's tolerance, 1 nm, along a walk: the predicted first guess (the cubic through
// the last solutions) and Broyden's updates of the chord make most solves one iteration, and
// the pose found is the one a solver without history finds, to within the tolerance.
TEST_F(WholeBody, SmoothWalkSolvesInAboutOneIterationWithTheSamePose) {
  lag::GaitParams gait;
  gait.com_height_m = 0.76;
  gait.dt_s = 0.001;
  const std::vector<lag::GaitSample> plan =
      lag::planWalk(gait, straightWalk(6, 0.12, gait.com_height_m));

  params_.com_tolerance_m = 1e-9;
  lag::WholeBodyReferenceSolver along(tree(), lag::WholeBodyLayout::fromTree(tree()), params_);
  long iterations = 0;
  double worst_angle_gap = 0;
  for (size_t k = 0; k < plan.size(); ++k) {
    const lag::WholeBodyReference ref = along.solve(plan[k]);
    ASSERT_TRUE(ref.converged) << "t = " << plan[k].t_s;
    iterations += ref.iterations;
    if (k % 97 == 0) {  // a solver without history, now and then
      lag::WholeBodyReferenceSolver fresh(tree(), lag::WholeBodyLayout::fromTree(tree()), params_);
      const lag::WholeBodyReference alone = fresh.solve(plan[k]);
      ASSERT_TRUE(alone.converged);
      EXPECT_LT((alone.config.X_WB.translation() - ref.config.X_WB.translation()).norm(), 1e-8);
      worst_angle_gap = std::max(worst_angle_gap, (alone.config.q - ref.config.q).cwiseAbs().maxCoeff());
    }
  }
  const double mean = static_cast<double>(iterations) / static_cast<double>(plan.size());
  EXPECT_LT(mean, 1.2) << "iterations per solve";
  EXPECT_LT(worst_angle_gap, 1e-7);  // [rad]
}

}  // namespace
}  // namespace rh1
