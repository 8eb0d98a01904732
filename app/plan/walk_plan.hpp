// The walk of a scenario planned without physics: the same planner, step changes and
// whole-body reference the walking controller uses, run over the whole walk, then checked
// against the robot's limits (reach, ranges, speeds, predicted torque over nominal, swing-foot
// clearance) — `rh1bench plan`, and `run`'s check before any physics.
#pragma once

#include <mujoco/mujoco.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "app/plan/terrain_moves.hpp"
#include "app/scenario/scenario.hpp"
#include "app/walk/walk_setup.hpp"
#include "app/world/lag_model_adapter.hpp"
#include "app/world/robot_model.hpp"
#include "lag/whole_body/foot_reach.hpp"
#include "lag/whole_body/plan_checks.hpp"

namespace rh1 {

struct WalkPlan {
  // what terrain following did to the steps as the file writes them (follow only)
  TerrainMoves terrain_moves;
  // The first planned foot out of its leg's reach (met by the plan's own whole-body solve or
  // by the second preview stage's look-ahead), with the FILE:LINE of its step. The plan stops
  // before the tick it is met on: every figure below covers only the ticks before it.
  std::optional<lag::UnreachableFoot> unreachable;
  std::string unreachable_where;
  // [m] with a foot out of reach (too far, not too near) and `plan_past_reach`: how far past
  // its leg's reach any planned ankle goes over the rest of the walk, planned on with the legs
  // pointed at the feet they miss (NaN: not planned on). The first tick out of reach is barely
  // past it (a tick's travel), which tells a search little about how far a shaping is from
  // reaching; the walk's worst does.
  double max_reach_shortfall_m = std::nan("");
  // [m] per step n (index n; 0: before the middle of step 1's single support), the worst
  // hip-to-ankle distance past thigh + shank over the ticks its COM dip covers
  // (lag::comDipStep; negative: short of a straight knee, -inf: no tick planned; the end's
  // ticks past the last dip are in none), both legs;
  // past a foot out of reach only with `plan_past_reach`. What the shaping's COM dips read.
  std::vector<double> reach_excess_by_step;
  std::vector<lag::GaitSample> samples;
  std::vector<lag::Configuration> configs;
  std::vector<lag::PlannedJointSample> joints;  // q, q̇, predicted τ per tick
  std::vector<Eigen::Vector2d> zmp_dynamics;    // the ZMP the whole-body motion needs
  // [m] how far inside the planned support polygon (the part of each standing sole that
  // bears on the ground; a foot whose heel is up by more than 1° only along the front of that
  // part: PlannedSupport) that ZMP stays at worst (negative: outside), and when [s]
  double min_dynamic_zmp_margin = std::nan(""), min_dynamic_zmp_margin_t = 0;
  double min_toe_bearing_margin = std::nan(""), min_toe_bearing_margin_t = 0;
  // [m] how far the hip-to-ankle distance stays short of thigh + shank (a straight knee) at
  // worst over both legs, and when [s]. Near a straight knee the leg's reach changes with the
  // square of its bend: 2 deg is 0.1 mm of reach, less than a landing's error against its plan,
  // and the stabilizer's corrections then meet the knee's stop.
  double min_leg_reach_margin_m = std::nan(""), min_leg_reach_margin_t = 0;
  // the swing soles' least clearance above the terrain (negative: inside it)
  lag::TerrainClearance terrain_clearance;
  // the first of each kind (range, speed, torque, swing-foot clearance, swing sole in the
  // terrain), earliest first,
  // with their FILE:LINE
  std::vector<lag::PlanViolation> violations;
  std::vector<std::string> violations_where;
};

// Plans until the walk is finished or the scenario's duration, whichever comes first: the
// whole-body plan of a scenario (lag::planWalk is the first stage's alone, footsteps and COM).
// `plan_past_reach`: on past a foot out of reach, for max_reach_shortfall_m alone (it costs the
// rest of the walk's plan).
WalkPlan planScenarioWalk(const mjModel* m, const RobotModel& robot, const Scenario& scenario,
                  const WalkSetup& setup, const LagModel& lag_model, bool plan_past_reach = false);
// The same from the placed state; plan_dt_s > 0: at that tick instead of the model's timestep;
// `terrain`: terrainOf(m, initial), shared by many plans (empty: one is made).
WalkPlan planScenarioWalk(const mjModel* m, const RobotModel& robot, const Scenario& scenario,
                  const mjData* initial, const LagModel& lag_model, double plan_dt_s = 0.0,
                  const lag::GroundHeight& terrain = {}, bool plan_past_reach = false);

// Per step, the swing leg's highest planned knee speed over its limit (WalkSetup::
// swing_knee_speed_ratio); 0 for a step without a planned single support.
std::vector<double> swingKneeSpeedRatios(const WalkPlan& plan, const lag::JointLimits& limits);

}  // namespace rh1
