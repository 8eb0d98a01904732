#include "lag/planning/gait_planner.hpp"
#include "lag/planning/com_height.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace lag {
namespace {

constexpr double kDeg = kPi / 180.0;

FootPose at(double x, double y, double z = 0.0) {
  FootPose p;
  p.p_W = {x, y, z};
  return p;
}

WalkRequest standingWalk(std::vector<StepParams> steps) {
  WalkRequest walk;
  walk.left0 = at(0.0, 0.09);
  walk.right0 = at(0.0, -0.09);
  walk.p_W_com0 = {0.0, 0.0, 0.72};
  walk.steps = std::move(steps);
  return walk;
}

// ten steps of 10 cm then a closing step, at the scenario defaults
std::vector<StepParams> straightSteps() {
  std::vector<StepParams> steps(10, {0.10, 0.18});
  steps.push_back({0.0, 0.18});
  return steps;
}

Eigen::Vector2d cartTableZmp(const GaitSample& s, const GaitParams& p) {
  return s.p_W_com.head<2>() - p.com_height_m / p.gravity_mps2 * s.a_W_com.head<2>();
}

// largest per-tick change of a quantity over the samples
template <typename F>
double maxTickChange(const std::vector<GaitSample>& samples, F f) {
  double worst = 0.0;
  for (std::size_t k = 1; k < samples.size(); ++k) {
    worst = std::max(worst, (f(samples[k]) - f(samples[k - 1])).norm());
  }
  return worst;
}

// the COM height of a walk up stairs: vertical acceleration well below g, and no tick's
// height or vertical speed jumping
void expectSmoothComHeight(const std::vector<GaitSample>& samples, const GaitParams& params) {
  double max_az = 0.0;
  for (const GaitSample& s : samples) max_az = std::max(max_az, std::abs(s.a_W_com.z()));
  EXPECT_LT(max_az, 1.0);
  const auto z = [](const GaitSample& s) { return Eigen::Matrix<double, 1, 1>(s.p_W_com.z()); };
  const auto vz = [](const GaitSample& s) { return Eigen::Matrix<double, 1, 1>(s.v_W_com.z()); };
  EXPECT_LT(maxTickChange(samples, z), 0.3 * params.dt_s);
  EXPECT_LT(maxTickChange(samples, vz), 1.0 * params.dt_s);
}

TEST(GaitPlannerTest, CartTableZmpTracksTheReferenceInSteadyWalking) {
  const GaitParams params;
  const std::vector<GaitSample> samples = planWalk(params, standingWalk(straightSteps()));
  const int n = 11;
  double sum_sq = 0.0, worst = 0.0;
  int count = 0;
  for (const GaitSample& s : samples) {
    // steady walking: leave out the first and the last step
    const bool steady =
        (s.phase.kind == PhaseKind::kSingle || s.phase.kind == PhaseKind::kDouble) &&
        s.phase.step >= 2 && s.phase.step <= n - 1;
    if (!steady) continue;
    const double e = (cartTableZmp(s, params) - s.zmp_ref_W).norm();
    sum_sq += e * e;
    worst = std::max(worst, e);
    ++count;
  }
  ASSERT_GT(count, 7000);
  EXPECT_LT(std::sqrt(sum_sq / count), 2e-3);
  EXPECT_LT(worst, 10e-3);
}

TEST(GaitPlannerTest, CoarserTickTracksToo) {
  GaitParams params;
  params.dt_s = 0.005;
  const std::vector<GaitSample> samples = planWalk(params, standingWalk(straightSteps()));
  double worst = 0.0;
  for (const GaitSample& s : samples) {
    if (s.phase.kind == PhaseKind::kSingle && s.phase.step >= 2 && s.phase.step <= 10) {
      worst = std::max(worst, (cartTableZmp(s, params) - s.zmp_ref_W).norm());
    }
  }
  EXPECT_LT(worst, 10e-3);
  EXPECT_NEAR(samples.back().p_W_com.x(), 1.0, 1e-3);
}

TEST(GaitPlannerTest, CogComesToRestOverTheFinalZmp) {
  const GaitParams params;
  GaitPlanner planner(params, standingWalk(straightSteps()));
  const Eigen::Vector2d final_zmp = planner.zmpReference().finalPoint();
  EXPECT_NEAR(final_zmp.x(), 1.0, 1e-12);  // feet side by side at x = 10 · 0.1
  EXPECT_NEAR(final_zmp.y(), 0.0, 1e-12);
  GaitSample last;
  while (!planner.finished()) {
    ASSERT_LT(planner.time(), planner.schedule().endBegin() + 5.0) << "did not settle";
    last = planner.step();
  }
  EXPECT_LT((last.p_W_com.head<2>() - final_zmp).norm(), 1e-3);
  EXPECT_LT(last.v_W_com.norm(), 1e-3);
  EXPECT_NEAR(last.p_W_com.z(), 0.72, 1e-9);
}

TEST(GaitPlannerTest, FeetAndSupportFollowTheSchedule) {
  const GaitParams params;
  GaitPlanner planner(params, standingWalk(straightSteps()));
  const std::vector<Footstep> feet = planner.footsteps();
  std::vector<GaitSample> samples;
  while (!planner.finished()) samples.push_back(planner.step());
  for (const GaitSample& s : samples) {
    switch (s.phase.kind) {
      case PhaseKind::kSingle: {
        // the support foot stands on its landing; step 1 swings the left foot over the right
        const Side support = feet[s.phase.step].side;
        ASSERT_EQ(s.support, support == Side::kLeft ? SupportPhase::kLeft : SupportPhase::kRight);
        const FootState& stance = support == Side::kLeft ? s.left : s.right;
        ASSERT_LT((stance.pose.p_W - feet[s.phase.step].pose.p_W).norm(), 1e-12);
        ASSERT_LT(stance.v_W.norm(), 1e-12);
        if (s.phase.step == 1) {
          ASSERT_EQ(s.support, SupportPhase::kRight);
        }
        break;
      }
      default:
        ASSERT_EQ(s.support, SupportPhase::kDouble);
        ASSERT_LT(s.left.v_W.norm() + s.right.v_W.norm(), 1e-12);
    }
  }
  // the feet move smoothly: no jump at lift-off or touchdown
  const double v_max = 2.0 * 0.2 / params.step_time_s * 15.0 / 8.0;  // [m/s] generous bound
  EXPECT_LT(maxTickChange(samples, [](const GaitSample& s) { return s.left.pose.p_W; }),
            v_max * params.dt_s);
  EXPECT_LT(maxTickChange(samples, [](const GaitSample& s) { return s.right.pose.p_W; }),
            v_max * params.dt_s);
  // and end where the plan put them
  EXPECT_LT((samples.back().left.pose.p_W - Eigen::Vector3d(1.0, 0.09, 0.0)).norm(), 1e-12);
  EXPECT_LT((samples.back().right.pose.p_W - Eigen::Vector3d(1.0, -0.09, 0.0)).norm(), 1e-12);
}

TEST(GaitPlannerTest, ReplacingFutureStepsKeepsTheCogContinuous) {
  const GaitParams params;
  GaitPlanner planner(params, standingWalk(std::vector<StepParams>(12, {0.10, 0.18})));
  std::vector<GaitSample> samples;
  const double t_command = 3.9;  // [s] in the double support of step 4
  std::size_t k_command = 0;
  while (!planner.finished()) {
    if (k_command == 0 && planner.time() >= t_command) {
      StepCommand command;
      command.lx = 0.16;
      command.yaw = 6.0 * kDeg;
      planner.replaceFutureSteps(command);
      k_command = samples.size();
    }
    samples.push_back(planner.step());
  }
  ASSERT_GT(k_command, 0u);

  // per-tick jumps around the command compared with the largest over the walk before it
  const std::vector<GaitSample> before(samples.begin(), samples.begin() + k_command);
  const auto p = [](const GaitSample& s) { return s.p_W_com; };
  const auto v = [](const GaitSample& s) { return s.v_W_com; };
  const std::vector<GaitSample> around(samples.begin() + k_command - 5,
                                       samples.begin() + k_command + 5);
  EXPECT_LT(maxTickChange(around, p), 1.5 * maxTickChange(before, p));
  EXPECT_LT(maxTickChange(around, v), 1.5 * maxTickChange(before, v));

  // the COM follows the new plan as closely as the old one (the last step aside)
  double worst = 0.0;
  for (std::size_t k = k_command; k < samples.size(); ++k) {
    const GaitSample& s = samples[k];
    if (s.phase.kind == PhaseKind::kEnd || s.phase.step == 12) break;
    worst = std::max(worst, (cartTableZmp(s, params) - s.zmp_ref_W).norm());
  }
  EXPECT_LT(worst, 10e-3);

  // the steps not yet started (5..12) took the new length and heading change
  const std::vector<StepParams>& steps = planner.steps();
  for (int i = 0; i < 4; ++i) EXPECT_DOUBLE_EQ(steps[i].lx, 0.10);
  for (int i = 4; i < 12; ++i) {
    EXPECT_DOUBLE_EQ(steps[i].lx, 0.16);
    EXPECT_DOUBLE_EQ(steps[i].yaw, 6.0 * kDeg);
    EXPECT_DOUBLE_EQ(steps[i].ly, 0.18);
  }
  // and the feet walked them: the last landing is the last right foot, turned 8·6°
  const Footstep& last = planner.footsteps().back();
  EXPECT_NEAR(last.pose.yaw(), 48.0 * kDeg, 1e-12);
  EXPECT_LT((samples.back().right.pose.p_W - last.pose.p_W).norm(), 1e-12);
  EXPECT_NEAR(samples.back().right.pose.rpy.z(), 48.0 * kDeg, 1e-12);
}

TEST(GaitPlannerTest, ReplacingTheListChangesTheNumberOfSteps) {
  const GaitParams params;
  GaitPlanner planner(params, standingWalk(std::vector<StepParams>(4, {0.10, 0.18})));
  while (planner.time() < 2.0) planner.step();  // step 2 in single support
  planner.replaceFutureSteps({{0.05, 0.18}, {0.05, 0.18}, {0.0, 0.18}});
  EXPECT_EQ(planner.schedule().numSteps(), 5);
  GaitSample last;
  while (!planner.finished()) last = planner.step();
  // 0.1 + 0.1 + 0.05 + 0.05 + 0: both feet at x = 0.3
  EXPECT_LT((last.left.pose.p_W - Eigen::Vector3d(0.3, 0.09, 0.0)).norm(), 1e-12);
  EXPECT_LT((last.right.pose.p_W - Eigen::Vector3d(0.3, -0.09, 0.0)).norm(), 1e-12);
  EXPECT_NEAR(last.p_W_com.x(), 0.3, 1e-3);
  // once the last double support has begun no step can be added
  EXPECT_THROW(planner.replaceFutureSteps({{0.1, 0.18}}), std::logic_error);
}

TEST(GaitPlannerTest, ThirtySixTurnsOfTenDegreesWalkACircle) {
  const GaitParams params;
  const std::vector<GaitSample> samples =
      planWalk(params, standingWalk(std::vector<StepParams>(36, {0.10, 0.18, 0, 0, 0, 10 * kDeg})));
  const GaitSample& last = samples.back();
  EXPECT_NEAR(last.right.pose.rpy.z(), 2 * kPi, 1e-9);
  EXPECT_NEAR(last.left.pose.rpy.z(), 35 * 10 * kDeg, 1e-9);
  // the right foot is back where it started
  EXPECT_LT((last.right.pose.p_W - Eigen::Vector3d(0.0, -0.09, 0.0)).norm(), 1e-9);
  // halfway round, the walk faces backwards
  const auto half = std::find_if(samples.begin(), samples.end(), [](const GaitSample& s) {
    return s.phase.kind == PhaseKind::kDouble && s.phase.step == 18;
  });
  ASSERT_NE(half, samples.end());
  EXPECT_NEAR(half->right.pose.rpy.z(), kPi, 1e-9);
}

TEST(GaitPlannerTest, CogHeightFollowsTheSupportUpStairs) {
  GaitParams params;
  std::vector<StepParams> steps(6, {0.25, 0.18, 0.05});
  steps.push_back({0.0, 0.18, 0.0});
  GaitPlanner planner(params, standingWalk(steps));
  const std::vector<Footstep> feet = planner.footsteps();
  std::vector<GaitSample> samples;
  while (!planner.finished()) samples.push_back(planner.step());

  // in mid single support the COM is Zc above the support foot
  for (const GaitSample& s : samples) {
    if (s.phase.kind != PhaseKind::kSingle) continue;
    if (std::abs(s.phase.t_s - 0.5 * s.phase.duration_s) > 0.5 * params.dt_s) continue;
    EXPECT_NEAR(s.p_W_com.z(), feet[s.phase.step].pose.p_W.z() + params.com_height_m, 1e-6)
        << "step " << s.phase.step;
  }
  // smoothly: vertical acceleration stays well below g and nothing jumps
  expectSmoothComHeight(samples, params);
  // and it ends Zc above the top stair (6 · 5 cm)
  EXPECT_NEAR(samples.back().p_W_com.z(), 0.30 + params.com_height_m, 1e-9);
}

TEST(GaitPlannerTest, ComRiseLagsAndDescentLeadsTheLanding) {
  GaitParams params;
  params.com_height_lag_s = 0.2;
  std::vector<StepParams> steps = {
      {0.2, 0.18, 0.05}, {0.1, 0.18, 0.0}, {0.2, 0.18, -0.05}, {0.1, 0.18, 0.0}, {0.0, 0.18, 0.0}};
  GaitPlanner planner(params, standingWalk(steps));
  GaitPlanner centred(GaitParams{}, standingWalk(steps));
  const GaitSchedule schedule(params.step_time_s, params.double_support_s, 5);
  std::vector<GaitSample> lagged, plain;
  while (!planner.finished()) lagged.push_back(planner.step());
  while (!centred.finished()) plain.push_back(centred.step());
  auto zAt = [&](const std::vector<GaitSample>& s, double t) {
    return s.at(static_cast<std::size_t>(std::lround(t / params.dt_s))).p_W_com.z();
  };
  const double zc = params.com_height_m;
  // the rise onto step 1 (5 cm) is centred on its landing without a lag: half done there
  const double land1 = schedule.doubleSupportBegin(1) + 0.5 * params.double_support_s;
  EXPECT_NEAR(zAt(plain, land1), zc + 0.025, 1e-6);
  // with it the rise begins 0.2 s later than half a single support before the landing
  const double begin1 = schedule.singleSupportBegin(1) + 0.5 * schedule.singleSupportTime() + 0.2;
  EXPECT_NEAR(zAt(lagged, begin1 - 0.01), zc, 1e-9);
  EXPECT_GT(zAt(lagged, begin1 + 0.05), zc + 1e-6);
  EXPECT_NEAR(zAt(lagged, begin1 + params.step_time_s), zc + 0.05, 1e-9);
  // the descent onto step 3 begins 0.2 s earlier, and ends one step later
  const double begin3 = schedule.singleSupportBegin(3) + 0.5 * schedule.singleSupportTime() - 0.2;
  EXPECT_NEAR(zAt(lagged, begin3 - 0.01), zc + 0.05, 1e-9);
  EXPECT_LT(zAt(lagged, begin3 + 0.05), zc + 0.05 - 1e-6);
  EXPECT_NEAR(zAt(lagged, begin3 + params.step_time_s), zc, 1e-9);
  // smooth throughout
  const auto vz = [](const GaitSample& s) { return Eigen::Matrix<double, 1, 1>(s.v_W_com.z()); };
  EXPECT_LT(maxTickChange(lagged, vz), 1.0 * params.dt_s);
}

TEST(GaitPlannerTest, ComTransitionsNeverOverlap) {
  // two rises in a row, the second one's lag cannot start it before the first has ended:
  // a descent right after a lagged rise waits for it
  GaitParams params;
  params.com_height_lag_s = 0.3;
  std::vector<StepParams> steps = {{0.2, 0.18, 0.05}, {0.2, 0.18, -0.05}, {0.0, 0.18, 0.0}};
  GaitPlanner planner(params, standingWalk(steps));
  std::vector<GaitSample> samples;
  while (!planner.finished()) samples.push_back(planner.step());
  double max_z = 0;
  for (const GaitSample& s : samples) max_z = std::max(max_z, s.p_W_com.z());
  EXPECT_NEAR(max_z, params.com_height_m + 0.05, 1e-9);  // the rise completes before the descent
  const auto vz = [](const GaitSample& s) { return Eigen::Matrix<double, 1, 1>(s.v_W_com.z()); };
  EXPECT_LT(maxTickChange(samples, vz), 1.0 * params.dt_s);
  EXPECT_NEAR(samples.back().p_W_com.z(), params.com_height_m, 1e-9);
}

TEST(GaitPlannerTest, AComDipLowersItsStepsDoubleSupportAloneAndSmoothly) {
  // 2 cm at step 3 of a flat walk: the COM at Zc everywhere but from the middle of step 3's
  // single support to the middle of step 4's, 2 cm lower at the middle of step 3's double
  // support, half of it a quarter of the way (the quintic's midpoint), at rest at both ends
  GaitParams params;
  params.com_dip_m = {0.0, 0.0, 0.02};
  GaitPlanner planner(params, standingWalk(straightSteps()));
  GaitPlanner plain(GaitParams{}, standingWalk(straightSteps()));
  const GaitSchedule schedule(params.step_time_s, params.double_support_s, 11);
  std::vector<GaitSample> dipped, level;
  while (!planner.finished()) dipped.push_back(planner.step());
  while (!plain.finished()) level.push_back(plain.step());
  ASSERT_EQ(dipped.size(), level.size());
  auto tick = [&](double t) { return static_cast<std::size_t>(std::lround(t / params.dt_s)); };
  const double bottom = schedule.doubleSupportBegin(3) + 0.5 * params.double_support_s;
  const double half = 0.5 * params.step_time_s;
  const double zc = params.com_height_m;
  EXPECT_NEAR(dipped[tick(bottom)].p_W_com.z(), zc - 0.02, 1e-12);
  EXPECT_NEAR(dipped[tick(bottom)].v_W_com.z(), 0.0, 1e-12);
  EXPECT_NEAR(dipped[tick(bottom)].a_W_com.z(), 0.0, 1e-9);
  EXPECT_NEAR(dipped[tick(bottom - 0.5 * half)].p_W_com.z(), zc - 0.01, 1e-9);
  EXPECT_NEAR(dipped[tick(bottom + 0.5 * half)].p_W_com.z(), zc - 0.01, 1e-9);
  for (std::size_t k = 0; k < dipped.size(); ++k) {
    const double t = dipped[k].t_s;
    if (std::abs(t - bottom) < half) {
      EXPECT_LE(dipped[k].p_W_com.z(), zc + 1e-12) << t;
      continue;
    }
    EXPECT_EQ(dipped[k].p_W_com.z(), level[k].p_W_com.z()) << t;  // untouched outside it
    EXPECT_EQ(dipped[k].v_W_com.z(), level[k].v_W_com.z()) << t;
  }
  // nothing jumps, and the dip's acceleration stays small: 2 cm over 0.4 s each way
  expectSmoothComHeight(dipped, params);
  // the horizontal plan is the cart-table's at Zc either way
  for (std::size_t k = 0; k < dipped.size(); k += 97)
    EXPECT_EQ(dipped[k].p_W_com.head<2>(), level[k].p_W_com.head<2>()) << dipped[k].t_s;
}

TEST(GaitPlannerTest, StepsChangedInTheMiddleOfADipKeepItAndEveryLaterOne) {
  // a command in step 3's single support, halfway down its 2 cm dip: the COM height goes on
  // as planned, the dip's bottom and step 6's 1 cm dip included, with nothing jumping
  GaitParams params;
  params.com_dip_m = {0.0, 0.0, 0.02, 0.0, 0.0, 0.01};
  GaitPlanner planner(params, standingWalk(straightSteps()));
  const GaitSchedule schedule(params.step_time_s, params.double_support_s, 11);
  const double bottom3 = schedule.doubleSupportBegin(3) + 0.5 * params.double_support_s;
  const double bottom6 = schedule.doubleSupportBegin(6) + 0.5 * params.double_support_s;
  std::vector<GaitSample> samples;
  bool commanded = false;
  while (!planner.finished()) {
    if (!commanded && planner.time() >= bottom3 - 0.2) {
      StepCommand command;
      command.lx = 0.14;
      planner.replaceFutureSteps(command);
      commanded = true;
    }
    samples.push_back(planner.step());
  }
  ASSERT_TRUE(commanded);
  auto zAt = [&](double t) {
    return samples.at(static_cast<std::size_t>(std::lround(t / params.dt_s))).p_W_com.z();
  };
  EXPECT_NEAR(zAt(bottom3), params.com_height_m - 0.02, 1e-9);
  EXPECT_NEAR(zAt(bottom6), params.com_height_m - 0.01, 1e-9);
  expectSmoothComHeight(samples, params);
}

TEST(GaitPlannerTest, EachComDipCoversTheMiddleOfOneSingleSupportToTheNext) {
  const GaitSchedule schedule(1.0, 0.2, 4);
  auto stepAt = [&](double t) { return comDipStep(schedule.at(t), schedule.singleSupportTime()); };
  EXPECT_EQ(stepAt(0.5), 0);   // the start
  EXPECT_EQ(stepAt(1.39), 0);  // step 1's single support (1.0-1.8 s), first half
  EXPECT_EQ(stepAt(1.41), 1);
  EXPECT_EQ(stepAt(1.9), 1);   // its double support
  EXPECT_EQ(stepAt(2.39), 1);  // step 2's single support, first half
  EXPECT_EQ(stepAt(2.41), 2);
  EXPECT_EQ(stepAt(5.3), 4);   // the end (from 5.0 s), half a single support into it
  EXPECT_EQ(stepAt(5.5), 5);   // past the last dip
}

TEST(GaitPlannerTest, FirstSwingRightStandsOnTheLeftFoot) {
  WalkRequest walk = standingWalk(std::vector<StepParams>(2, {0.1, 0.18}));
  walk.first_swing = Side::kRight;
  GaitPlanner planner(GaitParams{}, walk);
  GaitSample s;
  while (s.phase.kind != PhaseKind::kSingle) s = planner.step();
  EXPECT_EQ(s.support, SupportPhase::kLeft);
  while (s.phase.kind != PhaseKind::kEnd) s = planner.step();
  EXPECT_LT((s.right.pose.p_W - Eigen::Vector3d(0.1, -0.09, 0.0)).norm(), 1e-12);
  EXPECT_LT((s.left.pose.p_W - Eigen::Vector3d(0.2, 0.09, 0.0)).norm(), 1e-12);
}

TEST(GaitPlannerTest, WithoutStepsItIsFinishedAtOnce) {
  GaitPlanner planner(GaitParams{}, standingWalk({}));
  EXPECT_TRUE(planner.finished());
  const GaitSample s = planner.step();
  EXPECT_LT(s.p_W_com.head<2>().norm(), 1e-12);
  EXPECT_EQ(s.support, SupportPhase::kDouble);
}

TEST(GaitPlannerTest, RejectsBadParameters) {
  GaitParams p;
  p.double_support_s = 0.9;
  EXPECT_THROW(GaitPlanner(p, standingWalk({})), std::invalid_argument);
  p = GaitParams{};
  p.com_height_m = -0.7;
  EXPECT_THROW(GaitPlanner(p, standingWalk({})), std::invalid_argument);
  p = GaitParams{};
  p.dt_s = 0.0;
  EXPECT_THROW(GaitPlanner(p, standingWalk({})), std::invalid_argument);
  p = GaitParams{};
  p.zmp_transfer_early = 1.5;
  EXPECT_THROW(GaitPlanner(p, standingWalk({})), std::invalid_argument);
  p = GaitParams{};
  p.com_dip_m = {0.01, -0.01};
  EXPECT_THROW(GaitPlanner(p, standingWalk({})), std::invalid_argument);
}

}  // namespace
}  // namespace lag

namespace lag {
namespace {

TEST(GaitPlannerTest, RightShareMovesContinuouslyAndIsWholeWhenAFootLifts) {
  GaitParams params;
  params.zmp_offset_x_m = -0.03;
  GaitPlanner planner(params, standingWalk(straightSteps()));
  GaitSample last = planner.step();
  double worst_jump = 0;
  while (!planner.finished()) {
    const GaitSample s = planner.step();
    if (s.support == SupportPhase::kLeft) {
      EXPECT_EQ(s.right_share, 0.0) << s.t_s;
    } else if (s.support == SupportPhase::kRight) {
      EXPECT_EQ(s.right_share, 1.0) << s.t_s;
    }
    EXPECT_GE(s.right_share, 0.0);
    EXPECT_LE(s.right_share, 1.0);
    worst_jump = std::max(worst_jump, std::abs(s.right_share - last.right_share));
    last = s;
  }
  // 0 -> 1 over a 0.2 s double support is 5e-3 a tick; a lift-off must not jump either
  EXPECT_LT(worst_jump, 0.02);
  EXPECT_NEAR(last.right_share, 0.5, 1e-3);  // at rest on both feet
}

// zmp_transfer_early = 1: from the tick a heel starts to rise before lift-off, its foot carries
// none of the weight the plan splits (the other foot's share is whole); 0, the paper's move
// over the whole double support, leaves it 0.3 of it then (0.06 s of 0.2 s still to go, and
// the move linear).
TEST(GaitPlannerTest, ATransferEndedEarlyUnloadsTheFootWhoseHeelRises) {
  auto heelRiseShares = [](double early) {
    GaitParams params;
    params.toe_off.max_pitch_rad = 20.0 * kDeg;
    params.toe_off.lead_s = 0.06;
    params.zmp_transfer_early = early;
    GaitPlanner planner(params, standingWalk(straightSteps()));
    std::vector<double> lifting_share;  // at each double-support tick with a heel up
    while (!planner.finished()) {
      const GaitSample s = planner.step();
      if (s.support != SupportPhase::kDouble) continue;
      const bool left_up = s.left.pose.rpy.y() > 1e-9, right_up = s.right.pose.rpy.y() > 1e-9;
      if (left_up == right_up) continue;
      lifting_share.push_back(left_up ? 1.0 - s.right_share : s.right_share);
    }
    return lifting_share;
  };
  const std::vector<double> early = heelRiseShares(1.0), paper = heelRiseShares(0.0);
  ASSERT_GT(early.size(), 10u * 50u);  // eleven lift-offs of 59 ticks each with a heel up
  ASSERT_EQ(early.size(), paper.size());
  for (const double share : early) ASSERT_LT(share, 1e-9);
  EXPECT_GT(*std::max_element(paper.begin(), paper.end()), 0.28);
}

// Reversed on the steps down only: up onto a 5 cm step and down again, only the landing a
// level lower comes down toe first (the foot turned toe-down in the last tick of its swing);
// the step up lands flat, as the forward profile has it, and lifts turned about its toe. With
// every step reversed, the step up lands toe first too.
TEST(GaitPlannerTest, ReversedOnlyDownLandsToeFirstOnTheStepDownAlone) {
  GaitParams params;
  params.toe_off.max_pitch_rad = 0.3;
  params.toe_off.lead_s = 0.1;
  params.toe_off.peak_fraction = 0.3;
  params.toe_off.end_fraction = 0.95;
  params.toe_off.reversed = true;
  params.toe_off.stance_heel_rise = true;
  // feet[2] up 5 cm, feet[3] beside it, feet[4] down again, feet[5] beside it
  const std::vector<StepParams> steps = {
      {0.20, 0.18, 0.05}, {0.0, 0.18}, {0.20, 0.18, -0.05}, {0.0, 0.18}};
  for (const bool only_down : {true, false}) {
    params.toe_off.reversed_only_down = only_down;
    GaitPlanner planner(params, standingWalk(steps));
    const std::vector<Footstep> feet = planner.footsteps();
    std::map<int, double> landing_pitch;  // step -> the swing foot's pitch in its last tick
    GaitSample last;
    while (!planner.finished()) {
      const GaitSample s = planner.step();
      if (last.phase.kind == PhaseKind::kSingle && s.phase.kind == PhaseKind::kDouble) {
        const bool left = feet[static_cast<size_t>(last.phase.step) + 1].side == Side::kLeft;
        landing_pitch[last.phase.step] = (left ? last.left : last.right).pose.rpy.y();
      }
      last = s;
    }
    ASSERT_EQ(landing_pitch.count(1), 1u);
    ASSERT_EQ(landing_pitch.count(3), 1u);
    // toe down is a positive pitch about the foot's y axis (turnAboutToe)
    EXPECT_GT(landing_pitch[3], 0.01) << "the step down, only_down " << only_down;
    if (only_down)
      EXPECT_NEAR(landing_pitch[1], 0.0, 1e-6) << "the step up";
    else
      EXPECT_GT(landing_pitch[1], 0.01) << "the step up";
  }
}

// A toe-off of 0.3 rad with a 0.05 s heel lead, reversed on the steps backwards only.
GaitParams toeFirstBackwards() {
  GaitParams params;
  params.toe_off.max_pitch_rad = 0.3;
  params.toe_off.lead_s = 0.05;
  params.toe_off.reversed = true;
  params.toe_off.reversed_only_backward = true;
  return params;
}

// Reversed on the steps backwards only: three steps back, a closing step, two forward and a
// closing step. Each step back lands toe first and lifts flat (no heel rise in the double
// support before it); the steps forward and the closing steps land flat and lift with the
// heel rising first, as the forward profile has it. Walking forwards and then back (as a
// command turns a walk), the first step back lifts its foot from behind the stance foot: its
// heel rises first, and it lands toe first. The footsteps, not the file, say which step goes
// back, so that steps changed online take the same test.
TEST(GaitPlannerTest, ReversedOnlyBackwardLandsToeFirstBehindTheStanceFootAlone) {
  const GaitParams params = toeFirstBackwards();
  struct Profile {
    std::map<int, double> landing_pitch;  // step -> the swing foot's pitch in its last tick
    std::map<int, double> heel_before;    // step -> the lifting foot's most |pitch| before lift-off
  };
  auto profile = [&](const std::vector<StepParams>& steps) {
    GaitPlanner planner(params, standingWalk(steps));
    const std::vector<Footstep> feet = planner.footsteps();
    auto pitchOf = [&](const GaitSample& s, size_t foot) {
      return (feet[foot].side == Side::kLeft ? s.left : s.right).pose.rpy.y();
    };
    Profile out;
    GaitSample last;
    while (!planner.finished()) {
      const GaitSample s = planner.step();
      if (last.phase.kind == PhaseKind::kSingle && s.phase.kind == PhaseKind::kDouble)
        out.landing_pitch[last.phase.step] =
            pitchOf(last, static_cast<size_t>(last.phase.step) + 1);
      // in the double support after step n's landing, feet[n] lifts next, in step n + 1
      if (s.phase.kind == PhaseKind::kDouble && s.phase.step >= 1) {
        double& most = out.heel_before[s.phase.step + 1];
        most = std::max(most, std::abs(pitchOf(s, static_cast<size_t>(s.phase.step))));
      }
      last = s;
    }
    return out;
  };
  // toe down is a positive pitch about the foot's y axis (turnAboutToe)
  Profile back = profile({{-0.1, 0.18}, {-0.1, 0.18}, {-0.1, 0.18}, {0.0, 0.18},
                          {0.1, 0.18}, {0.1, 0.18}, {0.0, 0.18}});
  for (int step = 1; step <= 7; ++step) {
    ASSERT_EQ(back.landing_pitch.count(step), 1u) << step;
    if (step <= 3)
      EXPECT_GT(back.landing_pitch[step], 0.01) << "step " << step << " lands toe first";
    else
      EXPECT_NEAR(back.landing_pitch[step], 0.0, 1e-6) << "step " << step << " lands flat";
  }
  EXPECT_NEAR(back.heel_before[2], 0.0, 1e-9) << "a step back lifts flat";
  EXPECT_NEAR(back.heel_before[3], 0.0, 1e-9) << "a step back lifts flat";
  EXPECT_GT(back.heel_before[5], 0.01) << "a step forward lifts its heel first";
  EXPECT_GT(back.heel_before[6], 0.01) << "a step forward lifts its heel first";
  // the closing steps, beside the stance foot, lift as the forward profile has it
  EXPECT_GT(back.heel_before[4], 0.01) << "the closing step after the steps back";
  EXPECT_GT(back.heel_before[7], 0.01) << "the closing step after the steps forward";

  Profile turned = profile({{0.1, 0.18}, {0.1, 0.18}, {-0.1, 0.18}, {-0.1, 0.18}, {0.0, 0.18}});
  EXPECT_NEAR(turned.landing_pitch[2], 0.0, 1e-6) << "a step forward lands flat";
  EXPECT_GT(turned.landing_pitch[3], 0.01) << "the first step back lands toe first";
  EXPECT_GT(turned.heel_before[3], 0.01) << "its foot, behind the stance foot, lifts heel first";
  EXPECT_GT(turned.landing_pitch[4], 0.01) << "the next step back lands toe first";
  EXPECT_NEAR(turned.heel_before[4], 0.0, 1e-9) << "and lifts flat, from ahead";

  // turning on the spot (lx = 0, 12 deg a step) no step goes back, whichever foot lands:
  // behind is along the heading a landing is placed with, not the stance foot's
  StepParams turn{0.0, 0.18};
  turn.yaw = 0.21;
  Profile on_the_spot = profile({turn, turn, turn, turn, {0.0, 0.18}});
  for (int step = 1; step <= 5; ++step)
    EXPECT_NEAR(on_the_spot.landing_pitch[step], 0.0, 1e-6) << "step " << step << " lands flat";
}

// A step back whose landing is moved mid-swing to ahead of the stance foot (a push caught,
// shiftSwingLanding) keeps the toe-first profile it lifted with: the foot's pitch moves by
// no more than its own profile's rate from tick to tick (the forward profile, at 0.4 of the
// swing, is 0.3 rad from the reversed one) and it still lands toe first.
TEST(GaitPlannerTest, AStepBackMovedAheadMidSwingKeepsItsToeFirstLanding) {
  const GaitParams params = toeFirstBackwards();
  GaitPlanner planner(params, standingWalk({{-0.1, 0.18}, {-0.1, 0.18}, {-0.1, 0.18}, {0.0, 0.18}}));
  const std::vector<Footstep> feet = planner.footsteps();
  const bool left_swings = feet[3].side == Side::kLeft;  // step 2 lands feet[3]
  bool moved = false;
  double last_pitch = 0.0, largest_change = 0.0, landing_pitch = -1.0;
  GaitSample last;
  while (!planner.finished()) {
    const GaitSample s = planner.step();
    const bool in_step_2 = s.phase.kind == PhaseKind::kSingle && s.phase.step == 2;
    if (in_step_2) {
      const double pitch = (left_swings ? s.left : s.right).pose.rpy.y();
      if (last.phase.kind == PhaseKind::kSingle && last.phase.step == 2)
        largest_change = std::max(largest_change, std::abs(pitch - last_pitch));
      last_pitch = pitch;
      if (!moved && s.phase.t_s > 0.4 * s.phase.duration_s) {
        planner.shiftSwingLanding(Eigen::Vector3d(0.2, 0.0, 0.0));  // 0.1 m ahead of the stance foot
        moved = true;
      }
    }
    if (last.phase.kind == PhaseKind::kSingle && last.phase.step == 2 &&
        s.phase.kind == PhaseKind::kDouble)
      landing_pitch = last_pitch;
    last = s;
  }
  ASSERT_TRUE(moved);
  EXPECT_GT(landing_pitch, 0.01) << "lands toe first";
  EXPECT_LT(largest_change, 0.02) << "no jump in the foot's pitch [rad per tick]";
}

TEST(GaitPlannerTest, ZmpPointMovesToTheToeOnlyUnderAFootSteppingDownAhead) {
  GaitParams params;
  params.zmp_offset_x_m = -0.045;
  params.zmp_shift_step_down_m = 0.08;
  // a step down ahead (shift), a step beside on the same tread (none), up again (none)
  std::vector<StepParams> steps = {{0.25, 0.18, -0.05}, {0.05, 0.18}, {0.25, 0.18, 0.05},
                                   {0.0, 0.18}};
  GaitPlanner planner(params, standingWalk(steps));
  const std::vector<Footstep> feet = planner.footsteps();
  int checked = 0;
  while (!planner.finished()) {
    const GaitSample s = planner.step();
    if (s.phase.kind != PhaseKind::kSingle) continue;
    const int n = s.phase.step;  // feet[n] stands while feet[n + 1] is landed
    const bool down_ahead = feet[n + 1].pose.p_W.z() < feet[n].pose.p_W.z() - 0.01;
    const double expected = feet[n].pose.p_W.x() + params.zmp_offset_x_m +
                            (down_ahead ? params.zmp_shift_step_down_m : 0.0);
    EXPECT_NEAR(s.zmp_ref_W.x(), expected, 1e-9) << "step " << n << " t " << s.t_s;
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

}  // namespace
}  // namespace lag

namespace lag {
namespace {

// A landing moved up while the COM is already climbing towards it (past mid single support,
// where the level change begins): the swing foot lands on the raised spot, the later feet
// rise with it, and the COM height carries on without a jump, reaching Zc above the new
// levels once the blend is over.
TEST(GaitPlannerTest, ALandingRaisedMidLevelChangeKeepsTheComHeightSmooth) {
  GaitParams params;
  std::vector<StepParams> steps(6, {0.25, 0.18, 0.05});
  steps.push_back({0.0, 0.18, 0.0});
  GaitPlanner planner(params, standingWalk(steps));
  const std::vector<Footstep> before = planner.footsteps();
  std::vector<GaitSample> samples;
  // step 3 is mid-swing at 0.8 + 2·0.8 + 0.45: its COM rise began at 0.3 s into the swing
  while (planner.time() < 2.85 - 1e-9) samples.push_back(planner.step());
  ASSERT_EQ(samples.back().phase.kind, PhaseKind::kSingle);
  ASSERT_EQ(samples.back().phase.step, 3);
  const Eigen::Vector3d shift(0.02, 0.0, 0.01);
  planner.shiftSwingLanding(shift);
  const std::vector<Footstep>& after = planner.footsteps();
  for (size_t i = 4; i < after.size(); ++i)
    EXPECT_LT((after[i].pose.p_W - before[i].pose.p_W - shift).norm(), 1e-12) << i;
  while (!planner.finished()) samples.push_back(planner.step());

  // the swing foot (step 3 moves the left foot, feet[4]) lands on the moved spot
  const auto landed = std::find_if(samples.begin(), samples.end(), [](const GaitSample& s) {
    return s.phase.kind == PhaseKind::kDouble && s.phase.step == 3;
  });
  ASSERT_NE(landed, samples.end());
  EXPECT_LT((landed->left.pose.p_W - after[4].pose.p_W).norm(), 1e-9);
  // nothing jumps: the same bounds as the unmoved climb's
  expectSmoothComHeight(samples, params);
  // once the blend is over (a step time after the move: from step 5's single support on) and
  // at the end, the COM is Zc above the raised levels in mid single support
  for (const GaitSample& s : samples) {
    if (s.phase.kind != PhaseKind::kSingle || s.phase.step < 5) continue;
    if (std::abs(s.phase.t_s - 0.5 * s.phase.duration_s) > 0.5 * params.dt_s) continue;
    EXPECT_NEAR(s.p_W_com.z(), after[s.phase.step].pose.p_W.z() + params.com_height_m, 1e-6)
        << "step " << s.phase.step;
  }
  EXPECT_NEAR(samples.back().p_W_com.z(), 0.31 + params.com_height_m, 1e-9);
}

// Step timing: a held lift-off slows the schedule to a stop at the double support's end, stays
// there, and goes on as planned that much later; the references stay smooth
TEST(GaitPlannerHold, AHeldLiftOffStopsAtTheDoubleSupportsEndAndDelaysTheRest) {
  GaitParams params;
  GaitPlanner planner(params, standingWalk(straightSteps()));
  GaitPlanner reference(params, standingWalk(straightSteps()));
  std::vector<GaitSample> samples, planned;
  while (planner.time() < 2.0 || planner.timeToLiftOff() < 0 ||
         planner.timeToLiftOff() > 0.5 * kHoldRamp_s + 1e-9) {
    samples.push_back(planner.step());
    planned.push_back(reference.step());
  }
  const int step = samples.back().phase.step;
  constexpr double kHold = 0.2;
  planner.holdLiftOff(kHold);
  const int ticks = static_cast<int>(std::lround((kHold + 2 * kHoldRamp_s) / params.dt_s));
  for (int k = 0; k < ticks; ++k) {
    samples.push_back(planner.step());
    const GaitSample& s = samples.back();
    EXPECT_TRUE(s.phase.kind == PhaseKind::kDouble || s.phase.t_s < 0.5 * kHoldRamp_s) << k;
    EXPECT_GE(s.phase.step, step);
  }
  // after the hold, the walk as planned, kHold + kHoldRamp_s later
  const int late = static_cast<int>(std::lround((kHold + kHoldRamp_s) / params.dt_s));
  for (int k = 0; k < ticks - late; ++k) planned.push_back(reference.step());
  for (int k = 0; k < 300; ++k) {
    samples.push_back(planner.step());
    planned.push_back(reference.step());
    const GaitSample &s = samples.back(), &r = planned.back();
    ASSERT_EQ(s.phase.kind, r.phase.kind) << k;
    EXPECT_NEAR(s.phase.t_s, r.phase.t_s, 1e-9) << k;
    EXPECT_TRUE(s.right.pose.p_W.isApprox(r.right.pose.p_W, 1e-9)) << k;
  }
  EXPECT_NEAR(planner.heldTime(), kHold + kHoldRamp_s, 1e-9);
  // the feet's and the COM's speeds change no faster through the hold than in the walk
  // (a stop in one tick is a jump of a foot's speed, and of the feed-forward's acceleration)
  const auto speedChange = [](const std::vector<GaitSample>& v, auto of) {
    double worst = 0;
    for (std::size_t k = 1; k + 1 < v.size(); ++k)
      worst = std::max(worst, (of(v[k + 1]) - 2 * of(v[k]) + of(v[k - 1])).norm());
    return worst;
  };
  const auto left = [](const GaitSample& s) { return s.left.pose.p_W; };
  const auto right = [](const GaitSample& s) { return s.right.pose.p_W; };
  const auto com = [](const GaitSample& s) { return s.p_W_com; };
  EXPECT_LT(speedChange(samples, left), 1.05 * speedChange(planned, left));
  EXPECT_LT(speedChange(samples, right), 1.05 * speedChange(planned, right));
  // the COM brakes for the new ZMP reference (a step's worth of preview changed at once), at
  // under half a g; a jump would be v / dt, hundreds of m/s²
  EXPECT_LT(speedChange(samples, com) / (params.dt_s * params.dt_s), 0.5 * params.gravity_mps2);
}

}  // namespace
}  // namespace lag

namespace lag {
namespace {

// A swing raised a third of the way through: from then on the flying foot is higher than the
// unraised one's by the blend's share, the whole height at the midpoint to its landing, where
// it lands as it would; nothing moves along or across, the velocity does not jump
TEST(GaitPlannerTest, ARaisedSwingPeaksHigherHalfwayToItsLandingAndLandsAsPlanned) {
  GaitParams params;
  GaitPlanner planner(params, standingWalk(straightSteps()));
  GaitPlanner reference(params, standingWalk(straightSteps()));
  GaitSample s, r;
  do {
    s = planner.step();
    r = reference.step();
  } while (s.phase.kind != PhaseKind::kSingle || s.phase.step < 2 ||
           s.phase.t_s < s.phase.duration_s / 3.0);
  const int step = s.phase.step;
  const bool left_flies = s.support == SupportPhase::kRight;
  auto flying = [&](const GaitSample& g) -> const FootState& { return left_flies ? g.left : g.right; };
  // the blends start at the phase time of the last sample (the planner's last_phase_)
  const double t0 = s.phase.t_s, T = s.phase.duration_s;
  const double mid = 0.5 * (t0 + T);
  double nearest_mid = 1e300, at_mid = 0.0;  // of the samples, the one nearest the midpoint
  constexpr double kRaise = 0.015;
  planner.raiseSwing(kRaise);
  double peak = 0.0;
  bool landed = false;
  for (bool first = true; !landed; first = false) {
    s = planner.step();
    r = reference.step();
    if (s.phase.step != step || s.phase.kind != PhaseKind::kSingle) {
      // the landing, and the double support after it: as planned
      EXPECT_LT((flying(s).pose.p_W - flying(r).pose.p_W).norm(), 1e-9);
      landed = true;
      break;
    }
    const Eigen::Vector3d d = flying(s).pose.p_W - flying(r).pose.p_W;
    EXPECT_NEAR(d.head<2>().norm(), 0.0, 1e-12);
    EXPECT_GE(d.z(), -1e-12);
    EXPECT_LE(d.z(), kRaise + 1e-12);
    peak = std::max(peak, d.z());
    if (std::abs(s.phase.t_s - mid) < nearest_mid) {
      nearest_mid = std::abs(s.phase.t_s - mid);
      at_mid = d.z();
    }
    if (first) {
      EXPECT_LT((flying(s).v_W - flying(r).v_W).norm(), 1e-3);  // starts at rest
    }
  }
  EXPECT_NEAR(peak, kRaise, 1e-6);
  EXPECT_LE(nearest_mid, 0.5 * params.dt_s + 1e-12);
  EXPECT_NEAR(at_mid, kRaise, 1e-6);  // the peak is halfway, not anywhere
  // in a double support no foot flies
  while (planner.step().phase.kind != PhaseKind::kDouble) {}
  EXPECT_THROW(planner.raiseSwing(kRaise), std::logic_error);
}

}  // namespace
}  // namespace lag
