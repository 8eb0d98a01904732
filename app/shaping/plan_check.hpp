// The plan check `run` makes before any physics, shared by `run`, `plan` and `validate --plan`
// so that the three cannot drift apart: the walk shaped as `run` shapes it, planned whole,
// checked against the robot's limits and the legs' reach, and, for a refused plan, the
// nearest change that fits.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "app/shaping/gait_shaper.hpp"
#include "app/plan/walk_plan.hpp"
#include "app/judge/metrics.hpp"
#include "app/world/robot_model.hpp"
#include "app/scenario/scenario.hpp"
#include "app/world/lag_model_adapter.hpp"
#include "app/plan_report/plan_failures.hpp"

namespace rh1 {

struct PlanCheck {
  ShapingReport shaping;
  WalkSetup setup;  // what the plan was planned from: `run` walks the same setup
  WalkPlan plan;
  std::vector<Failure> failures;  // planFailures(plan): empty when the plan is kept
  std::string nearest_fit;        // for a refused plan, when asked: findNearestFit's text
  bool refused() const { return !failures.empty(); }
};

// `scenario` (with a walk) is shaped in place; `as_written` is it as parsed, for the nearest
// fit's search (`fit_progress`: its progress bar, on a terminal). `initial`: the placed start
// state. Throws InputError for a gait the planner refuses outright.
PlanCheck checkPlan(Scenario& scenario, const Scenario& as_written, const mjModel* m,
                    const RobotModel& robot, const mjData* initial, const LagModel& lag_model,
                    bool suggest_fit, bool fit_progress = false);

}  // namespace rh1
