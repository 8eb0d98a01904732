#include "app/shaping/com_dips.hpp"

#include <algorithm>
#include <cmath>
#include <exception>

#include "app/plan/walk_plan.hpp"

namespace rh1 {
namespace {

// Of a dip, the share a stretched leg's hip-to-ankle distance loses: the leg's vertical share,
// 0.94-0.97 for a 0.58 m leg whose ankle is 0.13-0.2 m ahead of or behind the hip (a lean of
// 13-20 deg, by its geometry). Taken a little lower, a round overshoots the target slightly
// rather than creeping up on it: the 7 cm climb on 0.28 m treads ended 4.5 mm short of full
// stretch after two plans (aiming at 2 mm), the 2 cm board in 0.10 m steps 2.0 mm after three.
// 0.8 with a 6 mm target dipped deeper than needed and the trailing ankle went further past its
// range (-29.5 deg up 8 cm stairs).
constexpr double kReachPerDip = 0.9;

double worstExcess(const WalkPlan& plan) {
  double worst = -1e300;
  for (double e : plan.reach_excess_by_step) worst = std::max(worst, e);
  return worst;
}

}  // namespace

ComDipFit fitComDips(const Scenario& s, const mjModel* m, const RobotModel& robot,
                     const mjData* initial, const LagModel& lag_model, double plan_dt_s,
                     const lag::GroundHeight& terrain, const ComDipOptions& options) {
  ComDipFit fit;
  if (!s.walk || options.rounds < 1) return fit;
  Scenario trial = s;
  std::vector<double> dips;
  for (int round = 0; round < options.rounds; ++round) {
    trial.gait.com_dips = dips;
    WalkPlan plan;
    try {
      plan = planScenarioWalk(m, robot, trial, initial, lag_model, plan_dt_s, terrain,
                              /*plan_past_reach=*/true);
    } catch (const std::exception&) {
      break;  // a gait the planner refuses: the search that follows says so
    }
    ++fit.plans;
    const double worst = worstExcess(plan);
    if (round == 0) {
      fit.excess_before_m = worst;
      // only a walk out of reach gets dips: the others' searches stay as they were
      if (!plan.unreachable || plan.unreachable->tooNear()) return fit;
      dips.assign(plan.reach_excess_by_step.size() - 1, 0.0);
    }
    fit.excess_after_m = worst;
    fit.dips_m = dips;
    // (the plan may still stop at a foot out of reach in the second stage's look-ahead, whose
    // COM is the first stage's: the search that follows plans on from there)
    fit.in_reach = worst < 0.0 && !(plan.unreachable && plan.unreachable->tooNear());
    if (worst <= -options.target_m) break;
    // step n's excess is its dip's (index 0, before step 1's dip begins, has none)
    bool deeper = false;
    for (size_t n = 1; n < plan.reach_excess_by_step.size(); ++n) {
      const double over = plan.reach_excess_by_step[n] + options.target_m;
      if (!(over > 0.0) || !std::isfinite(over)) continue;
      double& d = dips[n - 1];
      const double deepened = std::min(d + over / kReachPerDip, options.max_dip_m);
      deeper = deeper || deepened > d;
      d = deepened;
    }
    if (!deeper) break;
  }
  if (std::all_of(fit.dips_m.begin(), fit.dips_m.end(), [](double d) { return d == 0.0; }))
    fit.dips_m.clear();
  return fit;
}

}  // namespace rh1
