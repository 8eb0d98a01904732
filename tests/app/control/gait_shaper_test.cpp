// Gait shaping end to end (app/gait_shaper.hpp, rh1bench tune): a walk written with format
// v1's gait alone is refused by the plan check with shaping off and fits with shaping on; the
// file's own shaping attributes are kept exactly; tune turns the refused file into one that
// plans within every limit, the same way for the same seed.
#include "app/shaping/gait_shaper.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>

#include "app/plan_report/landings_text.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/sim/simulation.hpp"
#include "app/cli/tune_command.hpp"
#include "app/world/world_builder.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;

// straight at 0.5 km/h with DESIGN.md's example gait
const char* kV1Walk = R"(<scenario name="v1_walk" duration="10" version="1" expect="pass">
  <gait SHAPING step_time="0.8" double_support="0.2" com_height="0.72" swing_height="0.04"/>
  <walk>
    <step lx="0.11" ly="0.18" repeat="8"/>
    <step lx="0" ly="0.18"/>
  </walk>
</scenario>
)";

std::string writeScenario(const std::string& name, const std::string& shaping) {
  std::string text = kV1Walk;
  text.replace(text.find("SHAPING"), 7, shaping);
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

struct Planned {
  WalkPlan plan;
  ShapingReport report;
  Scenario shaped;
};

Planned planScenario(const std::string& path) {
  Planned out;
  out.shaped = parseScenarioFile(path);
  const PlacedScenario w = placeScenario(out.shaped);
  out.report = shapeScenario(out.shaped, w.m(), w.robot, w.data.get(), w.lag_model);
  out.plan = planScenarioWalk(w.m(), w.robot, out.shaped, w.data.get(), w.lag_model);
  return out;
}

// a file of the repository's scenarios/ folder
std::string scenarioFile(const std::string& relative) {
  return std::string(RH1_SOURCE_DIR) + "/scenarios/" + relative;
}

// The plan check's own plan of a shaped scenario (at the model's tick): every limit kept,
// every foot in reach.
::testing::AssertionResult plansWithinEveryLimit(const PlacedScenario& w, const Scenario& shaped) {
  const WalkPlan plan = planScenarioWalk(w.m(), w.robot, shaped, w.data.get(), w.lag_model);
  if (!plan.violations.empty())
    return ::testing::AssertionFailure() << plan.violations.front().message();
  if (plan.unreachable) return ::testing::AssertionFailure() << "a foot out of reach";
  return ::testing::AssertionSuccess();
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(GaitShaperTest, AV1WalkIsRefusedWithShapingOffAndFitsWithIt) {
  const Planned off = planScenario(writeScenario("v1_off.xml", "shaping=\"off\""));
  EXPECT_FALSE(off.report.applied);
  EXPECT_FALSE(off.plan.violations.empty());
  const Planned on = planScenario(writeScenario("v1_auto.xml", ""));
  ASSERT_TRUE(on.report.applied);
  EXPECT_TRUE(on.plan.violations.empty()) << on.plan.violations.front().message();
  EXPECT_GT(on.report.score, 0.0);
  EXPECT_GT(on.shaped.gait.toe_off_deg, 0.0);  // a quantity the file leaves open, chosen
}

TEST(GaitShaperTest, ShapingAttributesWrittenInTheFileAreKeptExactly) {
  const Planned p = planScenario(
      writeScenario("v1_given.xml", "toe_off_deg=\"17.5\" zmp_offset_x=\"-0.03\""));
  EXPECT_DOUBLE_EQ(p.shaped.gait.toe_off_deg, 17.5);
  EXPECT_DOUBLE_EQ(p.shaped.gait.zmp_offset_x, -0.03);
  for (const ShapedValue& v : p.report.values)
    if (v.attribute == "toe_off_deg" || v.attribute == "zmp_offset_x") {
      EXPECT_TRUE(v.given);
      EXPECT_FALSE(v.free);
    }
  // the user's timing is never shaped
  EXPECT_DOUBLE_EQ(p.shaped.gait.step_time, 0.8);
  EXPECT_DOUBLE_EQ(p.shaped.gait.double_support, 0.2);
}

TEST(GaitShaperTest, TuneTurnsARefusedWalkIntoOneWithinEveryLimitTheSameWayForASeed) {
  const std::string in = writeScenario("v1_tune_in.xml", "shaping=\"off\"");
  TuneArgs args;
  args.file = in;
  args.budget = 24;
  args.seed = 7;
  args.out = ::testing::TempDir() + "v1_tuned_a.xml";
  EXPECT_EQ(tuneCommand(args), 0);
  const std::string a = readFile(args.out);
  EXPECT_NE(a.find("toe_off_deg="), std::string::npos);
  // the tuned file plans within every limit as written (its shaping is off)
  const Planned tuned = planScenario(args.out);
  EXPECT_FALSE(tuned.report.applied);
  EXPECT_TRUE(tuned.plan.violations.empty());
  args.out = ::testing::TempDir() + "v1_tuned_b.xml";
  EXPECT_EQ(tuneCommand(args), 0);
  EXPECT_EQ(readFile(args.out), a);
}

// 0.19 m steps at 0.76 s (0.9 km/h), a walk at the edge of what fits
const std::string kNarrowFit = scenarioFile("newcomer/nc_straight_0.9kmh.xml");

// the first 40 plans leave a limit broken, the rescue search fits it
TEST(GaitShaperTest, TheRescueSearchFitsAWalkTheFirstPlansLeaveRefused) {
  Scenario s = parseScenarioFile(kNarrowFit);
  const PlacedScenario w = placeScenario(s);
  ShapingOptions no_rescue;
  no_rescue.rescue_budget = 0;
  no_rescue.com_dips.rounds = 0;  // nor the COM dips that come after every search
  Scenario first = s;
  const ShapingReport refused =
      shapeScenario(first, w.m(), w.robot, w.data.get(), w.lag_model, no_rescue);
  EXPECT_LT(refused.score, 0.0);
  EXPECT_LE(refused.evaluations, no_rescue.budget);
  // Subplex's first point is the start, planned already: asked for again, not planned again
  EXPECT_GE(refused.repeats, 1);
  EXPECT_LT(refused.plans(), refused.evaluations);
  Scenario rescued = s;
  const ShapingReport fitted = shapeScenario(rescued, w.m(), w.robot, w.data.get(), w.lag_model);
  EXPECT_GT(fitted.score, 0.0);
  EXPECT_GT(fitted.evaluations, no_rescue.budget);
  // the local search with each limit a constraint fits it; the global one is not needed
  const ShapingOptions defaults;
  EXPECT_TRUE(fitted.rescue.ran);
  EXPECT_TRUE(fitted.rescue.fitted);
  EXPECT_GT(fitted.rescue.local_plans, 0);
  EXPECT_LE(fitted.rescue.local_plans, defaults.rescue_local_budget);
  EXPECT_EQ(fitted.rescue.global_plans, 0);
  EXPECT_NE(shapingSummary(fitted).find("rescue:"), std::string::npos);
  EXPECT_TRUE(plansWithinEveryLimit(w, rescued));
}

// 0.2 m steps of 1.2 s: the first try (first search and rescue) ends with a foot out of reach,
// its plans scored by the first tick's shortfall; the retry, scoring the walk's worst
// shortfall, fits it, and its plan keeps every limit. Without the retry it is refused.
TEST(GaitShaperTest, TheRetryScoringTheWorstReachShortfallFitsWhatTheFirstTryLeavesOutOfReach) {
  Scenario s = parseScenarioFile(scenarioFile("newcomer/nc_straight_0.2m_steps_1.2s.xml"));
  const PlacedScenario w = placeScenario(s);
  ShapingOptions no_retry;
  no_retry.worst_reach_retry = false;
  Scenario first = s;
  const ShapingReport refused =
      shapeScenario(first, w.m(), w.robot, w.data.get(), w.lag_model, no_retry);
  EXPECT_LT(refused.score, 0.0);
  EXPECT_TRUE(refused.rescue.ran);
  EXPECT_FALSE(refused.retry.ran);
  Scenario retried = s;
  const ShapingReport fitted = shapeScenario(retried, w.m(), w.robot, w.data.get(), w.lag_model);
  EXPECT_TRUE(fitted.retry.ran);
  EXPECT_TRUE(fitted.retry.early);  // before the first try's global search, which then never runs
  EXPECT_GT(fitted.score, 0.0);
  EXPECT_GT(fitted.retry.score, 0.0);
  EXPECT_GT(fitted.evaluations, fitted.retry.plans);  // both tries counted
  // and fewer than the first try alone with its global search (the retry comes before it)
  EXPECT_LT(fitted.evaluations, refused.evaluations);
  EXPECT_NE(shapingSummary(fitted).find("retry:"), std::string::npos);
  EXPECT_TRUE(plansWithinEveryLimit(w, retried));
}

// The rescue's constrained local search starts again from its best while a run gains: up the
// 8 deg ramp across a plateau the first run ends at -0.79 and the second fits, so no global
// search is needed (CRS2 had found nothing better than -0.79 in 106 plans).
TEST(GaitShaperTest, TheRescuesLocalSearchStartsAgainWhileItGains) {
  Scenario s = parseScenarioFile(scenarioFile("newcomer/nc_ramp_8deg_plateau.xml"));
  const PlacedScenario w = placeScenario(s);
  const ShapingOptions options;
  const ShapingReport r = shapeScenario(s, w.m(), w.robot, w.data.get(), w.lag_model, options);
  ASSERT_TRUE(r.rescue.ran);
  EXPECT_TRUE(r.rescue.fitted);
  EXPECT_GT(r.score, 0.0);
  EXPECT_GT(r.rescue.local_plans, options.rescue_local_budget);  // a second run
  EXPECT_EQ(r.rescue.global_plans, 0);
  EXPECT_FALSE(r.retry.ran);
  EXPECT_TRUE(plansWithinEveryLimit(w, s));
}

// A first try that ends inside every limit, only short of a target margin, is a fit for the
// plan check: it is not retried. The step onto the 3 cm platform started out of reach and ends
// at -0.03 (toe bearing) inside every limit; its retry had found nothing better in 76 plans.
TEST(GaitShaperTest, AFirstTryInsideEveryLimitIsNotRetried) {
  Scenario s = parseScenarioFile(scenarioFile("newcomer/nc_platform_up_3cm.xml"));
  // written as 0, the lifting foot keeps its share to the lift-off: the walk as it was shaped
  // before the rule between levels (0.8), whose rescue ends inside every limit, short of a
  // target (with the rule it fits outright)
  s.gait.zmp_transfer_early = 0.0;
  s.gait.given.insert("zmp_transfer_early");
  const PlacedScenario w = placeScenario(s);
  const ShapingReport r = shapeScenario(s, w.m(), w.robot, w.data.get(), w.lag_model);
  ASSERT_EQ(r.binding_start, "reach");
  ASSERT_TRUE(r.rescue.ran);
  ASSERT_LE(r.score, 0.0);  // the case this test is about: short of a target, not of a limit
  EXPECT_TRUE(lag::withinPlanLimits(r.usage));
  EXPECT_FALSE(r.retry.ran);
  EXPECT_EQ(shapingSummary(r).find("retry:"), std::string::npos);
}

// Planned on past a foot out of reach, a plan gives the walk's worst shortfall, at least the
// first tick's; by default it stops there and gives none.
TEST(GaitShaperTest, APlanOnPastAFootOutOfReachGivesTheWalksWorstShortfall) {
  Scenario s = parseScenarioFile(scenarioFile("expected_fail/walk_step_too_long.xml"));
  s.gait.shaping_auto = false;
  const PlacedScenario w = placeScenario(s);
  const WalkPlan stopped = planScenarioWalk(w.m(), w.robot, s, w.data.get(), w.lag_model, 0.004);
  ASSERT_TRUE(stopped.unreachable);
  EXPECT_TRUE(std::isnan(stopped.max_reach_shortfall_m));
  const WalkPlan on =
      planScenarioWalk(w.m(), w.robot, s, w.data.get(), w.lag_model, 0.004, {}, true);
  ASSERT_TRUE(on.unreachable);
  const double first = on.unreachable->distance_m - on.unreachable->reach_m;
  EXPECT_EQ(on.unreachable->t_s, stopped.unreachable->t_s);
  // the 0.6 m steps take the ankle centimetres past the leg's 0.58 m, the first tick (one
  // 4 ms tick's travel) a few millimetres
  EXPECT_GT(first, 0.0);
  EXPECT_GT(on.max_reach_shortfall_m, 0.02);
  EXPECT_GT(on.max_reach_shortfall_m, 5 * first);
}

// The same walk from the rules' start alone (no first search): its foot 0.5 mm out of reach.
// The rescue first lowers com_height by bisection until it reaches, then fits the rest.
TEST(GaitShaperTest, TheRescueLowersTheComIntoReachFirst) {
  Scenario s = parseScenarioFile(kNarrowFit);
  const PlacedScenario w = placeScenario(s);
  ShapingOptions from_the_start;
  from_the_start.budget = 1;
  from_the_start.com_dips.rounds = 0;  // the rescue's own bisection, without the dips after it
  Scenario start = s;
  ShapingOptions nothing = from_the_start;
  nothing.rescue_budget = 0;
  const ShapingReport refused =
      shapeScenario(start, w.m(), w.robot, w.data.get(), w.lag_model, nothing);
  ASSERT_EQ(refused.binding, "reach");
  const double rule_com = start.gait.com_height.value();
  Scenario rescued = s;
  const ShapingReport fitted =
      shapeScenario(rescued, w.m(), w.robot, w.data.get(), w.lag_model, from_the_start);
  EXPECT_GE(fitted.rescue.reach_plans, 3);  // its lowest, then halving towards the start
  EXPECT_LE(fitted.rescue.reach_plans, 8);
  EXPECT_TRUE(fitted.rescue.fitted);
  EXPECT_GT(fitted.score, 0.0);
  // where the bisection stopped, the rules' walk reaches; 2 mm higher (twice its tolerance)
  // it does not
  const double reaching = fitted.rescue.reach_com_height_m;
  ASSERT_TRUE(std::isfinite(reaching));
  EXPECT_LT(reaching, rule_com);
  Scenario at = start;
  at.gait.com_height = reaching;
  EXPECT_FALSE(planScenarioWalk(w.m(), w.robot, at, w.data.get(), w.lag_model, 0.004).unreachable);
  at.gait.com_height = reaching + 0.002;
  EXPECT_TRUE(planScenarioWalk(w.m(), w.robot, at, w.data.get(), w.lag_model, 0.004).unreachable);
}

// Up the 10° ramp the first search ends with a foot out of reach, at a best whose toe-off
// (27.5°) and ZMP point went where the shortfall alone led. Lowered into reach from the rules'
// values instead, the search with each limit a constraint fits it, and the global search is
// not needed (from the first search's best it found no fit, and CRS2 took 129 plans more).
TEST(GaitShaperTest, TheRescueLowersTheComFromTheRulesValuesAndFitsTheTenDegreeClimbLocally) {
  Scenario s = parseScenarioFile(scenarioFile("ramp_up_10deg.xml"));
  const PlacedScenario w = placeScenario(s);
  const ShapingReport r = shapeScenario(s, w.m(), w.robot, w.data.get(), w.lag_model);
  ASSERT_TRUE(r.rescue.ran);
  EXPECT_EQ(r.rescue.first_binding, "reach");
  EXPECT_GT(r.rescue.reach_plans, 0);
  EXPECT_TRUE(std::isfinite(r.rescue.reach_com_height_m));
  EXPECT_TRUE(r.rescue.fitted);
  EXPECT_EQ(r.rescue.global_plans, 0);
  EXPECT_GT(r.score, 0.0);
}

// four 5 cm steps on the flat, an easy walk: every target kept at once, every foot in reach
std::string writeShortSteps(const std::string& name, const std::string& step_time) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << R"(<scenario name="short_steps" duration="8" version="1">
  <gait step_time=")" << step_time << R"(" double_support="0.2" swing_height="0.03"/>
  <walk>
    <step lx="0.05" ly="0.18" repeat="4"/>
    <step lx="0" ly="0.18"/>
  </walk>
</scenario>
)";
  return path;
}

// 0.2 m steps at 1.0 s on the flat, a walk whose shaping takes the fine stage
std::string writeLongSteps() {
  const std::string path = ::testing::TempDir() + "long_steps.xml";
  std::ofstream(path) << R"(<scenario name="long_steps" duration="16" version="1">
  <gait step_time="1.0" double_support="0.2" swing_height="0.04"/>
  <walk>
    <step lx="0.12" ly="0.18"/>
    <step lx="0.2" ly="0.18" repeat="5"/>
    <step lx="0" ly="0.18"/>
  </walk>
</scenario>
)";
  return path;
}

// The long steps: the coarse (4 ms) search fits them (0.31), the plan at the model's 1 ms tick
// is 0.2 mm out of reach; the stage at 1 ms finds values that fit there too
TEST(GaitShaperTest, AWalkTheCoarseSearchFitsIsNotRefusedAtTheModelsTick) {
  Scenario s = parseScenarioFile(writeLongSteps());
  const PlacedScenario w = placeScenario(s);
  ShapingOptions coarse_only;
  coarse_only.fine_budget = 0;
  Scenario coarse = s;
  EXPECT_GT(shapeScenario(coarse, w.m(), w.robot, w.data.get(), w.lag_model, coarse_only).score,
            0.0);
  EXPECT_TRUE(planScenarioWalk(w.m(), w.robot, coarse, w.data.get(), w.lag_model).unreachable);
  Scenario fine = s;
  EXPECT_GT(shapeScenario(fine, w.m(), w.robot, w.data.get(), w.lag_model).score, 0.0);
  EXPECT_TRUE(plansWithinEveryLimit(w, fine));
}

// The fine stage's best plan is handed to the plan check (ShapingReport::plan) instead of
// being planned again: it must be the plan the shaped scenario gives, sample for sample.
TEST(GaitShaperTest, TheFineStagesPlanIsThePlanOfTheShapedWalk) {
  Scenario s = parseScenarioFile(writeLongSteps());
  const PlacedScenario w = placeScenario(s);
  ShapingReport report = shapeScenario(s, w.m(), w.robot, w.data.get(), w.lag_model);
  ASSERT_TRUE(report.plan.has_value());
  const WalkPlan again = planScenarioWalk(w.m(), w.robot, s, w.data.get(), w.lag_model);
  const WalkPlan& kept = *report.plan;
  ASSERT_EQ(kept.samples.size(), again.samples.size());
  ASSERT_EQ(kept.joints.size(), again.joints.size());
  size_t differ = 0;
  for (size_t k = 0; k < kept.joints.size(); ++k)
    if (kept.joints[k].q != again.joints[k].q || kept.joints[k].tau != again.joints[k].tau)
      ++differ;
  EXPECT_EQ(differ, 0u) << "of " << kept.joints.size() << " ticks";
  EXPECT_EQ(kept.min_dynamic_zmp_margin, again.min_dynamic_zmp_margin);
  EXPECT_EQ(kept.min_leg_reach_margin_m, again.min_leg_reach_margin_m);
  EXPECT_EQ(kept.violations.size(), again.violations.size());

  // a walk that keeps every target at once has no fine stage, and nothing to hand over
  Scenario easy = parseScenarioFile(writeShortSteps("short_steps.xml", "0.8"));
  const PlacedScenario we = placeScenario(easy);
  const ShapingReport none = shapeScenario(easy, we.m(), we.robot, we.data.get(), we.lag_model);
  EXPECT_GE(none.score, 0.999);
  EXPECT_FALSE(none.plan.has_value());
}

// A walk forwards that a command turns backwards: the steps it turns land toe first, as the
// file's own steps backwards would (toe_off_reversed 3, "backwards"); without the command no
// step goes back and the rule is 0.
TEST(GaitShaperTest, StepsACommandTurnsBackwardsLandToeFirst) {
  std::string text = kV1Walk;
  text.replace(text.find("SHAPING"), 7, "");
  const std::string plain_path = ::testing::TempDir() + "v1_forwards.xml";
  std::ofstream(plain_path) << text;
  text.replace(text.find("</scenario>"), 11,
               "<events><command at=\"3.0\" lx=\"-0.08\"/></events></scenario>");
  const std::string reversed_path = ::testing::TempDir() + "v1_reversed.xml";
  std::ofstream(reversed_path) << text;
  auto reversedRule = [](const ShapingReport& r) {
    for (const ShapedValue& v : r.values)
      if (v.attribute == "toe_off_reversed") return v.value;
    return -1.0;
  };
  const Planned plain = planScenario(plain_path);
  EXPECT_EQ(reversedRule(plain.report), 0.0);
  const Planned reversed = planScenario(reversed_path);
  EXPECT_EQ(reversedRule(reversed.report), 3.0);
  EXPECT_TRUE(reversed.shaped.gait.toe_off_reversed_backward_only);
  EXPECT_TRUE(reversed.plan.violations.empty());
  EXPECT_FALSE(reversed.plan.unreachable.has_value());
  // in the plan, each landing's pitch in its swing's last tick: flat before the command,
  // toe down (a positive pitch) for the steps it turned backwards
  int flat_before = 0, toe_first_after = 0;
  const std::vector<lag::GaitSample>& samples = reversed.plan.samples;
  for (size_t k = 1; k < samples.size(); ++k) {
    const lag::GaitSample& last = samples[k - 1];
    if (last.phase.kind != lag::PhaseKind::kSingle ||
        samples[k].phase.kind != lag::PhaseKind::kDouble)
      continue;
    const lag::FootState& swing =
        last.support == lag::SupportPhase::kLeft ? last.right : last.left;
    const double pitch = swing.pose.rpy.y();
    if (last.t_s < 3.0) flat_before += std::abs(pitch) < 1e-6;
    if (last.t_s > 4.0) toe_first_after += pitch > 0.01;
  }
  EXPECT_GE(flat_before, 2);
  EXPECT_GE(toe_first_after, 3);
  // plan's "landings:" line says the same
  EXPECT_EQ(toeFirstLandingsText(plain.plan), "");
  EXPECT_EQ(toeFirstLandingsText(reversed.plan).rfind("toe first at steps ", 0), 0u)
      << toeFirstLandingsText(reversed.plan);
}

// The landings line from a plan's samples: each swing's last tick toe down or level against
// the same foot at the end of the double support after it (on a slope, step 5: toe up 5 deg
// once down, toe up less in the swing's last tick).
TEST(GaitShaperTest, TheLandingsLineListsTheToeFirstStepsAsRanges) {
  WalkPlan plan;
  const double at_landing[] = {0.0, 0.1, 0.1, 0.0, -0.04};
  const double once_down[] = {0.0, 0.0, 0.0, 0.0, -0.087};
  for (int step = 1; step <= 5; ++step) {
    lag::GaitSample swing;
    swing.phase.kind = lag::PhaseKind::kSingle;
    swing.phase.step = step;
    swing.support = step % 2 ? lag::SupportPhase::kLeft : lag::SupportPhase::kRight;
    lag::FootState& foot = step % 2 ? swing.right : swing.left;
    foot.pose.rpy.y() = at_landing[step - 1];
    lag::GaitSample landed = swing, down = swing;
    landed.phase.kind = down.phase.kind = lag::PhaseKind::kDouble;
    (step % 2 ? down.right : down.left).pose.rpy.y() = once_down[step - 1];
    plan.samples.push_back(swing);
    plan.samples.push_back(landed);
    plan.samples.push_back(down);
  }
  EXPECT_EQ(toeFirstLandingsText(plan),
            "toe first at steps 2-3, 5 of the 5 landings, flat at the others");
}

// What the shaping chose is written out as attributes the parser reads back the same:
// toe_off_reversed's values among them (2: on the steps down only, "descents"; 3: on the steps
// backwards only, "backwards").
TEST(GaitShaperTest, TheWrittenToeFirstLandingsReadBackTheSame) {
  const Scenario s = parseScenarioFile(writeScenario("v1_written.xml", ""));
  for (const double value : {3.0, 2.0, 1.0}) {
    const bool down_only = value == 2.0, backward_only = value == 3.0;
    ShapingReport report;
    ShapedValue v;
    v.attribute = "toe_off_reversed";
    v.value = value;
    report.values.push_back(v);
    const Scenario back = parseScenarioText(writeShapedScenario(s, report), "written.xml");
    EXPECT_TRUE(back.gait.toe_off_reversed) << value;
    EXPECT_EQ(back.gait.toe_off_reversed_down_only, down_only) << value;
    EXPECT_EQ(back.gait.toe_off_reversed_backward_only, backward_only) << value;
    EXPECT_FALSE(back.gait.shaping_auto);
  }
}

// Dips that bring every leg into reach but leave the walk refused: the summary says what
// bound the shaping with them, and how far.
TEST(GaitShaperTest, TheSummaryNamesWhatBindsAWalkRefusedWithItsComDips) {
  ShapingReport r;
  r.applied = true;
  r.com_dips.dips_m = {0.0, 0.012, 0.0};
  r.com_dips.excess_before_m = 0.008;
  r.com_dips.excess_after_m = -0.002;
  r.com_dips.refused_binding = "range";
  r.com_dips.refused_score = -1.81;
  const std::string text = shapingSummary(r);
  EXPECT_NE(text.find("tried at 1 of 3 steps (2)"), std::string::npos) << text;
  EXPECT_NE(text.find("shaped with them the walk is refused all the same (-1.81, binding range)"),
            std::string::npos)
      << text;
}

// 7 cm stairs climbed step-to on 0.28 m treads at 1.3 s steps: each lead foot lands a tread
// ahead of the other, and every search (first search, rescue, retry) leaves it refused.
// Measured at the rules' values, COM dips at the three long steps (7, 9, 11) bring every leg
// short of full stretch; shaped again with them the walk keeps every limit. The tuned file
// writes them out, and they read back the same.
const char* kStepToClimb = R"(<scenario name="step_to_7cm_028" duration="30" version="1">
  <terrain>
    <stairs x="0.60" count="3" rise="0.07" tread="0.28" width="1.6"/>
    <box pos="2.04 0 0.105" size="0.6 0.8 0.105"/>
  </terrain>
  <gait step_time="1.3" double_support="0.25" swing_height="0.05"/>
  <walk terrain="follow">
    <step lx="0.1" ly="0.18" repeat="4"/>
    <step lx="0.03" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.28" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.28" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.28" ly="0.18"/>
    <step lx="0" ly="0.18"/>
    <step lx="0.1" ly="0.18" repeat="2"/>
    <step lx="0" ly="0.18"/>
  </walk>
</scenario>
)";

TEST(GaitShaperTest, ComDipsAtTheLongStepsFitAClimbEverySearchLeavesOutOfReach) {
  const std::string path = ::testing::TempDir() + "step_to_7cm_028.xml";
  std::ofstream(path) << kStepToClimb;
  const Scenario written = parseScenarioFile(path);
  const PlacedScenario w = placeScenario(written);
  ShapingOptions no_dips;
  no_dips.com_dips.rounds = 0;
  Scenario refused = written;
  const ShapingReport without =
      shapeScenario(refused, w.m(), w.robot, w.data.get(), w.lag_model, no_dips);
  EXPECT_FALSE(lag::withinPlanLimits(without.usage));
  EXPECT_TRUE(without.retry.ran);  // the retry too leaves it refused

  Scenario s = written;
  const ShapingReport r = shapeScenario(s, w.m(), w.robot, w.data.get(), w.lag_model);
  ASSERT_TRUE(r.com_dips.kept);
  EXPECT_EQ(r.binding_start, "reach");
  EXPECT_GT(r.com_dips.excess_before_m, 0.0);  // past full stretch at the rules' values
  EXPECT_LT(r.com_dips.excess_after_m, 0.0);   // short of it with the dips
  ASSERT_EQ(r.com_dips.dips_m.size(), 15u);    // one per step
  for (size_t n = 0; n < r.com_dips.dips_m.size(); ++n) {
    const bool long_step = n + 1 == 7 || n + 1 == 9 || n + 1 == 11;
    if (long_step) {
      EXPECT_GT(r.com_dips.dips_m[n], 0.005) << "step " << n + 1;
      EXPECT_LE(r.com_dips.dips_m[n], ComDipOptions{}.max_dip_m) << "step " << n + 1;
    } else {
      EXPECT_EQ(r.com_dips.dips_m[n], 0.0) << "step " << n + 1;
    }
  }
  EXPECT_EQ(s.gait.com_dips, r.com_dips.dips_m);  // the walk run plans is the shaped one
  EXPECT_TRUE(plansWithinEveryLimit(w, s));
  EXPECT_NE(shapingSummary(r).find("com dips:        after a first try left a foot out of "
                                   "reach, 3 of 15 steps (7, 9, 11)"),
            std::string::npos)
      << shapingSummary(r);

  // tune's file (shaping off, every value written out) plans the same walk
  Scenario shaped_file = written;
  const Scenario back = parseScenarioText(writeShapedScenario(shaped_file, r), "tuned.xml");
  ASSERT_EQ(back.gait.com_dips.size(), r.com_dips.dips_m.size());
  for (size_t n = 0; n < back.gait.com_dips.size(); ++n)
    EXPECT_NEAR(back.gait.com_dips[n], r.com_dips.dips_m[n], 1e-8) << "step " << n + 1;
  EXPECT_FALSE(back.gait.shaping_auto);
  EXPECT_TRUE(plansWithinEveryLimit(w, back));
}

// A walk in reach as it stands gets no dips, for one plan that says so.
TEST(GaitShaperTest, AWalkInReachGetsNoComDips) {
  const Scenario s = parseScenarioFile(writeShortSteps("short_steps_in_reach.xml", "1.0"));
  const PlacedScenario w = placeScenario(s);
  const ComDipFit fit = fitComDips(s, w.m(), w.robot, w.data.get(), w.lag_model, 0.004, {});
  EXPECT_EQ(fit.plans, 1);
  EXPECT_TRUE(fit.dips_m.empty());
  EXPECT_LT(fit.excess_before_m, 0.0);
}

TEST(GaitShaperTest, TuneRefusesBadInputWithExitTwo) {
  TuneArgs args;
  args.file = ::testing::TempDir() + "no_such_scenario.xml";
  args.out = ::testing::TempDir() + "never.xml";
  EXPECT_EQ(tuneCommand(args), 2);
  args.file = writeScenario("v1_tune_bad_out.xml", "");
  args.out = "/nonexistent-dir/tuned.xml";
  EXPECT_EQ(tuneCommand(args), 2);
}

}  // namespace
}  // namespace rh1
