#include "app/shaping/nearest_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/shaping/gait_shaper.hpp"
#include "app/walk/walk_plan.hpp"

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
    const WalkPlan plan = planScenarioWalk(m, robot, candidate, initial, lag_model);
    return !plan.joints.empty() && !plan.unreachable && plan.violations.empty();
  } catch (const std::exception&) {
    return false;  // a candidate the planner refuses outright does not fit
  }
}

// A step's width is scaled towards the format's standing width, not towards zero: the feet
// side by side at the default distance is the step of no length sideways.
const double kStandingWidth_m = StepSpec{}.ly;

double longestStep(const Scenario& s) {
  double longest = 0.0;
  for (const StepSpec& step : s.walk->steps) longest = std::max(longest, std::abs(step.lx));
  return longest;
}

// the step width farthest from standing (wider or narrower) [m]
double widestStep(const Scenario& s) {
  double widest = kStandingWidth_m;
  for (const StepSpec& step : s.walk->steps)
    if (std::abs(step.ly - kStandingWidth_m) > std::abs(widest - kStandingWidth_m))
      widest = step.ly;
  return widest;
}

double scaledWidth(double ly, double k) {
  return kStandingWidth_m + k * (ly - kStandingWidth_m);
}

Scenario withStepsScaled(const Scenario& s, double k) {
  Scenario c = s;
  for (StepSpec& step : c.walk->steps) {
    step.lx *= k;
    step.ly = scaledWidth(step.ly, k);
    step.yaw_deg *= k;
  }
  for (CommandEvent& command : c.commands) {
    if (command.lx) *command.lx *= k;
    if (command.ly) *command.ly = scaledWidth(*command.ly, k);
    if (command.yaw_deg) *command.yaw_deg *= k;
  }
  return c;
}

// "steps of 0.180 m fit (the longest asked: 0.190 m)", with the width when it was scaled too
std::string shorterStepsText(double k, double longest, double widest, bool lengthwise,
                             bool widthwise) {
  char buf[256];
  if (lengthwise && widthwise)
    std::snprintf(buf, sizeof(buf),
                  "steps of %.3f m, %.3f m apart, fit (the longest asked: %.3f m, the widest: "
                  "%.3f m)",
                  k * longest, scaledWidth(widest, k), longest, widest);
  else if (widthwise)
    std::snprintf(buf, sizeof(buf), "steps %.3f m apart fit (the widest asked: %.3f m)",
                  scaledWidth(widest, k), widest);
  else
    std::snprintf(buf, sizeof(buf), "steps of %.3f m fit (the longest asked: %.3f m)",
                  k * longest, longest);
  return buf;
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

  const double longest = longestStep(s), widest = widestStep(s);
  const bool lengthwise = longest > 0.02;
  const bool widthwise = std::abs(widest - kStandingWidth_m) > 0.02;
  if (s.walk->terrain == TerrainMode::kFlat && (lengthwise || widthwise)) {
    // the shortest steps that still walk: a fifth of what was asked
    const double k = bisect(
        1.0, 0.2, [&](double x) { return withStepsScaled(s, x); }, m, robot, initial, lag_model);
    if (!std::isnan(k)) {
      out.found = true;
      out.text = shorterStepsText(k, longest, widest, lengthwise, widthwise);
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
