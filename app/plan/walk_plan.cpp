#include "app/plan/walk_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>

#include "app/core/errors.hpp"
#include "app/plan/plan_threads.hpp"
#include "app/plan/planned_support.hpp"
#include "app/plan/reach_text.hpp"
#include "app/plan/streamed_torques.hpp"
#include "app/walk/step_changes.hpp"
#include "lag/math/angles.hpp"
#include "lag/planning/com_height.hpp"

namespace rh1 {
namespace {

// How far each leg's hip-to-ankle distance is past thigh + shank (negative: short of it), the
// worse of the two legs, noted per step of the COM dips (lag::comDipStep)
class ReachExcess {
 public:
  ReachExcess(int num_steps, double single_support_s, const double full_reach[2])
      : single_support_s_(single_support_s),
        full_{full_reach[0], full_reach[1]},
        by_step_(static_cast<size_t>(num_steps) + 1, -std::numeric_limits<double>::infinity()) {}

  double note(const lag::GaitSample& sample, const lag::WholeBodyReference& ref) {
    const double excess =
        std::max(ref.left.hip_to_ankle_m - full_[0], ref.right.hip_to_ankle_m - full_[1]);
    const size_t n = static_cast<size_t>(
        std::max(lag::comDipStep(sample.phase, single_support_s_), 0));
    if (n < by_step_.size()) by_step_[n] = std::max(by_step_[n], excess);  // else after the dips
    return excess;
  }
  std::vector<double> byStep() && { return std::move(by_step_); }

 private:
  double single_support_s_;
  double full_[2];
  std::vector<double> by_step_;
};

// [m] the worst of hip-to-ankle distance past thigh + shank from tick k (sample, ref) to the
// walk's end, planning on past the first foot out of reach (WalkPlan::max_reach_shortfall_m)
double worstReachShortfall(lag::TwoStagePlanner& planner, StepChanges& changes,
                           lag::WholeBodyReferenceSolver& solver, lag::GaitSample sample,
                           lag::WholeBodyReference ref, ReachExcess& excess, long k, long ticks) {
  double worst = 0.0;
  for (;;) {
    worst = std::max(worst, excess.note(sample, ref));
    if (++k >= ticks || planner.finished()) return worst;
    changes.applyDue(planner.time(), planner);
    sample = planner.step();
    ref = solver.solve(sample);
  }
}

}  // namespace

WalkPlan planScenarioWalk(const mjModel* m, const RobotModel& robot, const Scenario& s,
                  const mjData* initial, const LagModel& lag_model, double plan_dt_s,
                  const lag::GroundHeight& terrain, bool plan_past_reach) {
  return planScenarioWalk(m, robot, s,
                          prepareWalk(m, robot, s, initial, lag_model, plan_dt_s, terrain),
                          lag_model, plan_past_reach);
}

WalkPlan planScenarioWalk(const mjModel* m, const RobotModel& robot, const Scenario& s,
                  const WalkSetup& setup, const LagModel& lag_model, bool plan_past_reach) {
  std::unique_ptr<lag::TwoStagePlanner> planner = makePlanner(setup, s, lag_model);
  StepChanges changes(setup, s);
  const lag::WholeBodyLayout layout = lag::WholeBodyLayout::fromTree(lag_model.tree);
  lag::WholeBodyReferenceSolver solver(lag_model.tree, layout, setup.whole_body);
  const double full_reach[2] = {layout.left.thigh_m + layout.left.shank_m,
                                layout.right.thigh_m + layout.right.shank_m};
  WalkPlan plan;
  ReachExcess reach_excess(static_cast<int>(setup.steps.size()),
                           setup.params.step_time_s - setup.params.double_support_s, full_reach);
  if (setup.follow_terrain) {
    plan.terrain_moves.followed = true;
    const size_t n = std::min(setup.steps.size(), setup.requested_steps.size());
    for (size_t i = 0; i < n; ++i)
      countTerrainMove(setup.requested_steps[i].params.lx, setup.steps[i].params.lx,
                       plan.terrain_moves);
  }
  // the FILE:LINE of a walk's step (1-based; the start, step 0, is the <walk>'s)
  auto where = [&](int step) {
    const std::vector<PlannedStep>& steps = changes.steps();
    const int line = step >= 1 && step <= static_cast<int>(steps.size())
                         ? steps[static_cast<size_t>(step - 1)].line
                         : (s.walk ? s.walk->line : 0);
    return fileLine(s.file, line);
  };
  const long ticks = std::lround(s.duration / setup.params.dt_s);
  // Each tick's rates and torques follow on a second thread (planThreads()), up to a batch
  // of ticks behind: until streamed.finish() only that thread touches plan.joints and
  // plan.zmp_dynamics, and this one the rest of the plan. At most `ticks` samples are pushed
  // (one a tick), so the reserved vectors never move while the worker reads them.
  plan.samples.reserve(static_cast<size_t>(std::max(ticks, 0L)));
  plan.configs.reserve(static_cast<size_t>(std::max(ticks, 0L)));
  plan.joints.reserve(plan.configs.capacity());
  plan.zmp_dynamics.reserve(plan.configs.capacity());
  const lag::SoleRectangle sole = soleRectangle(m, robot, s.robot_model);
  PlannedSupport support(setup.terrain, setup.sole, sole);
  const long n = static_cast<long>(robot.joints.size());
  auto dynamicsOf = [&](size_t, const lag::GaitSample& sample, const lag::Configuration& config,
                        const Eigen::VectorXd& v, lag::SupportDynamics& dynamics) {
    plan.zmp_dynamics.push_back(dynamics.cop_W);
    plan.joints.push_back(
        {sample.t_s, sample.phase.step, config.q, v.tail(n), std::move(dynamics.tau)});
  };
  StreamedTorques streamed(lag_model.tree, setup.params.dt_s, plan.samples, plan.configs,
                           dynamicsOf, planThreads() > 1);
  for (long k = 0; k < ticks && !planner->finished(); ++k) {
    changes.applyDue(planner->time(), *planner);
    const lag::GaitSample sample = planner->step();
    lag::WholeBodyReference ref = solver.solve(sample);
    // a foot out of reach here or in the look-ahead: nothing from this tick on is real
    plan.unreachable = lag::unreachableFoot(ref, sample);
    if (!plan.unreachable) plan.unreachable = planner->unreachableAhead();
    if (plan.unreachable) {
      plan.unreachable_where = where(plan.unreachable->step);
      if (plan_past_reach && !plan.unreachable->tooNear())
        plan.max_reach_shortfall_m = worstReachShortfall(*planner, changes, solver, sample, ref,
                                                         reach_excess, k, ticks);
      break;
    }
    const double reach_margin = -reach_excess.note(sample, ref);
    if (!(reach_margin >= plan.min_leg_reach_margin_m)) {
      plan.min_leg_reach_margin_m = reach_margin;
      plan.min_leg_reach_margin_t = sample.t_s;
    }
    plan.samples.push_back(sample);
    plan.configs.push_back(std::move(ref.config));  // this tick's; not copied
    streamed.published(plan.samples.size());
  }
  plan.reach_excess_by_step = std::move(reach_excess).byStep();
  if (plan.samples.size() < 3) return plan;

  // the checks of the feet's paths need no torques: made while the worker finishes
  plan.terrain_clearance = lag::swingTerrainClearance(plan.samples, sole, setup.terrain, 0.002,
                                                         setup.terrain_ceiling);
  std::optional<lag::PlanViolation> clash;
  if (s.walk->collision_check) clash = lag::checkSwingFootClearance(plan.samples, sole);
  streamed.finish();
  for (size_t i = 0; i < plan.samples.size(); ++i) {
    const double margin = support.margin(plan.samples[i], plan.zmp_dynamics[i]);
    const double toe = support.toeBearingMargin(plan.samples[i], plan.zmp_dynamics[i]);
    if (std::isfinite(toe) && !(toe >= plan.min_toe_bearing_margin)) {
      plan.min_toe_bearing_margin = toe;
      plan.min_toe_bearing_margin_t = plan.samples[i].t_s;
    }
    if (!(margin >= plan.min_dynamic_zmp_margin)) {
      plan.min_dynamic_zmp_margin = margin;
      plan.min_dynamic_zmp_margin_t = plan.samples[i].t_s;
    }
  }
  plan.violations = lag::firstViolationOfEachKind(plan.joints, lagJointLimits(lag_model, robot));
  if (s.walk->collision_check) {
    if (clash) plan.violations.push_back(*clash);
    if (plan.terrain_clearance.first_violation)
      plan.violations.push_back(*plan.terrain_clearance.first_violation);
  }
  std::stable_sort(
      plan.violations.begin(), plan.violations.end(),
      [](const lag::PlanViolation& a, const lag::PlanViolation& b) { return a.t_s < b.t_s; });
  for (const lag::PlanViolation& v : plan.violations) plan.violations_where.push_back(where(v.step));
  return plan;
}

std::vector<double> swingKneeSpeedRatios(const WalkPlan& plan, const lag::JointLimits& limits) {
  auto index = [&](const char* name) {
    const auto it = std::find(limits.names.begin(), limits.names.end(), name);
    if (it == limits.names.end())
      throw std::logic_error(std::string("swingKneeSpeedRatios: no joint ") + name);
    return static_cast<long>(it - limits.names.begin());
  };
  const long knee[2] = {index("l_knee_pitch"), index("r_knee_pitch")};
  std::vector<double> ratio;
  for (size_t k = 0; k < plan.samples.size() && k < plan.joints.size(); ++k) {
    const lag::GaitSample& s = plan.samples[k];
    if (s.support == lag::SupportPhase::kDouble) continue;
    const long j = knee[s.support == lag::SupportPhase::kRight ? 0 : 1];  // the swing leg's
    const size_t step = static_cast<size_t>(std::max(s.phase.step, 0));
    if (ratio.size() <= step) ratio.resize(step + 1, 0.0);
    ratio[step] = std::max(ratio[step], std::abs(plan.joints[k].qd[j]) / limits.max_speed[j]);
  }
  return ratio;
}

}  // namespace rh1
