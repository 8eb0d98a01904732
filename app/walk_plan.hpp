// The walk of a scenario planned without physics: the same planner, step changes and
// whole-body reference the walking controller uses, run over the whole walk, then checked
// against the robot's limits (ranges, speeds, predicted torque over nominal, swing-foot
// clearance) — `rh1bench plan`, and `run`'s check before any physics.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/lag_model_adapter.hpp"
#include "app/metrics.hpp"
#include "app/robot_model.hpp"
#include "app/scenario.hpp"
#include "app/walk_request.hpp"
#include "lag/gait_planner.hpp"
#include "lag/plan_checks.hpp"
#include "lag/whole_body_reference.hpp"

namespace rh1 {

// Everything needed to plan a scenario's walk from where the robot was placed.
struct WalkSetup {
  lag::GaitParams params;
  lag::WalkRequest request;
  std::vector<PlannedStep> steps;  // with terrain following applied
  bool follow_terrain = false;
  TerrainHeight terrain;
  SoleSize sole;
  std::string file;  // the scenario, for errors
  lag::WholeBodyParams whole_body;
};

// `initial`: the placed start state. Throws InputError (naming the scenario) for a gait the
// planner refuses.
WalkSetup makeWalkSetup(const mjModel* m, const RobotModel& robot, const Scenario& scenario,
                        const mjData* initial);
std::unique_ptr<lag::GaitPlanner> makePlanner(const WalkSetup& setup, const Scenario& scenario);

// Applies the scenario's <command> events to the planner when their time comes: each replaces
// the named parameters of every step not yet started (but the closing step), after which the
// terrain under the moved landings is followed again.
class StepChanges {
 public:
  StepChanges(const WalkSetup& setup, const Scenario& scenario);
  void applyDue(double t, lag::GaitPlanner& planner);

 private:
  WalkSetup setup_;
  std::vector<CommandEvent> commands_;
  size_t next_ = 0;
};

struct WalkPlan {
  std::vector<lag::GaitSample> samples;
  std::vector<lag::Configuration> configs;
  std::vector<lag::PlannedJointSample> joints;  // q, q̇, predicted τ per tick
  std::vector<Eigen::Vector2d> zmp_dynamics;    // the ZMP the whole-body motion needs
  std::optional<lag::PlanViolation> violation;
  std::string violation_where;  // FILE:LINE of the step that breaks the limit
};

// Plans until the walk is finished or the scenario's duration, whichever comes first.
WalkPlan planWalk(const mjModel* m, const RobotModel& robot, const Scenario& scenario,
                  const mjData* initial, const LagModel& lag_model);

// The plan's failure as a judge's failure: joint_limits (range, speed), torque, or
// self_collision (the swing foot too near the support foot).
Failure planFailure(const WalkPlan& plan);

// Plan CSV (DESIGN.md). Throws InputError when the file cannot be written.
void writePlanCsv(const std::string& path, const WalkPlan& plan, const RobotModel& robot);

}  // namespace rh1
