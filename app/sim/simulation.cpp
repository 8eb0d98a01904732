#include "app/sim/simulation.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>

#include "app/core/errors.hpp"
#include "app/shaping/plan_check.hpp"
#include "app/judge/judges.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/sim/sensor_reader.hpp"
#include "app/control/stand_controller.hpp"
#include "app/world/terrain_probe.hpp"
#include "app/control/walk_controller.hpp"
#include "app/plan/walk_plan.hpp"
#include "app/world/world_builder.hpp"

namespace rh1 {
namespace {

struct ResolvedPush {
  const PushEvent* event;
  int body;
};

std::vector<ResolvedPush> resolvePushes(const mjModel* m, const Scenario& s) {
  std::vector<ResolvedPush> out;
  for (const auto& p : s.pushes) {
    const int body = mj_name2id(m, mjOBJ_BODY, p.body.c_str());
    if (body <= 0)
      throw InputError(fileLine(s.file, p.line),
                       "<push> attribute 'body': the model has no body '" + p.body + "'");
    out.push_back({&p, body});
  }
  return out;
}

// Sets xfrc_applied for the pushes active at time t (forces at the bodies' centres of mass).
void applyPushes(mjData* d, const std::vector<ResolvedPush>& pushes) {
  for (const auto& p : pushes) mju_zero(d->xfrc_applied + 6 * p.body, 6);
  for (const auto& p : pushes) {
    if (d->time >= p.event->at && d->time < p.event->at + p.event->duration)
      mju_addTo(d->xfrc_applied + 6 * p.body, p.event->force.data(), 3);
  }
}

}  // namespace

PlacedScenario placeAndCheckScenario(const Scenario& s) {
  PlacedScenario placed = placeScenario(s);
  resolvePushes(placed.m(), s);
  return placed;
}

namespace {

class Progress {
 public:
  Progress(bool enabled, const std::string& name, double duration)
      : enabled_(enabled), name_(name), duration_(duration) {}
  void update(double t) {
    if (!enabled_ || t < next_) return;
    next_ = t + 0.25;
    std::fprintf(stderr, "\r%s  %6.2f / %.2f s", name_.c_str(), t, duration_);
    std::fflush(stderr);
  }
  ~Progress() {
    if (enabled_) std::fprintf(stderr, "\r\033[K");
  }

 private:
  bool enabled_;
  std::string name_;
  double duration_, next_ = 0;
};

// The scenario's own controller: a walk walks the setup its plan was checked on.
std::unique_ptr<Controller> makeController(const Scenario& s, const mjModel* m,
                                           const RobotModel& robot,
                                           std::optional<WalkSetup>& walk_setup,
                                           std::optional<LagModel>& lag_model) {
  if (s.walk)
    return std::make_unique<WalkController>(m, robot, s, std::move(*walk_setup),
                                            std::move(*lag_model));
  return std::make_unique<StandController>(m, robot);
}

}  // namespace

bool verdictMatches(const Scenario& s, bool passed, const std::vector<Failure>& failures) {
  if (s.expect == Expect::kPass) return passed;
  if (passed) return false;
  if (!s.expect_reason) return true;
  return std::any_of(failures.begin(), failures.end(),
                     [&](const Failure& f) { return f.criterion == *s.expect_reason; });
}

namespace {

// A scenario's world built with the robot placed at its start: what one run works on. It
// stays where it was made: the observers keep pointers to its robot and scenario.
struct RunWorld {
  Scenario scenario;  // with the shaping the planner chooses (gait_shaper.hpp)
  ModelPtr model;
  const mjModel* m = nullptr;
  RobotModel robot;
  std::vector<ResolvedPush> pushes;
  DataPtr data;
  mjData* d = nullptr;
  Eigen::Vector2d start_xy = Eigen::Vector2d::Zero();
  double standing_height = 0;  // [m] of the base over the terrain, placed
};

void buildRunWorld(const Scenario& as_written, RunWorld& w) {
  w.scenario = as_written;
  w.model = buildWorld(w.scenario);
  w.m = w.model.get();
  w.robot = readRobotModel(w.m, w.scenario.robot_model);
  w.pushes = resolvePushes(w.m, w.scenario);
  w.data = makeData(w.m);
  w.d = w.data.get();
  placeRobot(w.m, w.d, w.robot);
  const double* base = w.d->xpos + 3 * w.robot.root_body;
  w.start_xy = Eigen::Vector2d(base[0], base[1]);
  w.standing_height = base[2] - TerrainProbe(w.m).height(w.d, base[0], base[1]);
}

// A walk is planned and checked whole before any physics: a plan that breaks a joint range,
// speed or nominal torque, puts a foot out of reach, or brings the swing foot onto the
// support foot, fails here. The setup it planned from is the one the controller walks.
struct CheckedWalk {
  std::vector<Failure> failures;
  TerrainMoves terrain_moves;
  std::optional<LagModel> lag_model;
  std::optional<WalkSetup> setup;
};
CheckedWalk checkWalk(RunWorld& w, const Scenario& as_written, bool force, bool nearest_fit,
                      bool progress) {
  CheckedWalk walk;
  if (!w.scenario.walk) return walk;
  walk.lag_model = buildLagModel(w.m, w.scenario.robot_model);
  PlanCheck check = checkPlan(w.scenario, as_written, w.m, w.robot, w.d, *walk.lag_model,
                              !force && nearest_fit, progress);
  walk.failures = check.failures;
  walk.terrain_moves = check.plan.terrain_moves;
  if (check.refused() && !force)
    walk.failures.front().detail +=
        nearest_fit ? "; nearest change that fits: " + check.nearest_fit
                    : std::string("; the nearest change that fits was not searched (rh1bench "
                                  "plan FILE searches it)");
  walk.setup = std::move(check.setup);
  return walk;
}

// The verdict of a walk the plan check refused: nothing simulated, the plan's failures.
RunResult refusedRun(const RunWorld& w, const std::vector<Failure>& plan_failures) {
  RunResult result;
  result.controller = "lag_walk";
  result.estimator = "none (not simulated)";
  Judges judges(w.m, w.robot, w.scenario.criteria, w.standing_height, w.start_xy);
  result.metrics = judges.finish(w.d, w.start_xy, 0.0);
  result.failures = plan_failures;
  result.passed = false;
  result.simulated = false;
  result.verdict_ok = verdictMatches(w.scenario, false, result.failures);
  return result;
}

// The closed loop until the scenario's end or the judges stop it, then the verdict (the
// plan's failures of a forced walk first).
RunResult simulate(RunWorld& w, Controller& controller_ref, const RunOptions& options,
                   const std::vector<Failure>& plan_failures) {
  const mjModel* m = w.m;
  mjData* d = w.d;
  const RobotModel& robot = w.robot;
  const Scenario& scenario = w.scenario;
  const std::vector<ResolvedPush>& pushes = w.pushes;
  const Eigen::Vector2d start_xy = w.start_xy;
  Controller* controller = &controller_ref;
  Judges judges(m, robot, scenario.criteria, w.standing_height, start_xy);
  SensorState sensors;
  Eigen::VectorXd tau(robot.joints.size());
  Progress progress(options.progress, scenario.name, scenario.duration);
  for (RunObserver* o : options.observers) o->beginPhysics();
  judges.keepHullEveryTick(std::any_of(options.observers.begin(), options.observers.end(),
                                       [](const RunObserver* o) { return o->drawsSupportHull(); }));

  // the per-part breakdown, when asked for (no clock is read otherwise)
  TickParts* parts = options.tick_parts;
  PartClock clock;
  clock.attach(parts);
  controller->timeParts(parts);
  auto charged = [parts] {
    double sum = 0;
    if (parts)
      for (double s : parts->seconds) sum += s;
    return sum;
  };

  const auto wall_start = std::chrono::steady_clock::now();
  const long steps = std::lround(scenario.duration / m->opt.timestep);
  clock.start();
  for (long k = 0; k < steps; ++k) {
    // positions, velocities and contacts of this state; then control; then accelerations
    // and integration. Force/torque sensors are acceleration-stage sensors, so the controller
    // sees those of the previous tick (a 1 ms delay, as on the real robot).
    mj_step1(m, d);
    clock.mark(kPartPhysics);
    readSensors(m, d, robot, sensors);
    const double before = charged();
    controller->compute(sensors, tau);
    if (parts) {
      // the controller charged its own parts: what it left unnamed goes to "other"
      const double inside = charged() - before;
      clock.mark(kPartOther);
      parts->seconds[kPartOther] -= inside;
    }
    for (size_t i = 0; i < robot.joints.size(); ++i) {
      const int a = robot.joints[i].actuator_id;
      d->ctrl[a] = std::clamp(tau[static_cast<long>(i)], m->actuator_ctrlrange[2 * a],
                              m->actuator_ctrlrange[2 * a + 1]);
    }
    applyPushes(d, pushes);
    clock.mark(kPartOther);
    mj_step2(m, d);
    clock.mark(kPartPhysics);

    judges.sample(m, d, controller->reference());
    clock.mark(kPartJudges);
    if (options.on_step || !options.observers.empty()) {
      const StepView view{m,       d, judges.last(), controller->reference(), judges.failures(),
                          start_xy};
      for (RunObserver* o : options.observers) o->step(view);
      clock.mark(kPartOutputs);
      if (options.on_step) options.on_step(view);
    }
    progress.update(d->time);
    if (parts) ++parts->ticks;
    if (judges.shouldStop(d->time)) break;
    clock.mark(kPartOther);
  }
  controller->timeParts(nullptr);
  // the outputs finish inside the timed span, as they ran inside it
  RunResult result;
  for (RunObserver* o : options.observers) o->close(result);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

  result.controller = controller->name();
  result.estimator = controller->estimator();
  result.metrics = judges.finish(d, controller->reference().planned_base_xy, wall);
  result.failures = judges.failures();
  result.failures.insert(result.failures.begin(), plan_failures.begin(), plan_failures.end());
  result.passed = result.failures.empty();
  result.verdict_ok = verdictMatches(scenario, result.passed, result.failures);
  return result;
}

}  // namespace

RunResult runScenario(const Scenario& as_written, const RunOptions& options) {
  RunWorld w;
  buildRunWorld(as_written, w);
  // the outputs open before the plan check: an unwritable path is bad input, not a late crash
  for (RunObserver* o : options.observers) o->open(w.m, w.robot, w.scenario);
  CheckedWalk walk =
      checkWalk(w, as_written, options.force, options.nearest_fit, options.progress);
  if (!walk.failures.empty() && !options.force) {
    RunResult result = refusedRun(w, walk.failures);
    result.terrain_moves = walk.terrain_moves;
    for (RunObserver* o : options.observers) o->close(result);
    return result;
  }
  const std::unique_ptr<Controller> controller =
      options.controller_factory ? options.controller_factory(w.m, w.robot, w.scenario, w.d)
                                 : makeController(w.scenario, w.m, w.robot, walk.setup,
                                                  walk.lag_model);
  RunResult result = simulate(w, *controller, options, walk.failures);
  result.terrain_moves = walk.terrain_moves;
  return result;
}

}  // namespace rh1
