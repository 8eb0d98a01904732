// The walk of a scenario planned without physics: the same planner, step changes and
// whole-body reference the walking controller uses, run over the whole walk, then checked
// against the robot's limits (ranges, speeds, predicted torque over nominal, swing-foot
// clearance) — `rh1bench plan`, and `run`'s check before any physics.
#pragma once

#include <mujoco/mujoco.h>

#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/world/lag_model_adapter.hpp"
#include "app/judge/metrics.hpp"
#include "app/world/robot_model.hpp"
#include "app/scenario/scenario.hpp"
#include "app/control/walk_request.hpp"
#include "lag/planning/gait_planner.hpp"
#include "lag/whole_body/foot_reach.hpp"
#include "lag/whole_body/plan_checks.hpp"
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
  lag::FootholdOptions sole;
  std::string file;  // the scenario, for errors
  lag::WholeBodyParams whole_body;
};

// `initial`: the placed start state. Throws InputError (naming the scenario) for a gait the
// planner refuses.
// plan_dt_s > 0 plans at that tick instead of the model's timestep (the shaping search's
// coarse plans).
WalkSetup makeWalkSetup(const mjModel* m, const RobotModel& robot, const Scenario& scenario,
                        const mjData* initial, double plan_dt_s = 0.0);
// The planner of the scenario's gait; with <gait zmp_correction="on"> its second preview
// stage works on the multibody ZMP of `lag_model` (which must outlive the planner).
std::unique_ptr<lag::TwoStagePlanner> makePlanner(const WalkSetup& setup, const Scenario& scenario,
                                                  const LagModel& lag_model);

// Applies the scenario's <command> events to the planner when their time comes: each replaces
// the named parameters of every step not yet started (but the closing step), after which the
// terrain under the moved landings is followed again.
//
// With terrain following, each landing also re-fits the steps not yet started to the ground
// where the feet really are: the feet drift from the plan (a few millimetres a step on a
// slope, where a swing foot touches down early), and a landing fitted to the planned spot
// would meet a ramp's edge or a stair nosing elsewhere.
class StepChanges {
 public:
  StepChanges(const WalkSetup& setup, const Scenario& scenario);
  void applyDue(double t, lag::TwoStagePlanner& planner);
  // a foot has landed; `drift`: where the stance foot really is less where the plan has it
  void landed(const Eigen::Vector2d& drift, lag::TwoStagePlanner& planner);
  int refits() const { return refits_; }  // re-fits that changed the plan
  // the walk's steps as changed so far; a step a command changed carries the command's line
  const std::vector<PlannedStep>& steps() const { return setup_.steps; }

 private:
  void refit(lag::TwoStagePlanner& planner);

  WalkSetup setup_;
  Eigen::Vector2d drift_ = Eigen::Vector2d::Zero();
  int refits_ = 0;
  std::vector<CommandEvent> commands_;
  size_t next_ = 0;
};

struct WalkPlan {
  // The first planned foot out of its leg's reach (met by the plan's own whole-body solve or
  // by the second preview stage's look-ahead), with the FILE:LINE of its step. The plan stops
  // before the tick it is met on: every figure below covers only the ticks before it.
  std::optional<lag::UnreachableFoot> unreachable;
  std::string unreachable_where;
  std::vector<lag::GaitSample> samples;
  std::vector<lag::Configuration> configs;
  std::vector<lag::PlannedJointSample> joints;  // q, q̇, predicted τ per tick
  std::vector<Eigen::Vector2d> zmp_dynamics;    // the ZMP the whole-body motion needs
  // [m] how far inside the planned support polygon (the standing soles; a foot whose heel
  // is up by more than 1° only by its toe edge) that ZMP stays at worst (negative:
  // outside), and when [s]
  double min_dynamic_zmp_margin = std::nan(""), min_dynamic_zmp_margin_t = 0;
  // the swing soles' least clearance above the terrain (negative: inside it)
  lag::TerrainClearance terrain_clearance;
  // the first of each kind (range, speed, torque, swing-foot clearance, swing sole in the
  // terrain), earliest first,
  // with their FILE:LINE
  std::vector<lag::PlanViolation> violations;
  std::vector<std::string> violations_where;
};

// The walk's setup with the whole-body posture nominal at the model's home keyframe: what
// the plan check and the controller both plan from. A run prepares it once and hands the same
// setup to both, so that the walk checked is the walk simulated.
WalkSetup prepareWalk(const mjModel* m, const RobotModel& robot, const Scenario& scenario,
                      const mjData* initial, const LagModel& lag_model, double plan_dt_s = 0.0);

// Plans until the walk is finished or the scenario's duration, whichever comes first.
WalkPlan planWalk(const mjModel* m, const RobotModel& robot, const Scenario& scenario,
                  const WalkSetup& setup, const LagModel& lag_model);
// The same from the placed state; plan_dt_s > 0: at that tick instead of the model's timestep.
WalkPlan planWalk(const mjModel* m, const RobotModel& robot, const Scenario& scenario,
                  const mjData* initial, const LagModel& lag_model, double plan_dt_s = 0.0);

// The plan's failures as judges' failures, one per kind it breaks: joint_limits (a foot out
// of reach, first: the cause the others near it follow from; range, speed), torque,
// self_collision (the swing foot too near the support foot) or fall (a swing sole into the
// terrain).
std::vector<Failure> planFailures(const WalkPlan& plan);

// One gait quantity as the walk uses it (the shaping's choice or the file's value), for the
// plan CSV's shape_<attribute> columns.
struct GaitValue {
  std::string attribute;
  double value = 0.0;
};

// Plan CSV (DESIGN.md), then the step number and one shape_<attribute> column per gait value:
// the same on every row, since the shaping chooses one set of values per walk. Throws
// InputError when the file cannot be written.
void writePlanCsv(const std::string& path, const WalkPlan& plan, const RobotModel& robot,
                  const std::vector<GaitValue>& gait = {});

}  // namespace rh1
