#include "app/walk/walk_plan.hpp"

#include <algorithm>
#include <cmath>

#include "app/core/errors.hpp"
#include "app/judge/support_polygon.hpp"
#include "app/walk/reach_text.hpp"
#include "app/walk/step_changes.hpp"
#include "lag/math/angles.hpp"
#include "lag/model/motion_rates.hpp"
#include "lag/whole_body/support_torques.hpp"

namespace rh1 {

namespace {

// The planned support: the soles standing on the ground. A standing foot whose pitch has left
// the ground's by more than 1° (its heel about 4 mm up) is raising its heel before lift-off
// and bears load only along its toe edge; below that the compliant contact still carries
// the heel. rest_pitch: each foot's pitch when it last stood still (the ground's).
double plannedSupportMargin(const lag::GaitSample& sample, const Eigen::Vector2d& zmp,
                            const lag::SoleRectangle& sole, double rest_pitch[2]) {
  constexpr double kHeelUp_rad = lag::degToRad(1.0);
  std::vector<Eigen::Vector2d> points;
  auto add = [&](const lag::FootState& foot, double& rest) {
    const bool still = foot.v_W.norm() < 1e-9 && foot.rpy_rate.norm() < 1e-9;
    if (still) rest = foot.pose.rpy.y();
    const bool heel_up = std::abs(foot.pose.rpy.y() - rest) > kHeelUp_rad;
    const std::array<Eigen::Vector2d, 4> c = lag::soleCorners(foot.pose, sole);
    // corners counter-clockwise from front-left: 0 and 3 are the toe edge
    points.push_back(c[0]);
    points.push_back(c[3]);
    if (!heel_up) {
      points.push_back(c[1]);
      points.push_back(c[2]);
    }
  };
  if (sample.support != lag::SupportPhase::kRight) add(sample.left, rest_pitch[0]);
  if (sample.support != lag::SupportPhase::kLeft) add(sample.right, rest_pitch[1]);
  return signedDistance(convexHull(points), zmp);
}

}  // namespace

WalkPlan planScenarioWalk(const mjModel* m, const RobotModel& robot, const Scenario& s,
                  const mjData* initial, const LagModel& lag_model, double plan_dt_s) {
  return planScenarioWalk(m, robot, s, prepareWalk(m, robot, s, initial, lag_model, plan_dt_s), lag_model);
}

WalkPlan planScenarioWalk(const mjModel* m, const RobotModel& robot, const Scenario& s,
                  const WalkSetup& setup, const LagModel& lag_model) {
  std::unique_ptr<lag::TwoStagePlanner> planner = makePlanner(setup, s, lag_model);
  StepChanges changes(setup, s);
  lag::WholeBodyReferenceSolver solver(
      lag_model.tree, lag::WholeBodyLayout::fromTree(lag_model.tree), setup.whole_body);
  WalkPlan plan;
  // the FILE:LINE of a walk's step (1-based; the start, step 0, is the <walk>'s)
  auto where = [&](int step) {
    const std::vector<PlannedStep>& steps = changes.steps();
    const int line = step >= 1 && step <= static_cast<int>(steps.size())
                         ? steps[static_cast<size_t>(step - 1)].line
                         : (s.walk ? s.walk->line : 0);
    return fileLine(s.file, line);
  };
  const long ticks = std::lround(s.duration / setup.params.dt_s);
  for (long k = 0; k < ticks && !planner->finished(); ++k) {
    changes.applyDue(planner->time(), *planner);
    const lag::GaitSample sample = planner->step();
    const lag::WholeBodyReference ref = solver.solve(sample);
    // a foot out of reach here or in the look-ahead: nothing from this tick on is real
    plan.unreachable = lag::unreachableFoot(ref, sample);
    if (!plan.unreachable) plan.unreachable = planner->unreachableAhead();
    if (plan.unreachable) {
      plan.unreachable_where = where(plan.unreachable->step);
      break;
    }
    plan.samples.push_back(sample);
    plan.configs.push_back(ref.config);
  }
  if (plan.samples.size() < 3) return plan;

  // speeds and predicted torques of the whole motion, then the checks
  const lag::MotionRates rates = lag::motionRates(lag_model.tree, plan.configs, setup.params.dt_s);
  std::vector<lag::SupportPhase> supports;
  std::vector<double> shares;
  for (const auto& sample : plan.samples) {
    supports.push_back(sample.support);
    shares.push_back(sample.right_share);
  }
  const std::vector<lag::SupportDynamics> torques =
      lag::supportTorques(lag_model.tree, lag::FootSites::fromTree(lag_model.tree), plan.configs,
                          supports, setup.params.dt_s, shares);
  const long n = static_cast<long>(robot.joints.size());
  for (size_t i = 0; i < plan.samples.size(); ++i) {
    plan.zmp_dynamics.push_back(torques[i].cop_W);
    plan.joints.push_back({plan.samples[i].t_s, plan.samples[i].phase.step, plan.configs[i].q,
                           rates.v[i].tail(n), torques[i].tau});
  }
  const lag::SoleRectangle sole = soleRectangle(m, robot, s.robot_model);
  double rest_pitch[2] = {0.0, 0.0};
  for (size_t i = 0; i < plan.samples.size(); ++i) {
    const double margin =
        plannedSupportMargin(plan.samples[i], plan.zmp_dynamics[i], sole, rest_pitch);
    if (!(margin >= plan.min_dynamic_zmp_margin)) {
      plan.min_dynamic_zmp_margin = margin;
      plan.min_dynamic_zmp_margin_t = plan.samples[i].t_s;
    }
  }
  plan.violations = lag::firstViolationOfEachKind(plan.joints, lagJointLimits(lag_model, robot));
  plan.terrain_clearance = lag::swingTerrainClearance(plan.samples, sole, setup.terrain);
  if (s.walk->collision_check) {
    if (auto clash = lag::checkSwingFootClearance(plan.samples, sole))
      plan.violations.push_back(*clash);
    if (plan.terrain_clearance.first_violation)
      plan.violations.push_back(*plan.terrain_clearance.first_violation);
  }
  std::stable_sort(
      plan.violations.begin(), plan.violations.end(),
      [](const lag::PlanViolation& a, const lag::PlanViolation& b) { return a.t_s < b.t_s; });
  for (const lag::PlanViolation& v : plan.violations) plan.violations_where.push_back(where(v.step));
  return plan;
}

}  // namespace rh1
