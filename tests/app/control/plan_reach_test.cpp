// Out of reach is a finding: a stance widened past what the legs reach
// (expected_fail/side_step_out_of_reach.xml) is refused by the plan check at the step whose
// foot the leg cannot reach, named with its file and line, by `run`, `plan` and
// `validate --plan` alike; and no figure computed from the missed foot is printed.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <regex>
#include <string>

#include "app/shaping/plan_check.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/sim/simulation.hpp"
#include "tests/app/cli/cli_run.hpp"
#include "lag/whole_body/plan_checks.hpp"
#include "lag/whole_body/whole_body_reference.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

const std::string kSideStep =
    std::string(RH1_SOURCE_DIR) + "/scenarios/expected_fail/side_step_out_of_reach.xml";
// its fourth step, the second 0.40 m one: the right foot, which the right leg cannot reach
const std::string kFinding = "r foot out of reach at step 4 (" + kSideStep + ":13): ";

class PlanReach : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { installMujocoHandlers(); }
  fs::path scratch() {
    const fs::path dir = fs::path(::testing::TempDir()) / "plan_reach";
    fs::create_directories(dir);
    return dir;
  }
};

// the number `pattern`'s one group matches in `text` (NaN: none)
double figure(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) return std::nan("");
  return std::stod(m[1]);
}

TEST_F(PlanReach, ThePlanStopsAtTheFirstFootOutOfReachAndKeepsOnlyRealFigures) {
  const Scenario as_written = parseScenarioFile(kSideStep);
  Scenario s = as_written;
  const PlacedScenario world = placeScenario(s);
  const PlanCheck check = checkPlan(s, as_written, world.m(), world.robot, world.data.get(),
                                    world.lag_model, /*suggest_fit=*/false);
  const WalkPlan& plan = check.plan;
  ASSERT_TRUE(plan.unreachable);
  EXPECT_EQ(plan.unreachable->step, 4);
  EXPECT_EQ(plan.unreachable->side, lag::Side::kRight);
  EXPECT_EQ(plan.unreachable_where, kSideStep + ":13");
  EXPECT_GT(plan.unreachable->distance_m, plan.unreachable->reach_m);
  EXPECT_NEAR(plan.unreachable->reach_m, 0.58, 1e-9);  // thigh + shank of the Rh-1

  // the figures cover the ticks before it only, and are those of a robot that reaches its feet
  ASSERT_FALSE(plan.joints.empty());
  EXPECT_LT(plan.samples.back().t_s, plan.unreachable->t_s);
  const lag::PeakUsage peak =
      lag::peakUsage(plan.joints, lagJointLimits(world.lag_model, world.robot));
  EXPECT_LT(peak.torque_ratio, 2.0);
  EXPECT_LT(peak.speed_ratio, 2.0);
  EXPECT_GT(plan.min_dynamic_zmp_margin, -0.2);  // [m] within a sole's length of the support

  ASSERT_FALSE(check.failures.empty());
  EXPECT_EQ(check.failures.front().criterion, Criterion::kJointLimits);
  EXPECT_THAT(check.failures.front().detail, HasSubstr(kFinding));
  EXPECT_THAT(check.failures.front().detail, HasSubstr(", the leg reaches 0.5800 m ("));
}

TEST_F(PlanReach, PlanPrintsTheFindingAndNoUnrealFigure) {
  const testing::CliRun r = testing::runCli({"plan", kSideStep}, scratch());
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_THAT(r.err, HasSubstr("rh1bench: " + kFinding));
  EXPECT_THAT(r.out, HasSubstr(", puts a foot out of reach at t = "));
  // (NaN, a missing line, fails these too)
  EXPECT_LT(figure(r.out, "peak torque: .* = ([0-9.]+) x nominal"), 2.0) << r.out;
  EXPECT_LT(std::abs(figure(r.out, "dynamic ZMP: +(-?[0-9.]+) mm")), 200.0) << r.out;
  // the nearest fit narrows the stance towards the standing width
  EXPECT_THAT(r.err, ::testing::ContainsRegex(
                         "nearest change that fits: steps 0\\.[0-9]{3} m apart fit \\(the widest "
                         "asked: 0\\.400 m\\)"));
}

TEST_F(PlanReach, RunAndValidatePlanFailItWithTheFinding) {
  const testing::CliRun run = testing::runCli({"run", kSideStep}, scratch());
  EXPECT_EQ(run.code, 0) << run.err;  // expected to fail for joint_limits, and it does
  EXPECT_THAT(run.out, HasSubstr("failed joint_limits: value "));
  EXPECT_THAT(run.out, HasSubstr("the plan puts a foot out of reach before any physics: " +
                                 kFinding));

  // without the nearest fit's search (the suite's walks expected to fail): the same finding,
  // and where to find the fit
  const testing::CliRun quick = testing::runCli({"run", "--no-nearest-fit", kSideStep}, scratch());
  EXPECT_EQ(quick.code, 0) << quick.err;
  EXPECT_THAT(quick.out, HasSubstr("the plan puts a foot out of reach before any physics: " +
                                   kFinding));
  EXPECT_THAT(quick.out, HasSubstr("the nearest change that fits was not searched"));
  EXPECT_THAT(quick.out, ::testing::Not(HasSubstr("nearest change that fits: ")));
  EXPECT_THAT(run.out, HasSubstr("nearest change that fits: "));

  const testing::CliRun plain = testing::runCli({"validate", kSideStep}, scratch());
  EXPECT_EQ(plain.code, 0) << plain.err;  // the file and its world are fine

  const testing::CliRun planned = testing::runCli({"validate", "--plan", kSideStep}, scratch());
  EXPECT_EQ(planned.code, 1);
  EXPECT_THAT(planned.err, HasSubstr("rh1bench: " + kFinding));
  EXPECT_THAT(planned.out, HasSubstr(": the plan is refused (side_step_out_of_reach)"));
}

// The leg's reach margin is the closed form of the knee's bend: with thigh a and shank b,
// the hip-to-ankle distance is sqrt(a² + b² + 2ab·cos q_knee), short of a + b.
TEST_F(PlanReach, TheLegReachMarginIsHowFarTheBentKneeKeepsTheAnkleInside) {
  const Scenario as_written =
      parseScenarioFile(std::string(RH1_SOURCE_DIR) + "/scenarios/walk_slow.xml");
  Scenario s = as_written;
  const PlacedScenario world = placeScenario(s);
  const PlanCheck check = checkPlan(s, as_written, world.m(), world.robot, world.data.get(),
                                    world.lag_model, /*suggest_fit=*/false);
  const WalkPlan& plan = check.plan;
  ASSERT_FALSE(plan.configs.empty());
  const lag::WholeBodyLayout layout = lag::WholeBodyLayout::fromTree(world.lag_model.tree);
  double least = 1e9, least_t = 0;
  for (size_t i = 0; i < plan.configs.size(); ++i) {
    for (const lag::LegChain* leg : {&layout.left, &layout.right}) {
      const double a = leg->thigh_m, b = leg->shank_m;
      const double q = plan.configs[i].q[leg->joints[3]];
      const double margin = a + b - std::sqrt(a * a + b * b + 2 * a * b * std::cos(q));
      if (margin < least) least = margin, least_t = plan.samples[i].t_s;
    }
  }
  EXPECT_NEAR(plan.min_leg_reach_margin_m, least, 1e-6);
  EXPECT_NEAR(plan.min_leg_reach_margin_t, least_t, 1e-9);
  EXPECT_GT(least, 0.005);  // walk_slow keeps its knees well bent: the shaping's 5 mm target
}

}  // namespace
}  // namespace rh1
