// A scenario's walk set up to plan from where the robot was placed: the gait's parameters,
// the steps with terrain following applied, the ground, the sole, the whole-body posture,
// and the planner built from them. The plan check and the walking controller both start here.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "app/scenario/scenario.hpp"
#include "app/walk/walk_request.hpp"
#include "app/world/lag_model_adapter.hpp"
#include "app/world/robot_model.hpp"
#include "lag/planning/foothold.hpp"
#include "lag/planning/gait_planner.hpp"
#include "lag/whole_body/two_stage_planner.hpp"
#include "lag/whole_body/whole_body_reference.hpp"

namespace rh1 {

// Everything needed to plan a scenario's walk from where the robot was placed.
struct WalkSetup {
  lag::GaitParams params;
  lag::WalkRequest request;
  std::vector<PlannedStep> steps;            // with terrain following applied
  std::vector<PlannedStep> requested_steps;  // as the file asks, before terrain following
  bool follow_terrain = false;
  lag::GroundHeight terrain;
  lag::GroundCeiling terrain_ceiling;  // over the same ground, from the model alone
  lag::FootholdOptions sole;
  std::string file;  // the scenario, for errors
  lag::WholeBodyParams whole_body;
  // [1] per step (Phase::step), the swing leg's highest planned knee speed over its limit in
  // that step's single support (the plan check's; empty before it): what a swing raised by
  // the stepping may add to
  std::vector<double> swing_knee_speed_ratio;
};

// The terrain as the robot's "humanoid sensors" would see it: the height under (x, y) by ray
// casts into a private copy of `initial`'s world (static geoms only, so its state never
// matters). Copies share that world.
lag::GroundHeight terrainOf(const mjModel* m, const mjData* initial);
// TerrainProbe::ceiling of the same terrain (`m` must outlive it).
lag::GroundCeiling terrainCeilingOf(const mjModel* m);

// `initial`: the placed start state. Throws InputError (naming the scenario) for a gait the
// planner refuses.
// plan_dt_s > 0 plans at that tick instead of the model's timestep (the shaping search's
// coarse plans).
// `terrain`: terrainOf(m, initial) made once for many plans of the same world (the shaping
// search's: sharing it saved 1.5 % of the 6° plateau walk's shaping); empty, one is made.
WalkSetup makeWalkSetup(const mjModel* m, const RobotModel& robot, const Scenario& scenario,
                        const mjData* initial, double plan_dt_s = 0.0,
                        const lag::GroundHeight& terrain = {});
// The planner of the scenario's gait; with <gait zmp_correction="on"> its second preview
// stage works on the multibody ZMP of `lag_model` (which must outlive the planner).
std::unique_ptr<lag::TwoStagePlanner> makePlanner(const WalkSetup& setup, const Scenario& scenario,
                                                  const LagModel& lag_model);

// The walk's setup with the whole-body posture nominal at the model's home keyframe: what
// the plan check and the controller both plan from. A run prepares it once and hands the same
// setup to both, so that the walk checked is the walk simulated.
WalkSetup prepareWalk(const mjModel* m, const RobotModel& robot, const Scenario& scenario,
                      const mjData* initial, const LagModel& lag_model, double plan_dt_s = 0.0,
                      const lag::GroundHeight& terrain = {});

}  // namespace rh1
