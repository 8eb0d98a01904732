// Plan checks that must fail: a joint beyond its range, too fast, too strong, and a swing
// foot passing 5 mm from the support foot — each must name the right joint, foot and step.
#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "app/world/lag_model_adapter.hpp"
#include "app/world/robot_model.hpp"
#include "lag/whole_body/plan_checks.hpp"
#include "tests/lag/mujoco_models.hpp"

namespace rh1 {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

class PlanChecks : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = testing::loadFloatingRh1();
    robot_ = readRobotModel(model_.get(), "rh1.xml");
    lag_ = std::make_unique<LagModel>(buildLagModel(model_.get(), "rh1.xml"));
    limits_ = lagJointLimits(*lag_, robot_);
    sole_ = soleRectangle(model_.get(), robot_, "rh1.xml");
    // 4 steps of 0.8 s at 10 ms: the home posture, still, with small torques
    const lag::Configuration home =
        lagConfiguration(*lag_, model_->key_qpos + robot_.home_key * model_->nq);
    for (int k = 0; k < 320; ++k)
      plan_.push_back({k * 0.01, 1 + k / 80, home.q, Eigen::VectorXd::Zero(21),
                       Eigen::VectorXd::Constant(21, 1.0)});
  }
  int joint(const std::string& name) const { return lag_->tree.requireJoint(name); }
  ModelPtr model_;
  RobotModel robot_;
  std::unique_ptr<LagModel> lag_;
  lag::JointLimits limits_;
  lag::SoleRectangle sole_;
  std::vector<lag::PlannedJointSample> plan_;
};

TEST_F(PlanChecks, LimitsComeFromTheModel) {
  const int knee = joint("r_knee_pitch");
  EXPECT_NEAR(limits_.hi[knee], 100 * kDeg, 1e-12);
  EXPECT_NEAR(limits_.nominal_torque[knee], 70.4, 1e-12);
  EXPECT_NEAR(limits_.max_speed[knee], 5.236, 1e-12);
  EXPECT_NEAR(sole_.half_length_m, 0.11, 1e-12);
  EXPECT_NEAR(sole_.half_width_m, 0.065, 1e-12);
  EXPECT_LT(sole_.offset_m.norm(), 1e-12);
}

TEST_F(PlanChecks, AStillPlanPasses) {
  EXPECT_FALSE(lag::checkJointLimits(plan_, limits_));
}

TEST_F(PlanChecks, NamesTheJointBeyondItsRange) {
  // the right knee overbends from t = 2.0 s (step 3) on
  for (size_t k = 200; k < plan_.size(); ++k) plan_[k].q[joint("r_knee_pitch")] = 105 * kDeg;
  const auto v = lag::checkJointLimits(plan_, limits_);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->kind, lag::PlanViolation::Kind::kRange);
  EXPECT_EQ(v->what, "r_knee_pitch");
  EXPECT_EQ(v->step, 3);
  EXPECT_NEAR(v->t_s, 2.0, 1e-12);
  EXPECT_NEAR(v->value, 105 * kDeg, 1e-12);
  EXPECT_NEAR(v->limit, 100 * kDeg, 1e-12);
  EXPECT_NE(v->message().find("r_knee_pitch at step 3"), std::string::npos) << v->message();
}

TEST_F(PlanChecks, NamesTheJointThatMovesTooFast) {
  plan_[130].qd[joint("l_hip_pitch")] = -5.5;  // limit 5 rad/s
  plan_[250].qd[joint("r_ankle_roll")] = 9.0;  // later: not the first
  const auto v = lag::checkJointLimits(plan_, limits_);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->kind, lag::PlanViolation::Kind::kSpeed);
  EXPECT_EQ(v->what, "l_hip_pitch");
  EXPECT_EQ(v->step, 2);
  EXPECT_NEAR(v->value, -5.5, 1e-12);
  EXPECT_NEAR(v->limit, 5.0, 1e-12);
  // the faster one later is the worst: named after the first (9 / 5.236 > 5.5 / 5)
  ASSERT_TRUE(v->has_worst);
  EXPECT_EQ(v->worst_what, "r_ankle_roll");
  EXPECT_EQ(v->worst_step, 4);
  EXPECT_NEAR(v->worst_t_s, 2.5, 1e-12);
  EXPECT_NEAR(v->worst_value, 9.0, 1e-12);
  EXPECT_NE(v->message().find("; at worst r_ankle_roll at step 4, t = 2.5 s: 9 beyond"),
            std::string::npos)
      << v->message();
}

// A hair past the bound first, far past it later: the refusal gives both. Alone (the first is
// the worst) it gives the first only.
TEST_F(PlanChecks, ARangeBrokenByAHairFirstAndFarLaterGivesTheWorstToo) {
  const int ankle = joint("r_ankle_pitch");
  plan_[100].q[ankle] = limits_.lo[ankle] - 0.0001;
  const auto alone = lag::checkJointLimits(plan_, limits_);
  ASSERT_TRUE(alone);
  EXPECT_FALSE(alone->has_worst);
  EXPECT_EQ(alone->message().find("at worst"), std::string::npos) << alone->message();
  for (size_t k = 150; k < 160; ++k) plan_[k].q[ankle] = limits_.lo[ankle] - 0.05 * (k - 149);
  const auto v = lag::checkJointLimits(plan_, limits_);
  ASSERT_TRUE(v);
  EXPECT_NEAR(v->t_s, 1.0, 1e-12);
  ASSERT_TRUE(v->has_worst);
  EXPECT_EQ(v->worst_what, "r_ankle_pitch");
  EXPECT_NEAR(v->worst_t_s, 1.59, 1e-12);
  EXPECT_NEAR(v->worst_value, limits_.lo[ankle] - 0.5, 1e-12);
  EXPECT_NEAR(v->worst_limit, limits_.lo[ankle], 1e-12);
}

TEST_F(PlanChecks, NamesTheJointAboveItsNominalTorque) {
  plan_[75].tau[joint("l_ankle_roll")] = 18.0;  // nominal 17.6 N·m
  const auto v = lag::checkJointLimits(plan_, limits_);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->kind, lag::PlanViolation::Kind::kTorque);
  EXPECT_EQ(v->what, "l_ankle_roll");
  EXPECT_EQ(v->step, 1);
  EXPECT_NEAR(v->t_s, 0.75, 1e-12);
}

TEST_F(PlanChecks, PeakUsageNamesTheNearestBoundAndTheHighestRatios) {
  plan_[40].q[joint("l_ankle_pitch")] = -24.5 * kDeg;  // 0.5 deg inside its -25 deg
  plan_[90].qd[joint("r_knee_pitch")] = -4.0;          // 0.764 of 5.236
  plan_[150].tau[joint("l_ankle_roll")] = 15.0;        // 0.852 of 17.6
  const lag::PeakUsage u = lag::peakUsage(plan_, limits_);
  EXPECT_EQ(u.range.what, "l_ankle_pitch");
  EXPECT_NEAR(u.range_margin_rad, 0.5 * kDeg, 1e-12);
  EXPECT_NEAR(u.range.limit, -25 * kDeg, 1e-12);
  EXPECT_NEAR(u.range.t_s, 0.40, 1e-12);
  EXPECT_EQ(u.speed.what, "r_knee_pitch");
  EXPECT_NEAR(u.speed_ratio, 4.0 / 5.236, 1e-12);
  EXPECT_NEAR(u.speed.value, -4.0, 1e-12);
  EXPECT_EQ(u.torque.what, "l_ankle_roll");
  EXPECT_NEAR(u.torque_ratio, 15.0 / 17.6, 1e-12);
  EXPECT_TRUE(u.has_torque);
  // past a bound: a negative margin
  plan_[200].q[joint("r_knee_pitch")] = 101 * kDeg;
  EXPECT_NEAR(lag::peakUsage(plan_, limits_).range_margin_rad, -1 * kDeg, 1e-12);
}

lag::GaitSample sample(double t, int step, lag::SupportPhase support, const lag::FootPose& l,
                       const lag::FootPose& r) {
  lag::GaitSample s;
  s.t_s = t;
  s.phase.step = step;
  s.support = support;
  s.left.pose = l;
  s.right.pose = r;
  return s;
}

TEST_F(PlanChecks, SwingFootPassingFiveMillimetresFromTheSupportFootFails) {
  lag::FootPose left, right;
  left.p_W = {0.0, 0.09, 0.0};
  std::vector<lag::GaitSample> plan;
  // the right foot swings from behind to ahead; at mid swing its inner edge passes
  // 5 mm from the left sole's (sole width 0.13 m: centres 0.135 m apart)
  for (int k = 0; k <= 10; ++k) {
    right.p_W = {-0.1 + 0.02 * k, k == 5 ? 0.09 - 0.135 : 0.09 - 0.18, 0.02};
    plan.push_back(sample(1.0 + 0.05 * k, 2, lag::SupportPhase::kLeft, left, right));
  }
  const auto v = lag::checkSwingFootClearance(plan, sole_, 0.01);
  ASSERT_TRUE(v);
  EXPECT_EQ(v->kind, lag::PlanViolation::Kind::kFootClearance);
  EXPECT_EQ(v->what, "r_sole");
  EXPECT_EQ(v->step, 2);
  EXPECT_NEAR(v->t_s, 1.25, 1e-12);
  EXPECT_NEAR(v->value, 0.005, 1e-12);
  // with the feet 5 cm apart all along, it passes; in double support nothing is checked
  for (auto& s : plan) s.right.pose.p_W.y() = 0.09 - 0.18;
  EXPECT_FALSE(lag::checkSwingFootClearance(plan, sole_, 0.01));
  plan[5].right.pose.p_W.y() = 0.09;
  plan[5].support = lag::SupportPhase::kDouble;
  EXPECT_FALSE(lag::checkSwingFootClearance(plan, sole_, 0.01));
}

// Corners meeting diagonally: the soles' centres are farther apart than a sole's length and
// width, and only their corners' own distance (5 mm) finds the clash.
TEST_F(PlanChecks, SoleCornersPassingFiveMillimetresDiagonallyFail) {
  const double l = sole_.half_length_m, w = sole_.half_width_m, r = std::hypot(l, w);
  lag::FootPose left, right;
  left.p_W = {0.0, 0.0, 0.0};
  right.p_W = {2 * l + 0.005 * l / r, -(2 * w + 0.005 * w / r), 0.02};
  std::vector<lag::GaitSample> plan{sample(1.0, 4, lag::SupportPhase::kLeft, left, right)};
  const auto v = lag::checkSwingFootClearance(plan, sole_, 0.01);
  ASSERT_TRUE(v);
  EXPECT_NEAR(v->value, 0.005, 1e-12);
  EXPECT_FALSE(lag::checkSwingFootClearance(plan, sole_, 0.004));
}

// A 10 cm riser at x = 0.3: a sole turning about its toe, lifted 2.5 cm short of the riser,
// that moves while it rises, and the same swing rising to 13 cm before it moves.
TEST_F(PlanChecks, SwingSoleMeetingARiserIsFoundAndOneClearingItIsNot) {
  const lag::GroundHeight stairs = [](double x, double) { return x >= 0.3 ? 0.1 : 0.0; };
  lag::FootPose left, right;
  left.p_W = {0.3, 0.09, 0.1};
  const double toe = sole_.half_length_m + sole_.offset_m.x();  // sole origin to toe tip
  auto swing = [&](double lift_before_moving) {
    std::vector<lag::GaitSample> plan;
    for (int k = 0; k <= 20; ++k) {
      const double s = k / 20.0, pitch = 25 * kDeg * std::sin(180 * kDeg * s);
      const double z = 0.13 * std::min(1.0, s / 0.6);  // the toe's height
      const double move = std::clamp((s - lift_before_moving) / (1 - lift_before_moving), 0.0, 1.0);
      right.p_W = {0.3 - 0.025 - toe + 0.1 * move, -0.09, z + toe * std::sin(pitch)};
      right.rpy = {0.0, pitch, 0.0};
      plan.push_back(sample(2.0 + 0.05 * k, 3, lag::SupportPhase::kLeft, left, right));
    }
    return plan;
  };
  const std::vector<lag::GaitSample> stub = swing(0.0);
  const lag::TerrainClearance worst = lag::swingTerrainClearance(stub, sole_, stairs);
  const auto& v = worst.first_violation;
  ASSERT_TRUE(v);
  EXPECT_EQ(v->kind, lag::PlanViolation::Kind::kTerrainClearance);
  EXPECT_EQ(v->what, "r_sole");
  EXPECT_EQ(v->step, 3);
  EXPECT_LT(v->value, -0.002);
  EXPECT_LE(worst.clearance_m, v->value);  // the worst comes at or after the first
  EXPECT_LT(worst.clearance_m, -0.01);
  EXPECT_GE(worst.point_W.x(), 0.3);  // in front of the riser, below the tread's top
  EXPECT_LT(worst.point_W.z(), 0.1);

  const std::vector<lag::GaitSample> lifted = swing(0.6);
  EXPECT_FALSE(lag::swingTerrainClearance(lifted, sole_, stairs).first_violation);
  EXPECT_GT(lag::swingTerrainClearance(lifted, sole_, stairs).clearance_m, -0.002);
  // the support foot, and double support, are not checked
  std::vector<lag::GaitSample> standing = stub;
  for (auto& s : standing) s.support = lag::SupportPhase::kDouble;
  EXPECT_FALSE(lag::swingTerrainClearance(standing, sole_, stairs).first_violation);
  EXPECT_EQ(lag::swingTerrainClearance(standing, sole_, stairs).clearance_m, 1e300);
}

// The ground's ceiling lets the scan skip ticks that cannot set the worst clearance or
// strike the ground: the result is the same to the bit, for fewer height queries. Over the
// whole riser swing (the stub strikes it, the lifted one clears it), and with a ceiling that
// says nothing (+infinity).
TEST_F(PlanChecks, TerrainClearanceWithACeilingIsTheSameForFewerQueries) {
  int queries = 0;
  const lag::GroundHeight stairs = [&](double x, double) {
    ++queries;
    return x >= 0.3 ? 0.1 : 0.0;
  };
  const lag::GroundCeiling exact = [](double, double x_max, double, double) {
    return x_max >= 0.3 ? 0.1 : 0.0;
  };
  const lag::GroundCeiling unknown = [](double, double, double, double) { return 1e300; };
  lag::FootPose left, right;
  left.p_W = {0.3, 0.09, 0.1};
  for (const double lift_before_moving : {0.0, 0.6}) {
    std::vector<lag::GaitSample> plan;
    for (int k = 0; k <= 40; ++k) {
      const double s = k / 40.0, pitch = 25 * kDeg * std::sin(180 * kDeg * s);
      const double move = std::clamp((s - lift_before_moving) / (1 - lift_before_moving), 0.0, 1.0);
      right.p_W = {0.1 + 0.3 * move, -0.09, 0.13 * std::min(1.0, s / 0.6) + 0.11 * std::sin(pitch)};
      right.rpy = {0.0, pitch, 0.0};
      plan.push_back(sample(2.0 + 0.02 * k, 3, lag::SupportPhase::kLeft, left, right));
    }
    queries = 0;
    const lag::TerrainClearance all = lag::swingTerrainClearance(plan, sole_, stairs);
    const int all_queries = queries;
    for (const bool known : {true, false}) {
      const lag::GroundCeiling& ceiling = known ? exact : unknown;
      queries = 0;
      const lag::TerrainClearance fast =
          lag::swingTerrainClearance(plan, sole_, stairs, 0.002, ceiling);
      EXPECT_EQ(fast.clearance_m, all.clearance_m);
      EXPECT_EQ(fast.t_s, all.t_s);
      EXPECT_EQ(fast.point_W, all.point_W);
      EXPECT_EQ(fast.sole, all.sole);
      ASSERT_EQ(fast.first_violation.has_value(), all.first_violation.has_value());
      if (all.first_violation) {
        EXPECT_EQ(fast.first_violation->t_s, all.first_violation->t_s);
        EXPECT_EQ(fast.first_violation->value, all.first_violation->value);
      }
      if (known)
        EXPECT_LT(queries, all_queries / 2) << "lift " << lift_before_moving;
      else
        EXPECT_EQ(queries, all_queries);
    }
  }
}

TEST(PolygonDistance, RectanglesApartOverlappingAndTurned) {
  lag::SoleRectangle r{0.1, 0.05, {0, 0}};
  lag::FootPose a, b;
  b.p_W = {0.3, 0, 0};  // 0.1 m gap end to end
  EXPECT_NEAR(lag::polygonDistance(lag::soleCorners(a, r), lag::soleCorners(b, r)), 0.1, 1e-12);
  b.p_W = {0.15, 0.02, 0};
  EXPECT_EQ(lag::polygonDistance(lag::soleCorners(a, r), lag::soleCorners(b, r)), 0.0);
  // turned 90°: b's corner region nearest a is its long side's end
  b.p_W = {0.0, 0.3, 0};
  b.rpy.z() = 90 * kDeg;
  EXPECT_NEAR(lag::polygonDistance(lag::soleCorners(a, r), lag::soleCorners(b, r)), 0.15, 1e-12);
  // corner to corner across a diagonal
  b.rpy.z() = 0;
  b.p_W = {0.3, 0.2, 0};
  EXPECT_NEAR(lag::polygonDistance(lag::soleCorners(a, r), lag::soleCorners(b, r)),
              std::hypot(0.1, 0.1), 1e-12);
}

}  // namespace
}  // namespace rh1
