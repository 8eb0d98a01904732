#include "app/shaping/plan_check.hpp"

#include "app/shaping/nearest_fit.hpp"

namespace rh1 {

PlanCheck checkPlan(Scenario& scenario, const Scenario& as_written, const mjModel* m,
                    const RobotModel& robot, const mjData* initial, const LagModel& lag_model,
                    bool suggest_fit, bool fit_progress) {
  PlanCheck check;
  check.shaping = shapeScenario(scenario, m, robot, initial, lag_model);
  check.setup = prepareWalk(m, robot, scenario, initial, lag_model);
  check.plan = shapedPlan(check.shaping, [&] {
    return planScenarioWalk(m, robot, scenario, check.setup, lag_model);
  });
  check.failures = planFailures(check.plan);
  check.setup.swing_knee_speed_ratio =
      swingKneeSpeedRatios(check.plan, lagJointLimits(lag_model, robot));
  // refused before physics: say what would fit (the planner's own search, not a hint)
  if (check.refused() && suggest_fit)
    check.nearest_fit = findNearestFit(as_written, m, robot, initial, lag_model, fit_progress).text;
  return check;
}

}  // namespace rh1
