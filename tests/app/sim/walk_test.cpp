// Walking end to end: plans of the suite's scenarios stay inside the limits; a plan that does
// not is failed before any physics (and simulated with force); walks are deterministic; the
// walking controller never reads MuJoCo's true base state after its start.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "app/shaping/gait_shaper.hpp"
#include "app/world/lag_model_adapter.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/sim/sensor_reader.hpp"
#include "app/sim/simulation.hpp"
#include "app/control/walk_controller.hpp"
#include "app/plan/walk_plan.hpp"
#include "app/world/world_builder.hpp"
#include "app/plan_report/plan_csv.hpp"
#include "app/output/report.hpp"
#include "app/walk/step_changes.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;
const std::string kScenarios = std::string(RH1_SOURCE_DIR) + "/scenarios/";

// the scenario's walk planned from where the robot is placed, no physics, shaped as `run`
// shapes it
WalkPlan planOf(const Scenario& as_written) {
  Scenario s = as_written;
  const PlacedScenario w = placeScenario(s);
  shapeScenario(s, w.m(), w.robot, w.data.get(), w.lag_model);
  return planScenarioWalk(w.m(), w.robot, s, w.data.get(), w.lag_model);
}

// push_lateral's walk with its one push (0.1 s at mid single support) of another force
RunResult pushedWalk(const Vec3& force_N) {
  Scenario s = parseScenarioFile(kScenarios + "push_lateral.xml");
  if (s.pushes.size() != 1) throw std::runtime_error("push_lateral.xml: expected one push");
  s.pushes[0].force = force_N;
  // the fixed gait these pushes were measured on (push_lateral.xml's before the planner shaped
  // it): the tests are of the controller's push handling, not of the shaping
  s.gait.shaping_auto = false;
  s.gait.toe_off_deg = 14;
  s.gait.toe_off_lead = 0.05;
  s.gait.zmp_offset_x = -0.04;
  return runScenario(s, {});
}

class WalkTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { installMujocoHandlers(); }
};

TEST_F(WalkTest, PlanOfEveryPassingScenarioStaysInsideTheLimits) {
  int planned = 0;
  for (const auto& entry : fs::directory_iterator(kScenarios)) {
    if (entry.path().extension() != ".xml") continue;
    const Scenario s = parseScenarioFile(entry.path().string());
    if (!s.walk || s.expect != Expect::kPass) continue;
    const WalkPlan plan = planOf(s);
    EXPECT_FALSE(plan.unreachable) << s.name << ": a foot out of reach at step "
                                   << plan.unreachable->step;
    EXPECT_TRUE(plan.violations.empty())
        << s.name << ": " << (plan.violations.empty() ? "" : plan.violations.front().message());
    EXPECT_GT(plan.samples.size(), 1000u) << s.name;
    ++planned;
  }
  EXPECT_GE(planned, 2);
}

TEST_F(WalkTest, ImpossibleStepIsFailedBeforePhysicsNamingTheStepOutOfReach) {
  Scenario s = parseScenarioFile(kScenarios + "expected_fail/walk_step_too_long.xml");
  s.gait.shaping_auto = false;  // the fixed gait: the same plan for the shorter forced run
  const RunResult r = runScenario(s, {});
  EXPECT_FALSE(r.simulated);
  EXPECT_FALSE(r.passed);
  // the leading foot out of reach first, naming the file, the step's line and the step; then
  // one failure per kind of limit the plan breaks before it, each naming its joint
  ASSERT_GE(r.failures.size(), 1u);
  ASSERT_LE(r.failures.size(), 4u);
  EXPECT_EQ(r.failures.front().criterion, Criterion::kJointLimits);
  EXPECT_THAT(r.failures.front().detail,
              ::testing::HasSubstr("l foot out of reach at step 1 (" + kScenarios +
                                   "expected_fail/walk_step_too_long.xml:7): "));
  for (size_t i = 1; i < r.failures.size(); ++i) {
    const Failure& f = r.failures[i];
    EXPECT_TRUE(f.criterion == Criterion::kJointLimits || f.criterion == Criterion::kTorque)
        << criterionName(f.criterion);
    EXPECT_THAT(f.detail, ::testing::HasSubstr("walk_step_too_long.xml:"));
    EXPECT_THAT(f.detail, ::testing::HasSubstr("at step "));
    EXPECT_THAT(f.detail, ::testing::ContainsRegex("[lr]_(hip|knee|ankle)_"));
    EXPECT_LT(f.time, r.failures.front().time);  // before the plan stopped
    if (i > 1) {
      EXPECT_LE(r.failures[i - 1].time, f.time);  // earliest first
    }
  }
  EXPECT_EQ(r.metrics.sim_time, 0.0);
  EXPECT_TRUE(r.verdict_ok);

  RunOptions force;
  force.force = true;
  Scenario shorter = s;
  shorter.duration = 2.0;
  const RunResult forced = runScenario(shorter, force);
  EXPECT_TRUE(forced.simulated);
  EXPECT_GT(forced.metrics.sim_time, 0.5);
  ASSERT_GE(forced.failures.size(), r.failures.size());
  for (size_t i = 0; i < r.failures.size(); ++i)
    EXPECT_EQ(forced.failures[i].criterion, r.failures[i].criterion);
}

TEST_F(WalkTest, PlanCsvHasTheContractColumnsAndOneRowPerTick) {
  const Scenario s = parseScenarioFile(kScenarios + "step_in_place.xml");
  const PlacedScenario w = placeScenario(s);
  const WalkPlan plan = planScenarioWalk(w.m(), w.robot, s, w.data.get(), w.lag_model);
  const std::string path = ::testing::TempDir() + "plan.csv";
  writePlanCsv(path, plan, w.robot, {{"toe_off_deg", 12.5}, {"zmp_offset_x", -0.045}});
  std::ifstream in(path);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(
      header.rfind("t,support,zmp_ref_x,zmp_ref_y,com_x,com_y,com_z,com_ddx,com_ddy,lfoot_x", 0),
      0u);
  EXPECT_THAT(header, ::testing::HasSubstr(",rfoot_yaw,q_l_hip_yaw,"));
  // then the additions: speeds, predicted torques, the dynamics' ZMP
  EXPECT_THAT(header, ::testing::HasSubstr(",q_r_wrist_roll,qd_l_hip_yaw,"));
  EXPECT_THAT(header, ::testing::HasSubstr(",qd_r_wrist_roll,tau_l_hip_yaw,"));
  // and the step with the gait values the walk uses (the shaping's, one set per walk)
  EXPECT_THAT(header, ::testing::EndsWith(
                          ",tau_r_wrist_roll,zmp_dyn_x,zmp_dyn_y,step,shape_toe_off_deg,"
                          "shape_zmp_offset_x"));
  size_t rows = 0;
  std::string last;
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, plan.samples.size());
  EXPECT_THAT(last, ::testing::EndsWith(",12.5,-0.045"));
}

// The ZMP the planned whole-body motion needs, against the support the plan stands on: well
// inside for a walk whose reference sits at the sole centre, and that much nearer the heel
// when the reference is moved 8 cm back (the margin is a real distance, not a constant).
TEST_F(WalkTest, PlanReportsHowFarInsideItsSupportTheDynamicZmpStays) {
  auto marginFor = [](const std::string& gait) {
    const Scenario s =
        parseScenarioText("<scenario name=\"w\" duration=\"12\" version=\"1\"><gait " + gait +
                              "/><walk><step lx=\"0.1\" ly=\"0.18\" repeat=\"6\"/><step lx=\"0\" "
                              "ly=\"0.18\"/></walk></scenario>",
                          "w.xml");
    return planOf(s).min_dynamic_zmp_margin;
  };
  const double centred = marginFor("step_time=\"0.8\" double_support=\"0.2\"");
  const double back = marginFor("step_time=\"0.8\" double_support=\"0.2\" zmp_offset_x=\"-0.08\"");
  EXPECT_GT(centred, 0.045);  // the sole's half width is 6.5 cm
  EXPECT_LT(centred, 0.065);
  EXPECT_LT(back, centred - 0.02);  // 8 cm back leaves 3 cm to the heel edge in single support
  EXPECT_GT(back, 0.0);
}

// What terrain following did to the steps as written is in the plan: off the end of a 2 cm
// board in 6 cm steps, four steps are left in place (the landings that would straddle its
// end), the largest move 6 cm; backwards down 8 cm stairs in even steps none is; on flat
// ground nothing is followed.
TEST_F(WalkTest, PlanSaysWhatTerrainFollowingDidToTheSteps) {
  const WalkPlan board = planOf(parseScenarioFile(kScenarios + "newcomer/nc_board_off_2cm.xml"));
  EXPECT_TRUE(board.terrain_moves.followed);
  EXPECT_EQ(board.terrain_moves.steps, 12);
  EXPECT_EQ(board.terrain_moves.marking_time, 4);
  EXPECT_EQ(board.terrain_moves.moved, 6);
  EXPECT_NEAR(board.terrain_moves.largest_m, 0.06, 1e-9);
  const WalkPlan stairs =
      planOf(parseScenarioFile(kScenarios + "newcomer/nc_stairs_down_backwards_8cm.xml"));
  EXPECT_EQ(stairs.terrain_moves.marking_time, 0);
  EXPECT_GT(stairs.terrain_moves.largest_m, 0.10);  // reaching on down a tread
  const WalkPlan flat = planOf(parseScenarioFile(kScenarios + "walk_slow.xml"));
  EXPECT_FALSE(flat.terrain_moves.followed);
}

// `run` carries the same count into its summary and report, and warns of the steps left in
// place: the walk judged is not the one written (a walk that marked time on 8 cm stairs
// passed unnoticed before d446e39). Two seconds of each walk are enough: the count is the plan's.
TEST_F(WalkTest, ARunSaysWhatTerrainFollowingDidToTheSteps) {
  Scenario board = parseScenarioFile(kScenarios + "newcomer/nc_board_off_2cm.xml");
  board.duration = 2.0;
  const RunResult r = runScenario(board, {});
  EXPECT_EQ(r.terrain_moves.marking_time, 4);
  const nlohmann::json report = reportJson(board, r);
  EXPECT_EQ(report["terrain_follow"]["steps"], 12);
  EXPECT_EQ(report["terrain_follow"]["moved"], 6);
  EXPECT_EQ(report["terrain_follow"]["marking_time"], 4);
  EXPECT_NEAR(report["terrain_follow"]["largest_move"].get<double>(), 0.06, 1e-9);
  ASSERT_EQ(report["warnings"].size(), 1u);
  EXPECT_THAT(report["warnings"][0].get<std::string>(),
              ::testing::HasSubstr("left 4 of the 12 steps in place beside the other foot"));
  const std::string summary = summaryText(board, r);
  EXPECT_THAT(summary, ::testing::HasSubstr("terrain follow: 6 of 12 landings moved"));
  EXPECT_THAT(summary, ::testing::HasSubstr("warning: terrain following left 4"));

  Scenario flat = parseScenarioFile(kScenarios + "walk_slow.xml");
  flat.duration = 1.0;
  const RunResult f = runScenario(flat, {});
  const nlohmann::json flat_report = reportJson(flat, f);
  EXPECT_TRUE(flat_report["terrain_follow"].is_null());
  EXPECT_TRUE(flat_report["warnings"].empty());
  EXPECT_THAT(summaryText(flat, f), ::testing::Not(::testing::HasSubstr("terrain follow")));
}

// The plan check tells the controller how fast each step's swing knee is planned to turn
// (WalkSetup::swing_knee_speed_ratio): one figure per step, 0 where no foot swings.
TEST_F(WalkTest, PlanGivesEachStepsSwingKneeSpeed) {
  Scenario s = parseScenarioFile(kScenarios + "walk_slow.xml");
  const PlacedScenario w = placeScenario(s);
  shapeScenario(s, w.m(), w.robot, w.data.get(), w.lag_model);
  const WalkPlan plan = planScenarioWalk(w.m(), w.robot, s, w.data.get(), w.lag_model);
  const std::vector<double> ratio =
      swingKneeSpeedRatios(plan, lagJointLimits(w.lag_model, w.robot));
  ASSERT_FALSE(plan.samples.empty());
  EXPECT_EQ(static_cast<int>(ratio.size()), plan.samples.back().phase.step + 1);
  EXPECT_EQ(ratio.front(), 0.0);  // the start: both feet down
  int swung = 0;
  for (size_t step = 1; step < ratio.size(); ++step) {
    if (ratio[step] == 0.0) continue;  // the end's closing
    ++swung;
    EXPECT_GT(ratio[step], 0.1) << step;
    EXPECT_LT(ratio[step], 1.0) << step;
  }
  EXPECT_GE(swung, static_cast<int>(ratio.size()) - 3);
}

// Pushed 5 N·s from behind at 8.3 s, a straight walk of 0.8 s steps moves two landings. The
// second is moved early in its swing and raised; raised the full 1.5 cm over a swing whose
// knee the plan runs at 0.89 x its speed limit, the knee met 1.01 x. The raise comes down no
// faster than that knee's headroom allows, and the walk passes.
TEST_F(WalkTest, ARaisedSwingLeavesTheKneeWithinItsSpeed) {
  const Scenario s = parseScenarioText(R"(<scenario name="straight_pushed_from_behind" duration="20" version="1" expect="pass">
  <gait step_time="0.8" double_support="0.2" swing_height="0.04"/>
  <walk>
    <step lx="0.06" ly="0.18"/>
    <step lx="0.12" ly="0.18" repeat="20"/>
    <step lx="0" ly="0.18"/>
  </walk>
  <events><push at="8.3" body="torso" force="50 0 0" duration="0.1"/></events>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict" max_torque_ratio="1.0" max_final_error="0.10"/>
</scenario>)",
                                       "straight_pushed_from_behind.xml");
  const RunResult r = runScenario(s, {});
  EXPECT_TRUE(r.passed) << (r.failures.empty() ? "" : r.failures.front().detail);
  EXPECT_LT(r.metrics.max_speed_ratio, 1.0);
}

// A 10 N·s shove sideways towards the stance foot passes every criterion. The ankles answer it
// by loading that foot, and the force-split control lets them (held to the plan's split, it
// fell). The ankles are held to their rating (2.56 x with the wait alone); with that alone the
// walk fell, so the next lift-off waits for the body, and during the wait each bearing foot
// keeps its centre of pressure inside its sole (without that, 0 mm of ZMP margin at 5.07 s).
TEST_F(WalkTest, TenNewtonSecondsTowardsTheStanceFootPasses) {
  const RunResult r = pushedWalk({0, -100, 0});  // 100 N for 0.1 s
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_TRUE(r.passed) << (r.failures.empty() ? "" : r.failures.front().detail);
}

// 7.5 N·s from either side passes every criterion: the ankles' whole command is held to 0.9 x
// their rating, so the stance ankle roll gives way instead of rolling the foot (push_lateral's
// envelope stopped at 4.375 N·s from the left and 5 from the right on ankle roll torque before).
TEST_F(WalkTest, SevenAndAHalfNewtonSecondsFromEitherSidePass) {
  for (const double force_N : {75.0, -75.0}) {
    const RunResult r = pushedWalk({0, force_N, 0});
    EXPECT_TRUE(r.passed) << force_N << " N: "
                          << (r.failures.empty() ? "" : r.failures.front().detail);
    EXPECT_LE(r.metrics.torque_ratio.at("l_ankle_roll"), 0.9 + 1e-9);
    EXPECT_LE(r.metrics.torque_ratio.at("r_ankle_roll"), 0.9 + 1e-9);
  }
}

// stairs_up_6cm's walk swinging every axis at once (no vertical lift first): its toes meet the
// first riser. The plan refuses it; run anyway, the judges call the stubbed toe a fall, as
// the issue counts a sole catching an edge (the sole geom touching with a side, not its
// bottom), though nothing but the sole touched.
TEST_F(WalkTest, ToeStubbingARiserIsAFall) {
  Scenario s = parseScenarioFile(kScenarios + "stairs_up_6cm.xml");
  ASSERT_TRUE(s.walk);
  s.duration = 11.0;  // past the first stair
  // as if the file wrote swing_vertical="0": the shaping keeps it and shapes the rest. Its
  // first search's values are the run's fixed gait here: the rescue would trade the toe's
  // strike for an ankle 0.17 deg past its range at the model's tick, which the plan check
  // refuses, and this test is of the strike
  s.gait.swing_vertical = 0.0;
  s.gait.given.insert("swing_vertical");
  {
    const PlacedScenario w = placeScenario(s);
    ShapingOptions first_search_only;
    first_search_only.rescue_budget = 0;
    shapeScenario(s, w.m(), w.robot, w.data.get(), w.lag_model, first_search_only);
  }
  s.gait.shaping_auto = false;
  bool in_terrain = false;
  for (const lag::PlanViolation& v : planOf(s).violations)
    in_terrain |= v.kind == lag::PlanViolation::Kind::kTerrainClearance;
  EXPECT_TRUE(in_terrain);
  s.walk->collision_check = false;
  const RunResult r = runScenario(s, {});
  EXPECT_TRUE(r.simulated);
  EXPECT_TRUE(r.metrics.fell);
  bool struck = false;
  for (const Failure& f : r.failures)
    struck |= f.criterion == Criterion::kFall && f.detail.find("with a side") != std::string::npos;
  EXPECT_TRUE(struck);
}

// An 8 N·s shove forwards passes every criterion: the body pitches forward and the swing
// foot ahead meets the ground 0.125 s early; the force-split loop, engaged by its load,
// shortens that leg instead of pressing it on into the ground (without it: 1.82 × the ankle
// roll's nominal torque and 1.6 mm of ZMP margin).
TEST_F(WalkTest, EightNewtonSecondsForwardsPassesWithEarlyTouchdownHandled) {
  const RunResult r = pushedWalk({80, 0, 0});  // 80 N for 0.1 s
  EXPECT_TRUE(r.passed) << (r.failures.empty() ? "" : r.failures.front().detail);
}

// The stepping sends the flying foot 0.12 m further on; the plan's double support, and the
// foot's planned load, begin before it lands. The ankle's balance torque must wait for the
// load: acting through the planned 190-485 N on a foot in the air it rolled the foot to its
// torque cap, and the foot landed on its edge at 2.18 x nominal ankle roll.
TEST_F(WalkTest, TenNewtonSecondsForwardsLandsTheSteppingFootFlat) {
  const RunResult r = pushedWalk({100, 0, 0});
  EXPECT_LT(r.metrics.torque_ratio.at("l_ankle_roll"), 1.0);
}

TEST_F(WalkTest, SameWalkTwiceGivesIdenticalMetrics) {
  Scenario s = parseScenarioFile(kScenarios + "walk_slow.xml");
  s.duration = 3.0;
  const RunResult a = runScenario(s, {}), b = runScenario(s, {});
  EXPECT_EQ(a.metrics.min_zmp_margin, b.metrics.min_zmp_margin);
  EXPECT_EQ(a.metrics.max_torque_ratio, b.metrics.max_torque_ratio);
  EXPECT_EQ(a.metrics.final_error, b.metrics.final_error);
  EXPECT_EQ(a.metrics.torque_rms_ratio, b.metrics.torque_rms_ratio);
  EXPECT_EQ(a.estimator, "imu+encoders");
}

// The controller keeps nothing of the start state: moving the simulated base after it was
// built (sensors unchanged) must not change a single torque.
TEST_F(WalkTest, ControllerDoesNotReadTheTrueBaseState) {
  const Scenario s = parseScenarioFile(kScenarios + "walk_slow.xml");
  const PlacedScenario placed = placeScenario(s);
  const mjModel* m = placed.m();
  const RobotModel& robot = placed.robot;
  DataPtr d = makeData(m);
  mj_copyData(d.get(), m, placed.data.get());
  DataPtr moved = makeData(m);
  mj_copyData(moved.get(), m, d.get());

  WalkController reference(m, robot, s, prepareWalk(m, robot, s, d.get(), placed.lag_model),
                           placed.lag_model);
  WalkController probe(m, robot, s, prepareWalk(m, robot, s, moved.get(), placed.lag_model),
                       placed.lag_model);
  // the truth changes under the second controller: base 3 m away, tilted
  moved->qpos[0] += 3.0;
  moved->qpos[3] = 0.9;
  moved->qpos[4] = 0.3;
  mj_forward(m, moved.get());

  SensorState sensors;
  Eigen::VectorXd tau_a(21), tau_b(21);
  for (int k = 0; k < 1500; ++k) {
    mj_step1(m, d.get());
    readSensors(m, d.get(), robot, sensors);
    reference.compute(sensors, tau_a);
    probe.compute(sensors, tau_b);
    ASSERT_EQ(tau_a, tau_b) << "tick " << k;
    for (int i = 0; i < 21; ++i) d->ctrl[robot.joints[i].actuator_id] = tau_a[i];
    mj_step2(m, d.get());
  }
}

}  // namespace
}  // namespace rh1

namespace rh1 {
namespace {

// On a ramp a drift of the feet re-fits the landings not yet started; on flat ground, or with
// the feet where the plan has them, nothing changes.
TEST_F(WalkTest, LandingRefitsTheStepsNotYetStartedToWhereTheFeetAre) {
  auto refitsAfterDrift = [](const std::string& file, const Eigen::Vector2d& drift) {
    const Scenario s = parseScenarioFile(kScenarios + file);
    const PlacedScenario w = placeScenario(s);
    WalkSetup setup = makeWalkSetup(w.m(), w.robot, s, w.data.get());
    auto planner = makePlanner(setup, s, w.lag_model);
    StepChanges changes(setup, s);
    // to the 8th step's double support: on the ramp of ramp_up_5deg (x about 0.7 m)
    while (planner->numStartedSteps() < 8) planner->step();
    const std::vector<lag::Footstep> before = planner->footsteps();
    changes.landed(drift, *planner);
    const std::vector<lag::Footstep> after = planner->footsteps();
    double moved = 0;
    for (size_t i = 10; i < before.size() && i < after.size(); ++i)
      moved = std::max(moved, (after[i].pose.p_W - before[i].pose.p_W).norm());
    return std::make_pair(changes.refits(), moved);
  };
  const auto ramp = refitsAfterDrift("ramp_up_5deg.xml", {-0.05, 0});
  EXPECT_EQ(ramp.first, 1);
  EXPECT_GT(ramp.second, 0.002);  // 5 cm up a 5 deg slope: 4 mm of rise, and the top's shift
  EXPECT_EQ(refitsAfterDrift("ramp_up_5deg.xml", {0, 0}).first, 0);
  EXPECT_EQ(refitsAfterDrift("walk_slow.xml", {-0.05, 0}).first, 0);
}

// The feet land short of their plan up a slope, so a foot stands lower than its planned
// height: the re-fit takes the first new landing's rise from the ground under where its support
// foot really is (5 cm back down 5 deg: 4.4 mm lower), not from the plan's height, which aimed
// it into the ground.
TEST_F(WalkTest, RefitTakesTheRiseFromTheGroundUnderTheDriftedSupport) {
  const Scenario s = parseScenarioFile(kScenarios + "ramp_up_5deg.xml");
  const PlacedScenario w = placeScenario(s);
  WalkSetup setup = makeWalkSetup(w.m(), w.robot, s, w.data.get());
  auto planner = makePlanner(setup, s, w.lag_model);
  StepChanges changes(setup, s);
  while (planner->numStartedSteps() < 10) planner->step();  // on the slope, x about 0.85 m
  const Eigen::Vector2d drift(-0.05, 0);
  changes.landed(drift, *planner);
  const size_t first = static_cast<size_t>(planner->numStartedSteps());
  const std::vector<lag::Footstep>& feet = planner->footsteps();
  const lag::FootPose& support = feet.at(first + 1).pose;  // steps[n] leaves feet[n + 1]
  const lag::FootPose& landing = feet.at(first + 2).pose;
  const Eigen::Vector2d support_real = support.p_W.head<2>() + drift;
  const Eigen::Vector2d landing_real = landing.p_W.head<2>() + drift;
  ASSERT_GT(support_real.x() - 0.11, 0.6);  // both soles on the slope
  ASSERT_LT(landing_real.x() + 0.11, 2.2);
  const double rise = setup.terrain(landing_real.x(), landing_real.y()) -
                      setup.terrain(support_real.x(), support_real.y());
  EXPECT_NEAR(landing.p_W.z() - support.p_W.z(), rise, 2e-4);
}

}  // namespace
}  // namespace rh1

namespace rh1 {
namespace {

// Stepping on followed terrain: a landing moved up a ramp rises with the ground there and the
// steps after it are fitted again from it; a move that would put the sole across the ramp's
// top edge is cut back to a spot on the slope, or refused.
TEST_F(WalkTest, ALandingMovedOnARampRestsOnTheGroundThere) {
  const Scenario s = parseScenarioFile(kScenarios + "ramp_up_5deg.xml");
  const PlacedScenario w = placeScenario(s);
  struct Moved {
    std::optional<Eigen::Vector2d> move;
    lag::Footstep before, after;
  };
  // mid swing of `step`, then the landing asked to move by `change`
  auto moveAt = [&](int step, const Eigen::Vector2d& change) {
    WalkSetup setup = makeWalkSetup(w.m(), w.robot, s, w.data.get());
    auto planner = makePlanner(setup, s, w.lag_model);
    StepChanges changes(setup, s);
    lag::GaitSample sample = planner->step();
    while (!(sample.phase.kind == lag::PhaseKind::kSingle && sample.phase.step == step &&
             planner->timeToLanding() < 0.35))
      sample = planner->step();
    Moved out;
    out.before = planner->footsteps()[static_cast<size_t>(step) + 1];
    out.move = changes.moveLanding(step, change, *planner);
    out.after = planner->footsteps()[static_cast<size_t>(step) + 1];
    return std::make_pair(out, setup.terrain);
  };
  const double slope = std::tan(5 * lag::kPi / 180);
  // step 10 lands about 0.85 m along the floor, a quarter of the way up the 1.6 m slope
  const auto [up, terrain] = moveAt(10, {0.05, 0.01});
  ASSERT_TRUE(up.move.has_value());
  EXPECT_LT((*up.move - Eigen::Vector2d(0.05, 0.01)).norm(), 1e-12);
  const Eigen::Vector3d moved = up.after.pose.p_W - up.before.pose.p_W;
  EXPECT_LT((moved.head<2>() - *up.move).norm(), 1e-9);
  EXPECT_NEAR(moved.z(), 0.05 * slope, 1e-6);
  EXPECT_NEAR(up.after.pose.p_W.z(), terrain(up.after.pose.p_W.x(), up.after.pose.p_W.y()), 1e-6);

  // the last landing wholly on the slope (its top edge at x = 2.2), asked 20 cm further on:
  // the move is cut back (to a quarter) so that, as the plan's own landings across the edge,
  // the sole rests on the slope with its ZMP point the edge clearance inside it
  WalkSetup setup = makeWalkSetup(w.m(), w.robot, s, w.data.get());
  ASSERT_TRUE(setup.sole.keep_zmp_from_edges);
  const std::vector<lag::Footstep> feet = lag::planFootsteps(
      setup.request.left0, setup.request.right0, setup.request.first_swing, setup.request.steps);
  int last_on_slope = 0;
  for (size_t i = 2; i < feet.size(); ++i)
    if (feet[i].pose.p_W.x() + 0.11 < 2.2) last_on_slope = static_cast<int>(i) - 1;
  const Moved edge = moveAt(last_on_slope, {0.20, 0.0}).first;
  const lag::FootPose& p = edge.after.pose;
  ASSERT_TRUE(edge.move.has_value());
  EXPECT_LT(edge.move->norm(), 0.20 - 1e-9);
  EXPECT_GT(edge.move->norm(), 0.0);
  EXPECT_NEAR(p.rpy.y(), edge.before.pose.rpy.y(), 1e-12);  // on the slope still
  const double zmp_point_x = p.p_W.x() + setup.sole.support_point_x_m * std::cos(p.rpy.y());
  EXPECT_LT(zmp_point_x, 2.2 - setup.sole.edge_clearance_m + 0.006);  // edges on a grid
  EXPECT_NEAR(p.p_W.z(), edge.before.pose.p_W.z() + slope * edge.move->x(), 1e-6);
}

}  // namespace
}  // namespace rh1
