// Kajita's second preview stage: the whole-body motion's own ZMP (its inverse dynamics' centre
// of pressure) must come onto the reference, the planner without a model must be the first
// stage exactly, and a step change must keep the corrected COM continuous.
#include "lag/whole_body/two_stage_planner.hpp"

#include <gtest/gtest.h>

#include "app/world/lag_model_adapter.hpp"
#include "app/world/robot_model.hpp"
#include "lag/whole_body/support_torques.hpp"
#include "tests/lag/mujoco_models.hpp"

namespace rh1 {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

class TwoStage : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = testing::loadFloatingRh1();
    robot_ = readRobotModel(model_.get(), "rh1.xml");
    lag_ = std::make_unique<LagModel>(buildLagModel(model_.get(), "rh1.xml"));
    const lag::Configuration home =
        lagConfiguration(*lag_, model_->key_qpos + robot_.home_key * model_->nq);
    whole_body_.tree = &lag_->tree;
    whole_body_.layout = lag::WholeBodyLayout::fromTree(lag_->tree);
    whole_body_.params.q_nominal = home.q;
    whole_body_.params.com_tolerance_m = 1e-9;
    whole_body_.feet = lag::FootSites::fromTree(lag_->tree);

    // the 1.0 km/h gait: 0.6 s steps of 0.175 m
    gait_.step_time_s = 0.6;
    gait_.double_support_s = 0.1;
    gait_.com_height_m = 0.7527;
    gait_.swing_height_m = 0.02;
    gait_.zmp_offset_x_m = -0.03;
    gait_.toe_off.max_pitch_rad = 12 * kDeg;
    gait_.toe_off.peak_fraction = 0.3;
    gait_.toe_off.end_fraction = 0.7;
    gait_.toe_off.lead_s = 0.05;
    walk_.left0.p_W = {0.045, 0.09, 0};
    walk_.right0.p_W = {0.045, -0.09, 0};
    walk_.p_W_com0 = {0.0148, 0, 0.7527};
    walk_.steps.assign(1, {0.09, 0.18});
    for (int i = 0; i < 8; ++i) walk_.steps.push_back({0.175, 0.18});
    walk_.steps.push_back({0.0, 0.18});
  }

  std::vector<lag::GaitSample> plan(std::optional<lag::WholeBodyModel> model) const {
    lag::TwoStagePlanner planner(gait_, walk_, std::move(model));
    std::vector<lag::GaitSample> out;
    while (!planner.finished()) out.push_back(planner.step());
    return out;
  }

  // the largest distance between the reference ZMP and the whole-body motion's own
  double worstMultibodyZmpError(const std::vector<lag::GaitSample>& samples) const {
    lag::WholeBodyReferenceSolver solver(lag_->tree, whole_body_.layout, whole_body_.params);
    std::vector<lag::Configuration> motion;
    std::vector<lag::SupportPhase> support;
    std::vector<double> shares;
    for (const auto& s : samples) {
      motion.push_back(solver.solve(s).config);
      support.push_back(s.support);
      shares.push_back(s.right_share);
    }
    const auto dyn =
        lag::supportTorques(lag_->tree, whole_body_.feet, motion, support, gait_.dt_s, shares);
    double worst = 0;
    for (size_t k = 1; k + 1 < samples.size(); ++k)
      worst = std::max(worst, (samples[k].zmp_ref_W - dyn[k].cop_W).norm());
    return worst;
  }

  ModelPtr model_;
  RobotModel robot_;
  std::unique_ptr<LagModel> lag_;
  lag::WholeBodyModel whole_body_;
  lag::GaitParams gait_;
  lag::WalkRequest walk_;
};

TEST_F(TwoStage, SecondStageBringsTheMultibodyZmpOntoTheReference) {
  const double first = worstMultibodyZmpError(plan(std::nullopt));
  const double both = worstMultibodyZmpError(plan(whole_body_));
  EXPECT_GT(first, 0.06);         // the cart-table alone: 6-9 cm off
  EXPECT_LT(both, 0.35 * first);  // corrected
  RecordProperty("first_stage_mm", static_cast<int>(first * 1000));
  RecordProperty("two_stage_mm", static_cast<int>(both * 1000));
}

TEST_F(TwoStage, WithoutAModelItIsTheFirstStage) {
  lag::GaitPlanner first(gait_, walk_);
  lag::TwoStagePlanner two(gait_, walk_, std::nullopt);
  EXPECT_FALSE(two.corrected());
  while (!first.finished()) {
    const lag::GaitSample a = first.step(), b = two.step();
    ASSERT_EQ((a.p_W_com - b.p_W_com).norm(), 0.0) << a.t_s;
    ASSERT_EQ((a.left.pose.p_W - b.left.pose.p_W).norm(), 0.0) << a.t_s;
  }
  EXPECT_TRUE(two.finished());
}

TEST_F(TwoStage, StepChangeKeepsTheCorrectedComContinuous) {
  lag::TwoStagePlanner planner(gait_, walk_, whole_body_);
  lag::GaitSample last = planner.step();
  bool changed = false;
  double worst_jump = 0, worst_speed_jump = 0;
  while (!planner.finished()) {
    if (!changed && planner.time() >= 2.05) {  // mid single support of step 3
      std::vector<lag::StepParams> shorter(4, {0.10, 0.18});
      shorter.push_back({0.0, 0.18});
      planner.replaceFutureSteps(shorter);
      changed = true;
    }
    const lag::GaitSample s = planner.step();
    // a tick's move against what its velocity allows, and the change of velocity
    worst_jump =
        std::max(worst_jump, (s.p_W_com - last.p_W_com - gait_.dt_s * last.v_W_com).norm());
    worst_speed_jump = std::max(worst_speed_jump, (s.v_W_com - last.v_W_com).norm());
    last = s;
  }
  EXPECT_TRUE(changed);
  EXPECT_LT(worst_jump, 2e-5);        // [m] in 1 ms
  EXPECT_LT(worst_speed_jump, 5e-3);  // [m/s] in 1 ms
  EXPECT_EQ(planner.footsteps().size(), 2u + 3u + 5u);
}

}  // namespace
}  // namespace rh1
