#include "app/control/walk_plan.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "lag/math/angles.hpp"
#include "app/core/atomic_file.hpp"
#include "app/core/errors.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/judge/support_polygon.hpp"
#include "app/world/terrain_probe.hpp"
#include "app/control/reach_text.hpp"
#include "lag/model/motion_rates.hpp"
#include "lag/whole_body/support_torques.hpp"

namespace rh1 {
namespace {

lag::FootPose solePose(const mjData* d, int site) {
  lag::FootPose p;
  p.p_W = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
  const double* R = d->site_xmat + 9 * site;
  p.rpy = Eigen::Vector3d(std::atan2(R[7], R[8]), std::asin(-R[6]), std::atan2(R[3], R[0]));
  return p;
}

}  // namespace

WalkSetup makeWalkSetup(const mjModel* m, const RobotModel& robot, const Scenario& s,
                        const mjData* initial, double plan_dt_s) {
  WalkSetup w;
  // the terrain as the robot's "humanoid sensors" would see it: a private copy of the world
  // for ray casts (static geoms only, so its state never matters)
  auto probe = std::make_shared<DataPtr>(makeData(m));
  mj_copyData(probe->get(), m, initial);
  w.terrain = [m, probe](double x, double y) { return terrainHeight(m, probe->get(), x, y); };

  w.request.left0 = solePose(initial, robot.sole_sites[0]);
  w.request.right0 = solePose(initial, robot.sole_sites[1]);
  w.request.first_swing = s.walk->first;
  w.request.p_W_com0 =
      Eigen::Map<const Eigen::Vector3d>(initial->subtree_com + 3 * robot.root_body);
  w.steps = expandSteps(*s.walk);
  w.requested_steps = w.steps;
  w.follow_terrain = s.walk->terrain == TerrainMode::kFollow;
  w.sole.half_length_m = m->geom_size[3 * robot.sole_geoms[0]];
  w.sole.half_width_m = m->geom_size[3 * robot.sole_geoms[0] + 1];
  w.sole.support_point_x_m = s.gait.zmp_offset_x;
  w.sole.keep_zmp_from_edges = true;
  w.sole.edge_clearance_m = s.walk->edge_clearance;
  w.sole.riser_clearance_m = s.walk->riser_clearance;
  w.file = s.file;
  if (w.follow_terrain)
    followTerrain(w.steps, 0, w.request.left0, w.request.right0, w.request.first_swing, w.terrain,
                  w.sole, w.file);
  for (const auto& step : w.steps) w.request.steps.push_back(step.params);

  const double sole_z = 0.5 * (w.request.left0.p_W.z() + w.request.right0.p_W.z());
  w.params = gaitParams(s.gait, w.request.p_W_com0.z() - sole_z,
                        plan_dt_s > 0.0 ? plan_dt_s : m->opt.timestep,
                        m->geom_size[3 * robot.sole_geoms[0]]);
  w.whole_body.com_tolerance_m = 1e-9;
  return w;
}

std::unique_ptr<lag::TwoStagePlanner> makePlanner(const WalkSetup& setup, const Scenario& s,
                                                  const LagModel& lag_model) {
  std::optional<lag::WholeBodyModel> whole_body;
  if (s.gait.zmp_correction) {
    whole_body =
        lag::WholeBodyModel{&lag_model.tree, lag::WholeBodyLayout::fromTree(lag_model.tree),
                            setup.whole_body, lag::FootSites::fromTree(lag_model.tree)};
  }
  try {
    return std::make_unique<lag::TwoStagePlanner>(setup.params, setup.request, whole_body);
  } catch (const std::exception& e) {
    throw InputError(fileLine(s.file, s.gait.line),
                     std::string("the gait cannot be planned: ") + e.what());
  }
}

StepChanges::StepChanges(const WalkSetup& setup, const Scenario& s)
    : setup_(setup), commands_(s.commands) {
  std::stable_sort(commands_.begin(), commands_.end(),
                   [](const CommandEvent& a, const CommandEvent& b) { return a.at < b.at; });
}

void StepChanges::applyDue(double t, lag::TwoStagePlanner& planner) {
  while (next_ < commands_.size() && commands_[next_].at <= t + 1e-9) {
    const lag::StepCommand command = stepCommand(commands_[next_]);
    const size_t started = static_cast<size_t>(planner.numStartedSteps());
    // the command changes what the file asked for; terrain following then fits it again
    std::vector<PlannedStep>& steps = setup_.follow_terrain ? setup_.requested_steps : setup_.steps;
    for (size_t i = started; i < steps.size(); ++i) {
      if (isClosingStep(steps, i)) continue;
      steps[i].params = lag::applyCommand(steps[i].params, command);
      steps[i].line = commands_[next_].line;  // a finding at this step names the command
      if (command.lz) steps[i].lz_given = true;
      if (command.roll) steps[i].roll_given = true;
      if (command.pitch) steps[i].pitch_given = true;
    }
    if (setup_.follow_terrain) {
      refit(planner);
    } else {
      std::vector<lag::StepParams> future;
      for (size_t i = started; i < steps.size(); ++i) future.push_back(steps[i].params);
      planner.replaceFutureSteps(future);
    }
    ++next_;
  }
}

void StepChanges::landed(const Eigen::Vector2d& drift, lag::TwoStagePlanner& planner) {
  if (!setup_.follow_terrain) return;  // flat ground: a drift changes nothing
  drift_ = drift;
  refit(planner);
}

void StepChanges::refit(lag::TwoStagePlanner& planner) {
  const size_t started = static_cast<size_t>(planner.numStartedSteps());
  // the started steps as the planner has them (they only lay out the feet), the rest as asked
  std::vector<PlannedStep> steps = setup_.requested_steps;
  for (size_t i = 0; i < started && i < steps.size(); ++i) steps[i] = setup_.steps[i];
  // the walk's start moved by the drift puts every planned foot where it really is
  lag::FootPose left0 = setup_.request.left0, right0 = setup_.request.right0;
  left0.p_W.head<2>() += drift_;
  right0.p_W.head<2>() += drift_;
  try {
    followTerrain(steps, started, left0, right0, setup_.request.first_swing, setup_.terrain,
                  setup_.sole, setup_.file);
  } catch (const InputError&) {
    return;  // no acceptable landing where the feet really are: keep the plan as it is
  }
  bool changed = steps.size() != setup_.steps.size();
  for (size_t i = started; !changed && i < steps.size(); ++i) {
    const lag::StepParams &a = steps[i].params, &b = setup_.steps[i].params;
    changed = std::abs(a.lx - b.lx) > 1e-6 || std::abs(a.ly - b.ly) > 1e-6 ||
              std::abs(a.lz - b.lz) > 1e-6 || std::abs(a.roll - b.roll) > 1e-6 ||
              std::abs(a.pitch - b.pitch) > 1e-6 || std::abs(a.yaw - b.yaw) > 1e-6;
  }
  if (!changed) return;
  std::vector<lag::StepParams> future;
  for (size_t i = started; i < steps.size(); ++i) future.push_back(steps[i].params);
  try {
    planner.replaceFutureSteps(future);
  } catch (const std::logic_error&) {
    return;  // the walk is closing: nothing left to re-fit
  }
  setup_.steps = std::move(steps);
  ++refits_;
}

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

WalkSetup prepareWalk(const mjModel* m, const RobotModel& robot, const Scenario& s,
                      const mjData* initial, const LagModel& lag_model, double plan_dt_s) {
  WalkSetup setup = makeWalkSetup(m, robot, s, initial, plan_dt_s);
  setup.whole_body.q_nominal = lagConfiguration(lag_model, m->key_qpos + robot.home_key * m->nq).q;
  return setup;
}

WalkPlan planWalk(const mjModel* m, const RobotModel& robot, const Scenario& s,
                  const mjData* initial, const LagModel& lag_model, double plan_dt_s) {
  return planWalk(m, robot, s, prepareWalk(m, robot, s, initial, lag_model, plan_dt_s), lag_model);
}

WalkPlan planWalk(const mjModel* m, const RobotModel& robot, const Scenario& s,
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

std::vector<Failure> planFailures(const WalkPlan& plan) {
  std::vector<Failure> out;
  if (plan.unreachable) {
    Failure f;
    f.criterion = Criterion::kJointLimits;  // the leg's length is the knee's straight stop
    f.value = plan.unreachable->distance_m;
    f.limit = plan.unreachable->reach_m;
    f.time = plan.unreachable->t_s;
    f.detail = "the plan puts a foot out of reach before any physics: " +
               unreachableText(*plan.unreachable, plan.unreachable_where);
    out.push_back(f);
  }
  for (size_t i = 0; i < plan.violations.size(); ++i) {
    const lag::PlanViolation& v = plan.violations[i];
    Failure f;
    switch (v.kind) {
      case lag::PlanViolation::Kind::kRange:
      case lag::PlanViolation::Kind::kSpeed:
        f.criterion = Criterion::kJointLimits;
        break;
      case lag::PlanViolation::Kind::kTorque:
        f.criterion = Criterion::kTorque;
        break;
      case lag::PlanViolation::Kind::kFootClearance:
        f.criterion = Criterion::kSelfCollision;
        break;
      case lag::PlanViolation::Kind::kTerrainClearance:
        f.criterion = Criterion::kFall;  // the judges count a sole striking the terrain as a fall
        break;
    }
    f.value = v.value;
    f.limit = v.limit;
    f.time = v.t_s;
    f.detail = "the plan breaks a limit before any physics (" + plan.violations_where[i] +
               "): " + v.message();
    out.push_back(f);
  }
  return out;
}

void writePlanCsv(const std::string& path, const WalkPlan& plan, const RobotModel& robot,
                  const std::vector<GaitValue>& gait) {
  AtomicFile file(path);
  std::ostream& out = file.stream();
  out << "t,support,zmp_ref_x,zmp_ref_y,com_x,com_y,com_z,com_ddx,com_ddy,lfoot_x,lfoot_y,"
         "lfoot_z,lfoot_roll,lfoot_pitch,lfoot_yaw,rfoot_x,rfoot_y,rfoot_z,rfoot_roll,"
         "rfoot_pitch,rfoot_yaw";
  for (const char* prefix : {",q_", ",qd_", ",tau_"})
    for (const auto& j : robot.joints) out << prefix << j.name;
  out << ",zmp_dyn_x,zmp_dyn_y,step";
  for (const GaitValue& g : gait) out << ",shape_" << g.attribute;
  out << '\n';
  char buf[64];
  auto put = [&](double v) {
    std::snprintf(buf, sizeof(buf), ",%.7g", v);
    out << buf;
  };
  for (size_t i = 0; i < plan.samples.size(); ++i) {
    const lag::GaitSample& s = plan.samples[i];
    std::snprintf(buf, sizeof(buf), "%.4f", s.t_s);
    out << buf << ','
        << (s.support == lag::SupportPhase::kDouble ? 'D'
            : s.support == lag::SupportPhase::kLeft ? 'L'
                                                    : 'R');
    put(s.zmp_ref_W.x());
    put(s.zmp_ref_W.y());
    for (int k = 0; k < 3; ++k) put(s.p_W_com[k]);
    put(s.a_W_com.x());
    put(s.a_W_com.y());
    for (const lag::FootState* foot : {&s.left, &s.right}) {
      for (int k = 0; k < 3; ++k) put(foot->pose.p_W[k]);
      for (int k = 0; k < 3; ++k) put(foot->pose.rpy[k]);
    }
    // q from the configs; q̇ and predicted τ from the checked joints (absent: too short a plan)
    for (long j = 0; j < plan.configs[i].q.size(); ++j) put(plan.configs[i].q[j]);
    const long n = static_cast<long>(robot.joints.size());
    const bool checked = i < plan.joints.size();
    for (long j = 0; j < n; ++j) put(checked ? plan.joints[i].qd[j] : std::nan(""));
    for (long j = 0; j < n; ++j)
      put(checked && plan.joints[i].tau.size() == n ? plan.joints[i].tau[j] : std::nan(""));
    for (int k = 0; k < 2; ++k) put(checked ? plan.zmp_dynamics[i][k] : std::nan(""));
    out << ',' << s.phase.step;
    for (const GaitValue& g : gait) put(g.value);
    out << '\n';
  }
  file.commit();
}

}  // namespace rh1
