// Gait shaping: the planner's choice of every gait quantity beyond the paper's step timing,
// COM height and swing height (toe-off, the ZMP point in the foot, the COM profile across
// level changes, the swing's vertical share, the pelvis lean, the clearances), from the walk's
// geometry and Rh-1's limits.
//
// Two parts, both deterministic:
//  - shapingRules(): closed-form starting values from the footsteps and the leg's geometry,
//    each with the range a search may move it in and the reason it starts where it does;
//  - shapingScore(): one number for how well a planned walk keeps to every limit, the worst
//    of the margins to each kind of limit, each normalised by the margin the planner aims to
//    keep (ShapingTargets). A search over the free quantities maximises it; >= 1 keeps every
//    target margin, > 0 keeps every limit.
// The search itself needs the whole plan check (the app's, over the real terrain), so it
// runs there; lag gives it the variables, their bounds and the objective.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "lag/footsteps/footsteps.hpp"

namespace lag {

// What a walk asks of the legs, from its footsteps (feet as planFootsteps gives them).
struct WalkGeometry {
  double max_forward_m = 0.0;   // [m] the longest step forward (lx > 0)
  double max_backward_m = 0.0;  // [m] the longest step backward (|lx| of lx < 0)
  double max_rise_m = 0.0;      // [m] the highest landing above its support foot
  double max_descent_m = 0.0;   // [m] the deepest landing below its support foot
  double max_slope_up_rad = 0.0;    // [rad] steepest ground a foot stands on, rising ahead
  double max_slope_down_rad = 0.0;  // [rad] steepest ground falling ahead
  bool descends_backwards = false;  // a step down taken with lx < 0
  bool descends_forwards = false;   // a step down taken with lx > 0 (facing down the stairs)
  // a step with lx < 0 (walkGeometry; the caller adds those that commands during the walk ask)
  bool steps_backward = false;
  bool levelChanges() const { return max_rise_m > kLevelChange_m || max_descent_m > kLevelChange_m; }
};
WalkGeometry walkGeometry(const std::vector<Footstep>& feet, const std::vector<StepParams>& steps);

// The leg's geometry that the rules use, from the robot model.
struct LegGeometry {
  // [m] the ankle axis ahead of the sole centre (negative: behind it); Rh-1: -0.045
  double ankle_ahead_of_sole_centre_m = -0.045;
  double sole_half_length_m = 0.11;     // [m]
  double home_com_height_m = 0.75;      // [m] COM above the soles in the home posture
  double ankle_pitch_limit_rad = 0.436;  // [rad] |ankle pitch| bound (Table I: 25°)
};

// [s] a single support shorter than this is a quick swing: walking forwards, its toe-off
// turns and levels out sooner (shapingRules). Below the 0.5 s swing of 0.6 s steps, where the
// paper's timing still fits 0.175 m steps (1.0 km/h) and keeps a wider ZMP margin at the stop.
inline constexpr double kShortSwing_s = 0.48;

// One shaping quantity, named as the scenario attribute that would set it explicitly
// (`<gait toe_off_deg=…>`), in that attribute's unit.
struct ShapingVariable {
  std::string attribute;
  double value = 0.0;  // the rule's starting value
  double lo = 0.0, hi = 0.0;  // what a search may move it within
  std::string why;     // the rule, as `plan` prints it
};

// The walk's timing and the user's v1 values the rules start from.
struct ShapingInputs {
  double step_time_s = 0.8;
  double double_support_s = 0.2;
  double com_height_m = 0.75;   // [m] the user's com_height, or the home COM height
  double swing_height_m = 0.04;  // [m] the user's swing_height (or its default)
};

// The starting values of every shaping quantity for this walk, in a fixed order. Quantities a
// walk does not need (a lean on flat ground, a vertical swing share without level changes) come
// with lo == hi == value, so a search leaves them as they are.
std::vector<ShapingVariable> shapingRules(const WalkGeometry& walk, const LegGeometry& leg,
                                          const ShapingInputs& inputs);

// A planned walk's use of each kind of limit (the plan check's figures).
struct PlanUsage {
  double range_margin_rad = 1.0;  // the joint angle nearest its bound (negative: past it)
  double speed_ratio = 0.0;       // peak |q̇| / limit
  double torque_ratio = 0.0;      // peak predicted |τ| / nominal
  double dynamic_zmp_margin_m = 0.1;  // the multibody ZMP inside the planned support
  // [m] with one heel rising in a double support (that sole bears on its toe line alone), how
  // far inside its own sole the other sole's centre of pressure must be for the split and the
  // multibody ZMP to hold together (negative: they cannot)
  double toe_bearing_margin_m = 0.1;
  double terrain_clearance_m = 0.0;   // the swing soles above the terrain (negative: inside)
  double leg_reach_margin_m = 0.1;    // hip-to-ankle distance short of a straight leg
  bool feet_clear = true;             // swing sole kept from the support sole
  bool complete = true;               // the plan reached the walk's end
  // [m] an incomplete plan stopped by a foot out of reach: how far past the leg's reach (or
  // inside its shortest) that foot was; NaN for any other stop
  double reach_shortfall_m = std::numeric_limits<double>::quiet_NaN();
  // a plan stopped by a foot out of reach (its shortfall known)
  bool outOfReach() const { return !complete && std::isfinite(reach_shortfall_m); }
};

// [m] a plan whose foot is out of reach scores −10 less one per this much of shortfall (at
// most −20), so a search among such plans sees which is nearer reaching
inline constexpr double kReachShortfallUnit_m = 0.001;

// The margin the planner aims to keep to each limit: the score's unit per kind.
struct ShapingTargets {
  double range_rad = 2.0 * kPi / 180.0;  // 2° inside every joint range
  double speed = 0.10;                    // 10 % under every speed limit
  // 20 % under every nominal torque: the closed loop's weight acceptance adds 15-16 % of
  // nominal to the plan's peak (course_mixed's lead hip onto a tread: 0.844 planned, 0.992 in
  // the run, 1.005 with the contact of mjcf/README.md), and with 10 % such walks passed or
  // failed on a fraction of a percent
  double torque = 0.20;
  double dynamic_zmp_m = 0.010;           // 10 mm inside the planned support
  // 10 mm inside the other sole while one bears on its toe. Up the 10° ramp the shaping raised
  // the heel through the whole 0.1 s double support: 150 N still on the trailing toe, with a
  // flat foot's planned ankle torque (2 N·m for the 20 it takes), and the run's hip pitch
  // 1.127 × nominal against 0.925 × planned; scoring this figure, the search keeps the heel
  // down longer (0.067 s) and the run meets 1.057 ×.
  double toe_bearing_m = 0.010;
  double terrain_depth_m = 0.002;         // the plan check's own tolerance into the terrain
  // [m] of leg reach kept short of a straight knee, for the closed loop's corrections. The
  // range target keeps the knee 2 deg bent, only 0.1 mm of reach: up the 10 deg ramp, plans
  // 0.4-1.0 mm short of straight had the trailing knee meet its stop in the run (its
  // reference straightened and snapped back at 1.1-1.3 x the knee's speed limit); the
  // hand-tuned gait, 1.1 mm short, walks. 5 mm is a knee bent about 15 deg.
  double leg_reach_m = 0.005;
};

// The worst normalised margin: min over (range margin / target, (1 − speed ratio) / target,
// (1 − torque ratio) / target, ZMP margin / target, toe bearing margin / target,
// (clearance + depth) / depth, leg reach margin / target), each term floored at −10; an
// incomplete plan or swing feet that meet count −10. Past a limit (a term < 0), the sum of the
// negative terms instead, so each broken limit counts. A plan stopped by a foot out of reach
// scores −10 − shortfall / kReachShortfallUnit_m (down to −20) alone.
double shapingScore(const PlanUsage& usage, const ShapingTargets& targets = {});
// Each kind of limit's normalised margin on its own, in this order: range, speed, torque, zmp,
// terrain, leg_reach, toe, feet, incomplete; each held to [−10, 10]. A search that treats
// every limit as a constraint of its own (the app's shaping rescue) reads these instead of
// their worst. For a plan stopped by a foot out of reach, every margin is at most
// −shortfall / ShapingTargets::leg_reach_m (its figures cover only the walk before the foot):
// the leg reach's margin goes on from the complete plans' through 0 at full stretch, where
// shapingScore's −10 would put a cliff.
std::vector<double> shapingMargins(const PlanUsage& usage, const ShapingTargets& targets = {});
// Whether the plan keeps every limit the plan check refuses a walk for: every term but the
// ZMP's and the toe bearing's at 0 or above. The multibody ZMP outside the planned support is a
// figure the search aims to keep, not a refusal: a plan within every limit but that one is a
// better pick than one past a joint's range by less than the ZMP term's shortfall
// (course_mixed's shaping picked an ankle 0.00007 rad past its bound that way once the plan
// counted a heel rising off a ramp's edge as bearing on the edge alone).
bool withinPlanLimits(const PlanUsage& usage, const ShapingTargets& targets = {});
// The term that sets the score, by name ("range", "speed", "torque", "zmp", "toe", "terrain",
// "leg_reach", "feet", "incomplete", "reach"), for `plan` and `tune` to say what binds.
std::string bindingLimit(const PlanUsage& usage, const ShapingTargets& targets = {});

}  // namespace lag
