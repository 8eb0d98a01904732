#include "app/control/nearest_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/control/gait_shaper.hpp"
#include "app/control/walk_plan.hpp"

namespace rh1 {
namespace {

constexpr int kBisections = 5;
constexpr int kShapingBudget = 12;  // per candidate: a short search, as for a step changed online

// the candidate shaped as `run` shapes it, then the plan check at the model's tick
bool fits(Scenario candidate, const mjModel* m, const RobotModel& robot, const mjData* initial,
          const LagModel& lag_model) {
  try {
    ShapingOptions options;
    options.budget = kShapingBudget;
    shapeScenario(candidate, m, robot, initial, lag_model, options);
    const WalkPlan plan = planWalk(m, robot, candidate, initial, lag_model);
    return !plan.joints.empty() && plan.violations.empty();
  } catch (const std::exception&) {
    return false;  // a candidate the planner refuses outright does not fit
  }
}

double longestStep(const Scenario& s) {
  double longest = 0.0;
  for (const StepSpec& step : s.walk->steps) longest = std::max(longest, std::abs(step.lx));
  return longest;
}

Scenario withStepsScaled(const Scenario& s, double k) {
  Scenario c = s;
  for (StepSpec& step : c.walk->steps) {
    step.lx *= k;
    step.yaw_deg *= k;
  }
  for (CommandEvent& command : c.commands) {
    if (command.lx) *command.lx *= k;
    if (command.yaw_deg) *command.yaw_deg *= k;
  }
  return c;
}

Scenario withStepsSlowed(const Scenario& s, double f) {
  Scenario c = s;
  c.gait.step_time *= f;
  c.gait.double_support *= f;
  c.duration *= f;  // the same walk, taking longer
  return c;
}

// the largest k in (0, 1) (or the smallest f in (1, 2]) at which `make` fits, by bisection;
// NaN when even the far end does not
template <typename Make>
double bisect(double fail, double pass_end, Make make, const mjModel* m, const RobotModel& robot,
              const mjData* initial, const LagModel& lag_model) {
  if (!fits(make(pass_end), m, robot, initial, lag_model)) return std::nan("");
  double bad = fail, good = pass_end;
  for (int i = 0; i < kBisections; ++i) {
    const double mid = 0.5 * (bad + good);
    if (fits(make(mid), m, robot, initial, lag_model))
      good = mid;
    else
      bad = mid;
  }
  return good;
}

}  // namespace

NearestFit findNearestFit(const Scenario& s, const mjModel* m, const RobotModel& robot,
                          const mjData* initial, const LagModel& lag_model) {
  NearestFit out;
  if (!s.walk) return out;
  char buf[256];
  std::string tried;

  const double longest = longestStep(s);
  if (s.walk->terrain == TerrainMode::kFlat && longest > 0.02) {
    // the shortest steps that still walk: a fifth of what was asked
    const double k = bisect(
        1.0, 0.2, [&](double x) { return withStepsScaled(s, x); }, m, robot, initial, lag_model);
    if (!std::isnan(k)) {
      std::snprintf(buf, sizeof(buf), "steps of %.3f m fit (the longest asked: %.3f m)",
                    k * longest, longest);
      out.found = true;
      out.text = buf;
    } else {
      tried += "no steps down to a fifth of their length fit";
    }
  }
  const double f = bisect(
      1.0, 2.0, [&](double x) { return withStepsSlowed(s, x); }, m, robot, initial, lag_model);
  if (!std::isnan(f)) {
    std::snprintf(buf, sizeof(buf), "%s%.2f s steps (%.2f s double support) fit (asked: %.2f s)",
                  out.found ? "; or " : "", f * s.gait.step_time, f * s.gait.double_support,
                  s.gait.step_time);
    out.found = true;
    out.text += buf;
  } else {
    tried += std::string(tried.empty() ? "" : "; ") + "no step time up to twice the asked fits";
  }
  if (!out.found) out.text = tried.empty() ? "no nearby change fits" : tried;
  return out;
}

}  // namespace rh1
