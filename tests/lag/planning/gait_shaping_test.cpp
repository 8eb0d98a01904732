// Gait shaping's rules and score (lag/gait_shaping.hpp): each rule with its limit hit and not
// hit, and the score's sign and binding term.
#include "lag/planning/gait_shaping.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace lag {
namespace {

const ShapingVariable& find(const std::vector<ShapingVariable>& v, const std::string& name) {
  auto it = std::find_if(v.begin(), v.end(), [&](const auto& x) { return x.attribute == name; });
  if (it == v.end()) throw std::runtime_error("no " + name);
  return *it;
}

std::vector<Footstep> straight(double lx, double lz, int n) {
  FootPose left, right;
  left.p_W = Eigen::Vector3d(0, 0.09, 0);
  right.p_W = Eigen::Vector3d(0, -0.09, 0);
  std::vector<StepParams> steps(n, StepParams{lx, 0.18, lz});
  return planFootsteps(left, right, Side::kLeft, steps);
}

TEST(WalkGeometryTest, FlatStepsHaveNoLevelChangesAndStairsDo) {
  const std::vector<StepParams> flat(6, StepParams{0.16, 0.18, 0.0});
  const WalkGeometry g = walkGeometry(straight(0.16, 0.0, 6), flat);
  EXPECT_DOUBLE_EQ(g.max_forward_m, 0.16);
  EXPECT_FALSE(g.levelChanges());
  const std::vector<StepParams> up(6, StepParams{0.30, 0.18, 0.05});
  const WalkGeometry s = walkGeometry(straight(0.30, 0.05, 6), up);
  EXPECT_TRUE(s.levelChanges());
  EXPECT_NEAR(s.max_rise_m, 0.05, 1e-12);
  EXPECT_FALSE(s.descends_backwards);
  const std::vector<StepParams> back_down(6, StepParams{-0.30, 0.18, -0.05});
  EXPECT_TRUE(walkGeometry(straight(-0.30, -0.05, 6), back_down).descends_backwards);
  EXPECT_FALSE(walkGeometry(straight(-0.30, -0.05, 6), back_down).descends_forwards);
  const std::vector<StepParams> forward_down(6, StepParams{0.30, 0.18, -0.05});
  const WalkGeometry f = walkGeometry(straight(0.30, -0.05, 6), forward_down);
  EXPECT_TRUE(f.descends_forwards);
  EXPECT_FALSE(f.descends_backwards);
  EXPECT_FALSE(s.descends_forwards);  // up the stairs forwards
}

TEST(ShapingRulesTest, FacingDownAStairTheTrailingHeelRisesAndTheStanceZmpMovesToTheToe) {
  LegGeometry leg;
  ShapingInputs in;
  in.com_height_m = 0.75;
  WalkGeometry up, backwards_down, forwards_down;
  up.max_rise_m = 0.05;
  backwards_down.max_descent_m = 0.05;
  backwards_down.descends_backwards = true;
  forwards_down.max_descent_m = 0.05;
  forwards_down.descends_forwards = true;
  for (const WalkGeometry& g : {up, backwards_down}) {  // the limit not hit: no forward descent
    const auto rules = shapingRules(g, leg, in);
    EXPECT_EQ(find(rules, "stance_heel_rise").value, 0.0);
    const ShapingVariable shift = find(rules, "zmp_shift_step_down");
    EXPECT_EQ(shift.value, 0.0);
    EXPECT_EQ(shift.lo, shift.hi);  // not searched
    EXPECT_DOUBLE_EQ(find(rules, "com_height").value, 0.75);
  }
  const auto rules = shapingRules(forwards_down, leg, in);
  EXPECT_EQ(find(rules, "stance_heel_rise").value, 1.0);
  EXPECT_EQ(find(rules, "toe_off_reversed").value, 1.0);  // toe-first landings all the same
  // up and down levels (onto a board and off it): toe first on the steps down alone
  WalkGeometry up_and_down = forwards_down;
  up_and_down.max_rise_m = 0.02;
  EXPECT_EQ(find(shapingRules(up_and_down, leg, in), "toe_off_reversed").value, 2.0);
  EXPECT_EQ(find(shapingRules(up, leg, in), "toe_off_reversed").value, 0.0);
  // on one level, a walk with steps backwards lands those toe first (3, "backwards"); down
  // stairs backwards every landing as before (1), a walk forwards none (0)
  WalkGeometry backwards;
  backwards.max_backward_m = 0.1;
  backwards.steps_backward = true;
  EXPECT_EQ(find(shapingRules(backwards, leg, in), "toe_off_reversed").value, 3.0);
  WalkGeometry stairs_backwards = backwards_down;
  stairs_backwards.steps_backward = true;
  EXPECT_EQ(find(shapingRules(stairs_backwards, leg, in), "toe_off_reversed").value, 1.0);
  EXPECT_EQ(find(shapingRules(WalkGeometry{}, leg, in), "toe_off_reversed").value, 0.0);
  WalkGeometry up_backwards = up;  // up stairs backwards: heel first, as up stairs forwards
  up_backwards.steps_backward = true;
  EXPECT_EQ(find(shapingRules(up_backwards, leg, in), "toe_off_reversed").value, 0.0);
  const ShapingVariable shift = find(rules, "zmp_shift_step_down");
  EXPECT_DOUBLE_EQ(shift.value, 0.10);
  // searched no further than 3.5 cm inside the toe edge from where the point starts
  const double start = find(rules, "zmp_offset_x").value;
  EXPECT_NEAR(start + shift.hi, leg.sole_half_length_m - 0.035, 1e-12);
  // the COM a quarter of the descent lower, and the range reaching 4 cm below that
  const ShapingVariable com = find(rules, "com_height");
  EXPECT_NEAR(com.value, 0.75 - 0.0125, 1e-12);
  EXPECT_NEAR(com.lo, 0.75 - 0.0125 - 0.04, 1e-12);
}

TEST(ShapingRulesTest, TheStanceZmpShiftStopsAtItsToeBound) {
  LegGeometry leg;
  leg.ankle_ahead_of_sole_centre_m = 0.05;  // a foot whose ankle sits far forward: the bound hit
  WalkGeometry forwards_down;
  forwards_down.max_descent_m = 0.05;
  forwards_down.descends_forwards = true;
  const auto rules = shapingRules(forwards_down, leg, {});
  const double start = find(rules, "zmp_offset_x").value;  // 0.05 − 0.025 = 0.025 m
  const ShapingVariable shift = find(rules, "zmp_shift_step_down");
  EXPECT_NEAR(start + shift.value, leg.sole_half_length_m - 0.035, 1e-12);
  EXPECT_LT(shift.value, 0.10);
  EXPECT_DOUBLE_EQ(shift.hi, shift.value);
}

TEST(ShapingRulesTest, ToeOffGrowsWithTheStrideAndStaysWithinItsBound) {
  LegGeometry leg;
  ShapingInputs in;
  WalkGeometry short_steps, long_steps, huge;
  short_steps.max_forward_m = 0.05;
  long_steps.max_forward_m = 0.20;
  huge.max_forward_m = 0.2;
  huge.max_slope_up_rad = 0.7;  // 40°: no toe-off relieves that, the rule stops at its 30° bound
  const double a = find(shapingRules(short_steps, leg, in), "toe_off_deg").value;
  const double b = find(shapingRules(long_steps, leg, in), "toe_off_deg").value;
  EXPECT_GT(b, a);
  EXPECT_GE(a, 10.0);
  EXPECT_DOUBLE_EQ(find(shapingRules(huge, leg, in), "toe_off_deg").value, 30.0);
}

TEST(ShapingRulesTest, AQuickSwingForwardsTurnsItsToeSoonerOnOneLevel) {
  LegGeometry leg;
  ShapingInputs slow, quick;
  slow.step_time_s = 0.8;
  slow.double_support_s = 0.2;  // 0.6 s swing
  quick.step_time_s = 0.5;
  quick.double_support_s = 0.08;  // 0.42 s swing
  WalkGeometry flat;
  flat.max_forward_m = 0.175;
  EXPECT_DOUBLE_EQ(find(shapingRules(flat, leg, slow), "toe_off_peak").value, 0.4);
  EXPECT_DOUBLE_EQ(find(shapingRules(flat, leg, slow), "toe_off_end").value, 0.85);
  const ShapingVariable peak = find(shapingRules(flat, leg, quick), "toe_off_peak");
  EXPECT_DOUBLE_EQ(peak.value, 0.3);
  EXPECT_EQ(peak.lo, peak.hi);  // still fixed on one level
  EXPECT_DOUBLE_EQ(find(shapingRules(flat, leg, quick), "toe_off_end").value, 0.7);
  WalkGeometry backwards;
  backwards.max_backward_m = 0.13;  // the lifting foot is ahead of the hip: the paper's timing
  EXPECT_DOUBLE_EQ(find(shapingRules(backwards, leg, quick), "toe_off_peak").value, 0.4);
  WalkGeometry stairs = flat;
  stairs.max_rise_m = 0.06;  // between levels the stairs' own timing, searched
  EXPECT_DOUBLE_EQ(find(shapingRules(stairs, leg, quick), "toe_off_end").value, 0.95);
}

TEST(ShapingRulesTest, ZmpPointSitsUnderTheAnkleAxis) {
  LegGeometry leg;
  leg.ankle_ahead_of_sole_centre_m = -0.045;
  EXPECT_DOUBLE_EQ(find(shapingRules({}, leg, {}), "zmp_offset_x").value, -0.045);
}

TEST(ShapingRulesTest, StairQuantitiesAreFreeOnlyBetweenLevels) {
  LegGeometry leg;
  ShapingInputs in;
  WalkGeometry flat, stairs;
  stairs.max_rise_m = 0.07;
  for (const char* name :
       {"swing_vertical", "com_height_lag", "torso_lean_stairs_deg", "zmp_transfer_early"}) {
    const ShapingVariable f = find(shapingRules(flat, leg, in), name);
    EXPECT_EQ(f.lo, f.hi) << name;
    EXPECT_EQ(f.value, 0.0) << name;
    const ShapingVariable s = find(shapingRules(stairs, leg, in), name);
    EXPECT_LT(s.lo, s.hi) << name;
    EXPECT_GT(s.value, 0.0) << name;
  }
  EXPECT_NEAR(find(shapingRules(stairs, leg, in), "swing_vertical").value, 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(find(shapingRules(stairs, leg, in), "riser_clearance").value, 0.025);
  EXPECT_DOUBLE_EQ(find(shapingRules(flat, leg, in), "riser_clearance").value, 0.0);
  const ShapingVariable transfer = find(shapingRules(stairs, leg, in), "zmp_transfer_early");
  EXPECT_DOUBLE_EQ(transfer.value, 0.8);
  EXPECT_EQ(transfer.lo, 0.0);
  EXPECT_EQ(transfer.hi, 1.0);
}

TEST(ShapingRulesTest, LeansOnlyOnSlopesAndComRangeReachesTheHomeHeight) {
  LegGeometry leg;
  leg.home_com_height_m = 0.75;
  ShapingInputs in;
  in.com_height_m = 0.72;  // DESIGN.md's example: lower than the home posture
  WalkGeometry ramp;
  ramp.max_slope_up_rad = 6.0 * kPi / 180.0;
  const auto flat_rules = shapingRules({}, leg, in);
  EXPECT_EQ(find(flat_rules, "torso_lean_up").lo, find(flat_rules, "torso_lean_up").hi);
  const auto ramp_rules = shapingRules(ramp, leg, in);
  const ShapingVariable lean = find(ramp_rules, "torso_lean_up");
  EXPECT_LT(lean.lo, lean.hi);
  EXPECT_GT(lean.value, 1.0);  // uphill the pelvis starts leaning more than the ground
  EXPECT_LE(lean.value, lean.hi);
  EXPECT_EQ(find(ramp_rules, "torso_lean_down").lo, find(ramp_rules, "torso_lean_down").hi);
  const ShapingVariable com = find(flat_rules, "com_height");
  EXPECT_DOUBLE_EQ(com.value, 0.72);
  EXPECT_GE(com.hi, 0.75);
  EXPECT_LE(com.lo, 0.72);
}

TEST(ShapingScoreTest, WithinEveryTargetScoresOneOrMore) {
  PlanUsage u;
  u.range_margin_rad = 5.0 * kPi / 180.0;
  u.speed_ratio = 0.5;
  u.torque_ratio = 0.6;
  u.dynamic_zmp_margin_m = 0.03;
  u.terrain_clearance_m = 0.0;  // a sole on the ground at lift-off
  EXPECT_GE(shapingScore(u), 1.0 - 1e-12);
}

TEST(ShapingScoreTest, EachBrokenLimitMakesItNegativeAndNamesIt) {
  PlanUsage u;
  u.range_margin_rad = 1.0 * kPi / 180.0;  // inside, by less than the 2° target
  u.dynamic_zmp_margin_m = 0.05;
  u.terrain_clearance_m = 0.01;
  EXPECT_NEAR(shapingScore(u), 0.5, 1e-12);
  EXPECT_EQ(bindingLimit(u), "range");
  PlanUsage torque = u;
  torque.torque_ratio = 1.05;
  EXPECT_LT(shapingScore(torque), 0.0);
  EXPECT_EQ(bindingLimit(torque), "torque");
  PlanUsage both = torque;
  both.range_margin_rad = -1.0 * kPi / 180.0;
  // the sum of both breaks: -1° over the 2° target, 5 % past nominal over the 20 % one
  ASSERT_EQ(ShapingTargets{}.torque, 0.20);
  EXPECT_NEAR(shapingScore(both), -0.5 + -0.25, 1e-9);
  PlanUsage clash = u;
  clash.feet_clear = false;
  EXPECT_LE(shapingScore(clash), -10.0);
  PlanUsage ik = u;
  ik.dynamic_zmp_margin_m = -1e6;  // a plan whose IK failed: floored, not unbounded
  EXPECT_GE(shapingScore(ik), -10.0);
}

TEST(ShapingScoreTest, ALegNearlyStraightBindsByItsReachMargin) {
  PlanUsage u;
  u.range_margin_rad = 5.0 * kPi / 180.0;
  u.dynamic_zmp_margin_m = 0.05;
  u.terrain_clearance_m = 0.01;
  u.leg_reach_margin_m = 0.020;  // four times the 5 mm target: the range binds first
  EXPECT_GE(shapingScore(u), 1.0);
  EXPECT_NE(bindingLimit(u), "leg_reach");
  // 1 mm short of a straight leg (a knee bent about 7°, well inside the 2° range target)
  u.leg_reach_margin_m = 0.001;
  EXPECT_NEAR(shapingScore(u), 0.2, 1e-12);
  EXPECT_EQ(bindingLimit(u), "leg_reach");
}

TEST(ShapingScoreTest, AFootOutOfReachScoresByItsShortfall) {
  PlanUsage near, far, other;
  near.complete = far.complete = other.complete = false;
  near.reach_shortfall_m = 0.0004;
  far.reach_shortfall_m = 0.003;
  EXPECT_NEAR(shapingScore(near), -10.4, 1e-9);
  EXPECT_NEAR(shapingScore(far), -13.0, 1e-9);
  EXPECT_GT(shapingScore(near), shapingScore(far));  // nearer reaching scores higher
  EXPECT_EQ(bindingLimit(near), "reach");
  PlanUsage hopeless = far;
  hopeless.reach_shortfall_m = 0.5;  // the limit hit: floored at -20
  EXPECT_DOUBLE_EQ(shapingScore(hopeless), -20.0);
  // a plan stopped any other way scores -10 as before
  EXPECT_DOUBLE_EQ(shapingScore(other), -10.0);
  EXPECT_EQ(bindingLimit(other), "incomplete");
}

TEST(ShapingScoreTest, APlanPastOnlyItsZmpTargetIsWithinThePlanLimitsAndOnePastARangeIsNot) {
  PlanUsage zmp_out;
  zmp_out.range_margin_rad = 1.0 * kPi / 180.0;
  zmp_out.dynamic_zmp_margin_m = -0.013;  // the multibody ZMP 13 mm outside: a figure only
  zmp_out.terrain_clearance_m = 0.01;
  PlanUsage range_out = zmp_out;
  range_out.dynamic_zmp_margin_m = -0.002;
  range_out.range_margin_rad = -0.00007;  // an ankle just past its bound: the plan is refused
  // the score alone would pick the plan past a joint's range (the smaller sum of breaks) ...
  EXPECT_GT(shapingScore(range_out), shapingScore(zmp_out));
  // ... which the plan check refuses; the other runs
  EXPECT_TRUE(withinPlanLimits(zmp_out));
  EXPECT_FALSE(withinPlanLimits(range_out));
  PlanUsage incomplete = zmp_out;
  incomplete.complete = false;
  EXPECT_FALSE(withinPlanLimits(incomplete));
  PlanUsage torque = zmp_out;
  torque.torque_ratio = 1.01;
  EXPECT_FALSE(withinPlanLimits(torque));
}

TEST(ShapingScoreTest, TheToeBearingCountsLikeTheZmpAFigureTheSearchKeepsNotARefusal) {
  PlanUsage u;
  u.range_margin_rad = 10.0 * kPi / 180.0;
  u.terrain_clearance_m = 0.01;
  u.leg_reach_margin_m = 0.05;
  u.toe_bearing_margin_m = 0.06;  // six times its 10 mm target: the torque (5) binds
  EXPECT_NE(bindingLimit(u), "toe");
  PlanUsage short_toe = u;
  short_toe.toe_bearing_margin_m = 0.002;  // 2 mm: a fifth of its target, the worst
  EXPECT_EQ(bindingLimit(short_toe), "toe");
  EXPECT_NEAR(shapingScore(short_toe), 0.2, 1e-12);
  PlanUsage past = u;
  past.toe_bearing_margin_m = -0.005;  // the other sole would bear 5 mm past its end
  EXPECT_NEAR(shapingScore(past), -0.5, 1e-12);
  EXPECT_TRUE(withinPlanLimits(past));
}

// The rescue's margins, one per kind of limit: their worst is the score within every limit, and
// through the reach's bound they go on from the leg reach margin instead of jumping to -10
TEST(ShapingMarginsTest, TheirWorstIsTheScoreWithinTheLimitsAndTheReachBoundIsNoCliff) {
  PlanUsage u;
  u.range_margin_rad = 3.0 * kPi / 180.0;  // 1.5 targets
  u.speed_ratio = 0.95;                     // 0.5 of the 10 % target
  u.dynamic_zmp_margin_m = 0.05;
  u.terrain_clearance_m = 0.01;
  u.leg_reach_margin_m = 0.004;             // 0.8 of the 5 mm target
  const std::vector<double> m = shapingMargins(u);
  ASSERT_EQ(m.size(), 9u);
  EXPECT_NEAR(m[0], 1.5, 1e-12);  // range
  EXPECT_NEAR(m[1], 0.5, 1e-12);  // speed
  EXPECT_NEAR(m[5], 0.8, 1e-12);  // leg reach
  EXPECT_DOUBLE_EQ(m[7], 10.0);   // feet clear: held to the margins' bound
  EXPECT_NEAR(*std::min_element(m.begin(), m.end()), shapingScore(u), 1e-12);

  // the leg at full stretch from either side: 0 for both, where the score jumps by 10
  PlanUsage straight = u;
  straight.leg_reach_margin_m = 0.0;
  PlanUsage just_short = u;
  just_short.complete = false;
  just_short.reach_shortfall_m = 1e-9;
  EXPECT_NEAR(shapingMargins(straight)[5], 0.0, 1e-12);
  EXPECT_NEAR(shapingMargins(just_short)[5], 0.0, 1e-6);
  EXPECT_LT(shapingScore(just_short), shapingScore(straight) - 9.9);
  // farther out, every margin is at most the reach's (the figures before the foot are only
  // part of the walk), down to -10
  PlanUsage short_by_2mm = u;
  short_by_2mm.complete = false;
  short_by_2mm.reach_shortfall_m = 0.002;
  for (double v : shapingMargins(short_by_2mm)) EXPECT_LE(v, -0.4 + 1e-12);
  EXPECT_NEAR(shapingMargins(short_by_2mm)[5], -0.4, 1e-12);
  short_by_2mm.reach_shortfall_m = 0.5;
  EXPECT_DOUBLE_EQ(shapingMargins(short_by_2mm)[5], -10.0);
}

}  // namespace
}  // namespace lag
