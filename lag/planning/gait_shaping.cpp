#include "lag/planning/gait_shaping.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "lag/math/angles.hpp"
#include "lag/gait/torso_lean.hpp"

namespace lag {
namespace {

constexpr double kDeg = kRadPerDeg;

std::string format(const char* fmt, double a, double b = 0.0) {
  char buf[256];
  std::snprintf(buf, sizeof(buf), fmt, a, b);
  return buf;
}

ShapingVariable fixed(const std::string& attribute, double value, std::string why) {
  return {attribute, value, value, value, std::move(why)};
}

}  // namespace

WalkGeometry walkGeometry(const std::vector<Footstep>& feet, const std::vector<StepParams>& steps) {
  WalkGeometry g;
  for (const StepParams& s : steps) {
    g.max_forward_m = std::max(g.max_forward_m, s.lx);
    g.max_backward_m = std::max(g.max_backward_m, -s.lx);
    g.steps_backward = g.steps_backward || s.lx < 0.0;
  }
  // level changes between each landing and its support foot (feet[n + 1] over feet[n]), both
  // standing level (a stair, as TorsoLean::stairs has it: on a ramp the feet are apart in
  // height too, but that is the slope's)
  for (size_t i = 1; i + 1 < feet.size(); ++i) {
    if (std::abs(slopeUnder(feet[i].pose)) > kLevelGround_rad ||
        std::abs(slopeUnder(feet[i + 1].pose)) > kLevelGround_rad)
      continue;
    const double dz = feet[i + 1].pose.p_W.z() - feet[i].pose.p_W.z();
    g.max_rise_m = std::max(g.max_rise_m, dz);
    g.max_descent_m = std::max(g.max_descent_m, -dz);
    const size_t step = i - 1;  // steps[step] lands feet[i + 1]
    if (-dz > kLevelChange_m && step < steps.size() && steps[step].lx < 0.0)
      g.descends_backwards = true;
    if (-dz > kLevelChange_m && step < steps.size() && steps[step].lx > 0.0)
      g.descends_forwards = true;
  }
  for (const Footstep& f : feet) {
    const double slope = slopeUnder(f.pose);
    g.max_slope_up_rad = std::max(g.max_slope_up_rad, slope);
    g.max_slope_down_rad = std::max(g.max_slope_down_rad, -slope);
  }
  return g;
}

std::vector<ShapingVariable> shapingRules(const WalkGeometry& walk, const LegGeometry& leg,
                                          const ShapingInputs& in) {
  std::vector<ShapingVariable> v;
  const double stride = std::max(walk.max_forward_m, walk.max_backward_m);
  const bool stairs = walk.levelChanges();
  const double rise = std::max(walk.max_rise_m, walk.max_descent_m);
  const double slope = std::max(walk.max_slope_up_rad, walk.max_slope_down_rad);

  // Between levels the starts below are the values the committed 6 and 10 cm stair gaits were
  // found to need (a search outside the planner, before it had one); the search moves them.
  // The ZMP point under the ankle axis: the support ankle then carries the ZMP with the least
  // torque, and the trailing ankle (the bound that long steps reach first) is nearest its
  // foot. Between levels 2.5 cm further back: the trailing ankle reaches down to a tread below.
  // Searched within 3.5 cm of the sole's heel and toe edges at most: the closed loop's ZMP
  // runs a few centimetres off its reference, and a point nearer the edge leaves it no room
  // (shaped stairs with the point 3 cm from the heel met the heel edge in simulation).
  const double zmp_reach = leg.sole_half_length_m - 0.035;
  const double zmp_x = leg.ankle_ahead_of_sole_centre_m - (stairs ? 0.025 : 0.0);
  const double zmp_lo = stairs ? -zmp_reach : -0.07;
  v.push_back({"zmp_offset_x", std::max(zmp_x, zmp_lo), zmp_lo, std::min(0.03, zmp_reach),
               stairs ? format("2.5 cm behind the ankle axis (%.3f m from the sole centre)", zmp_x)
                      : format("under the ankle axis, %.3f m from the sole centre", zmp_x)});
  // Facing down a stair, the lead leg must reach the tread below from a hip that the stance
  // foot's ZMP holds back: with the ZMP point behind the ankle the lead foot ran 1.4 mm out of
  // reach on 5 cm stairs. Under the foot that stands while the other steps down ahead, the
  // point moves 10 cm towards the toe (at most to 3.5 cm inside it, the closed loop's room),
  // so the COM passes over the stance toe; the lead foot, once down, keeps the point behind
  // its ankle and holds the COM back nearer the trailing foot still on the tread above (the
  // point at the toe under every foot bent that trailing ankle to -45°).
  const double shift_hi = std::max(0.0, zmp_reach - std::max(zmp_x, zmp_lo));
  if (walk.descends_forwards)
    v.push_back({"zmp_shift_step_down", std::min(0.10, shift_hi), 0.0, shift_hi,
                 "stepping down ahead: the stance foot's ZMP point 10 cm towards its toe"});
  else
    v.push_back(fixed("zmp_shift_step_down", 0.0, "no step down facing forward"));

  // Toe-off relieves the trailing ankle by its own angle (toe_off.hpp). Lifting a flat foot
  // from the home crouch already needs about 10° more than the ankle has; a stride adds the
  // shank's lean over half of it; a slope tilts the foot against the shank by its angle.
  // Between levels 25°, turned about the toe on the tread's edge.
  const double lean_rad = std::atan2(0.5 * stride, leg.home_com_height_m);
  const double toe =
      stairs ? 25.0 : std::clamp(10.0 + (lean_rad + slope) / kDeg, 0.0, 30.0);
  v.push_back({"toe_off_deg", toe, 0.0, 30.0,
               stairs ? std::string("between levels: 25 deg")
                      : format("lift-off behind the hip: 10 deg from the crouch + %.1f deg of "
                               "stride and slope",
                               toe - 10.0)});

  // When in the swing the toe-off peaks and the foot is level again: (0.4, 0.85) on one
  // level, (0.3, 0.7) on one level for a quick swing; between levels (0.3, 0.95), the toe
  // kept down over the nosing until the landing.
  // (searched between levels only: on one level the angle alone does it, and two fewer
  // dimensions let a short search converge)
  if (stairs) {
    v.push_back({"toe_off_peak", 0.3, 0.2, 0.6, "peaks at 0.3 of the swing"});
    v.push_back({"toe_off_end", 0.95, 0.7, 0.98, "level again at 0.95 of the swing"});
  } else if (in.step_time_s - in.double_support_s < kShortSwing_s &&
             walk.max_forward_m > walk.max_backward_m) {
    // A quick swing forwards folds the trailing knee fast right after lift-off: a toe turned
    // down by 0.4 of the swing lags the shank and the trailing ankle passes -25° there (0.5 s
    // steps, 0.08 s double support, of 0.175 m: 1.2 km/h); the foot level again by 0.7, before
    // the knee straightens for the landing. (0.3, 0.7): the hand-tuned 1.0 km/h gait's timing
    // before there was shaping. Walking backwards the foot lifts from ahead of the hip, its ankle is not the
    // bound, and the earlier turn only moved the closed loop's ZMP to the heel edge (0.6 s
    // steps of 0.13 m backwards: 0 mm instead of 19 mm).
    v.push_back(fixed("toe_off_peak", 0.3, "a quick swing: peaks at 0.3 of the swing"));
    v.push_back(fixed("toe_off_end", 0.7, "a quick swing: level again at 0.7 of the swing"));
  } else {
    v.push_back(fixed("toe_off_peak", 0.4, "peaks at 0.4 of the swing"));
    v.push_back(fixed("toe_off_end", 0.85, "level again at 0.85 of the swing"));
  }

  // The heel rises a little before lift-off: the trailing knee starts bending with the foot
  // still down instead of reversing at lift-off (the knee's speed bound). Between levels for
  // half the double support.
  const double lead = std::min(stairs ? 0.1 : 0.05, 0.5 * in.double_support_s);
  v.push_back({"toe_off_lead", lead, 0.0, std::min(in.double_support_s, stairs ? 0.12 : 0.1),
               format("the heel rises %.3f s before lift-off", lead)});

  // Where the user's (or the home) COM height is, within what the legs reach: higher
  // straightens the knees (less torque) until the trailing leg runs out of reach.
  // Facing down a stair, a quarter of the descent lower: the lead leg reaches the tread below
  // from a lower hip (on 5 cm stairs, with the stance ZMP at its toe, the lead foot ran 1 mm
  // out of reach at the home height and 0.2 mm at 1.3 cm lower); lower still, the stance knee
  // bends and its shank leans past the ankle's 25°, so the search has only a few centimetres.
  if (walk.descends_forwards) {
    const double lowered = in.com_height_m - 0.25 * walk.max_descent_m;
    v.push_back({"com_height", lowered,
                 std::min(lowered, leg.home_com_height_m) - 0.04,
                 std::max(in.com_height_m, leg.home_com_height_m) + 0.01,
                 format("facing down %.3f m: a quarter of it below the file's or the home "
                        "posture's com_height, %.4f m",
                        walk.max_descent_m, lowered)});
  } else {
    v.push_back({"com_height", in.com_height_m,
                 std::min(in.com_height_m, leg.home_com_height_m) - 0.04,
                 std::max(in.com_height_m, leg.home_com_height_m) + 0.01,
                 format("the file's com_height or the home posture's, %.4f m", in.com_height_m)});
  }

  v.push_back({"swing_height", in.swing_height_m, std::max(0.01, in.swing_height_m - 0.015),
               in.swing_height_m + 0.03,
               format("the file's swing_height or its default, %.3f m", in.swing_height_m)});

  if (stairs) {
    // Rise first, then move over the nosing: the share of the swing that climbs the rise
    // plus the toe's clearance at about the swing's mean vertical speed.
    // (at 0.7 m per swing: the rate of the committed 6 and 10 cm stairs gaits)
    const double share = std::clamp(rise / 0.7, 0.05, 0.3);
    v.push_back({"swing_vertical", share, 0.0, 0.35,
                 format("a %.2f share of the swing lifts straight over the %.3f m rise", share,
                        rise)});
    // The COM rises after the trailing foot has lifted (and falls before the lead lands), the
    // later the higher the rise: a step time per 0.42 m of rise (0.3 s at 10 cm, 1.24 s steps)
    const double lag = std::min(0.35, rise / 0.42) * in.step_time_s;
    v.push_back({"com_height_lag", lag, 0.0, 0.35 * in.step_time_s,
                 format("the COM changes level %.3f s off the double support's centre", lag)});
    v.push_back({"torso_lean_stairs_deg", 5.0, 0.0, 10.0,
                 "a forward lean keeps the hips back over a tread below"});
    // A heel rising before lift-off unloads its foot in the run: the sole bears only at its
    // toe, and the ankle's feed-forward asks no toe-down torque. The trailing foot shed 80-100 %
    // of its load in the rise's first 25-30 ms: on the flat 187 -> 36 N (then 36-47 N), up 6 cm
    // stairs 205 -> 8 N (planned 216 -> 140 N; then 33-53 N), at a step-to climb's first 8 cm
    // step up 183 -> 0 N. The lead leg then lifts the body sooner than a plan that splits the
    // weight up to the lift-off knows (1.002-1.056 x l_hip_pitch in the run up 6-8 cm step-to
    // stairs, planned 0.875-0.889 x).
    // Between levels, where that lead leg is the bent one on the tread above, the reference is
    // on it by 0.8 of the heel's rise: what the run sheds, and off the range's bound so that
    // the search can move it either way (from 1 it stayed there up the 10 cm stairs and found
    // no fit; written as 0.25, 0.5 or 0.75 it fits). On one level it is left off: the move
    // ended at every heel's rise of every walk cost the ramps their ZMP margin
    // (nc_ramp_3deg_down 0 mm, ramp_up_10deg 1.7 mm).
    v.push_back({"zmp_transfer_early", 0.8, 0.0, 1.0,
                 "between levels: on the other foot by 0.8 of the lifting heel's rise"});
  } else {
    v.push_back(fixed("swing_vertical", 0.0, "no level changes"));
    v.push_back(fixed("com_height_lag", 0.0, "no level changes"));
    v.push_back(fixed("torso_lean_stairs_deg", 0.0, "no level changes"));
    v.push_back(fixed("zmp_transfer_early", 0.0, "no level changes"));
  }
  // On a slope the pelvis leans with it: the stance shank stays nearer upright, which is
  // what the ankle's 25° bound needs on a toe-up foot. Uphill a little more than the ground
  // itself: the hips then sit back over the stance foot, and where the ramp ends, the ZMP
  // crosses onto the foot on the plateau before the trailing heel rises. Started at half the
  // slope, the search kept it there and course_mixed's ZMP stopped on the ramp's top edge
  // (0 mm); started at 1.3-1.5 x it walks (7-11 mm), at 1.0-1.2 x not (docs/scenario-format.md).
  if (walk.max_slope_up_rad > kLevelGround_rad)
    v.push_back({"torso_lean_up", 1.3, 0.0, 1.5, "1.3 x the uphill slope"});
  else
    v.push_back(fixed("torso_lean_up", 0.0, "no uphill slope"));
  if (walk.max_slope_down_rad > kLevelGround_rad)
    v.push_back({"torso_lean_down", 0.5, 0.0, 1.2, "half of the downhill slope"});
  else
    v.push_back(fixed("torso_lean_down", 0.0, "no downhill slope"));
  // A toe must stop short of a riser ahead by more than the plan's 2 cm sole sampling.
  v.push_back(fixed("riser_clearance", stairs ? 0.025 : 0.0,
                    stairs ? "toes 25 mm short of a riser" : "no risers"));
  // Backwards down stairs is the climb in reverse time: land on the toe, lower the heel.
  // Down a level only (no rise anywhere), forwards or backwards, the foot lands toe first and
  // lowers its heel (the climb's toe-off in reverse time): the lead leg reaches the tread
  // below with its toe instead of its heel.
  // A walk that also climbs lands toe first only on its steps down (2: "descents"): onto a
  // board and off it, heel first everywhere, the trailing ankle went 2.7 deg past its range in
  // the double support after the step down. (Walks that only descend keep every landing toe
  // first, as they were measured.)
  // On one level (ramps included), the steps backwards land toe first (3: "backwards"), the
  // others as before (up stairs backwards a toe-first landing turns the toe down onto the
  // nosing just crossed; 4 cm stairs climbed so step-to on 0.25 m treads put a foot out of
  // reach either way):
  // walking backwards each foot lands behind the hip, the trailing foot of the forward gait in
  // reverse time (lag::ToeOff::reversed_only_backward). The suite's six backward walks kept
  // wider ZMP margins so (18.3-39.2 -> 24.2-55.2 mm), and an untuned one backwards down a 5 deg
  // ramp, which broke its landing ankle heel first, walks (docs/scenario-format.md).
  const bool down_only = walk.max_descent_m > kLevelChange_m && walk.max_rise_m <= kLevelChange_m;
  const bool down_and_up = walk.max_descent_m > kLevelChange_m && !down_only;
  const double reversed = down_only || walk.descends_backwards ? 1.0
                          : down_and_up                        ? 2.0
                          : walk.steps_backward && !stairs     ? 3.0
                                                               : 0.0;
  v.push_back(fixed("toe_off_reversed", reversed,
                    reversed == 1.0   ? "down a level: toe-first landing, the heel lowered after"
                    : reversed == 2.0 ? "up and down levels: toe-first landings on the steps "
                                        "down, the heel lowered after; heel first elsewhere"
                    : reversed == 3.0 ? "steps backwards: toe-first landing behind the hip, the "
                                        "heel lowered after; heel first forwards"
                                      : "heel-first landing"));
  // Facing down a stair, once the lead foot stands on the tread below, the body lowers over
  // it while the trailing foot is still on the tread above, behind: kept flat, that foot's
  // ankle bent to -56° on 5 cm stairs (COM at 0.70 m). Rolling onto its toe before it lifts,
  // as a person does, relieves the ankle by the heel's angle. Only in the double support: a
  // heel up in single support would leave the ZMP the toe's line, no margin inside it, so in
  // the lead swing the stance ankle has its 25° alone (what binds on 5 cm stairs).
  v.push_back(fixed("stance_heel_rise", walk.descends_forwards ? 1.0 : 0.0,
                    walk.descends_forwards
                        ? "down a level facing forward: the trailing heel rises before lift-off"
                        : "no step down facing forward"));
  return v;
}

namespace {

struct Term {
  const char* name;
  double value;
  // past 0, the plan check refuses the walk; the multibody ZMP and the toe bearing are figures
  // the search keeps, not refusals
  bool refusal = true;
};

std::vector<Term> terms(const PlanUsage& u, const ShapingTargets& t) {
  return {{"range", u.range_margin_rad / t.range_rad},
          {"speed", (1.0 - u.speed_ratio) / t.speed},
          {"torque", (1.0 - u.torque_ratio) / t.torque},
          {"zmp", u.dynamic_zmp_margin_m / t.dynamic_zmp_m, false},
          {"terrain", (u.terrain_clearance_m + t.terrain_depth_m) / t.terrain_depth_m},
          {"leg_reach", u.leg_reach_margin_m / t.leg_reach_m},
          {"toe", u.toe_bearing_margin_m / t.toe_bearing_m, false},
          {"feet", u.feet_clear ? 1e9 : -10.0},
          {"incomplete", u.complete ? 1e9 : -10.0}};
}

}  // namespace

double shapingScore(const PlanUsage& usage, const ShapingTargets& targets) {
  // Out of reach, the other figures cover only the walk before the foot: the shortfall alone
  // says how near the plan is (without it every such plan scored −10 alike, and a search over
  // a forward stair descent, where the lead foot ran 0.1 to 3 mm short, had nothing to follow).
  if (usage.outOfReach())
    return -10.0 - std::min(std::abs(usage.reach_shortfall_m) / kReachShortfallUnit_m, 10.0);
  double worst = 1e300, broken = 0.0;
  for (const Term& term : terms(usage, targets)) {
    // a non-finite figure (a plan whose IK failed) is the worst there is
    const double v = std::isfinite(term.value) ? std::max(term.value, -10.0) : -10.0;
    worst = std::min(worst, v);
    if (v < 0.0) broken += v;
  }
  // A plan past a limit scores the sum of how far past each kind it is, so that a search sees
  // the progress on one limit while another is still broken; within every limit, the worst
  // margin. Both are continuous at 0.
  return worst < 0.0 ? broken : worst;
}

std::vector<double> shapingMargins(const PlanUsage& usage, const ShapingTargets& targets) {
  const bool out_of_reach = usage.outOfReach();
  PlanUsage figures = usage;
  if (out_of_reach) figures.complete = true;  // its shortfall is the leg reach's term below
  const double reach = -std::abs(usage.reach_shortfall_m) / targets.leg_reach_m;
  std::vector<double> out;
  for (const Term& term : terms(figures, targets)) {
    double v = std::isfinite(term.value) ? term.value : -10.0;
    if (out_of_reach) v = std::min(v, reach);
    out.push_back(std::clamp(v, -10.0, 10.0));
  }
  return out;
}

bool withinPlanLimits(const PlanUsage& usage, const ShapingTargets& targets) {
  if (!usage.complete) return false;
  for (const Term& term : terms(usage, targets))
    if (term.refusal && !(term.value >= 0.0)) return false;
  return true;
}

std::string bindingLimit(const PlanUsage& usage, const ShapingTargets& targets) {
  if (usage.outOfReach()) return "reach";
  std::string name;
  double worst = 1e300;
  for (const Term& term : terms(usage, targets)) {
    const double v = std::isfinite(term.value) ? term.value : -10.0;
    if (v < worst) {
      worst = v;
      name = term.name;
    }
  }
  return name;
}

}  // namespace lag
