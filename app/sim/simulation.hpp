// Runs one scenario: builds the world, steps MuJoCo at a fixed 1 ms timestep with the
// controller closing the loop every step (1 kHz), applies the scenario's events and samples
// the judges. Outputs (telemetry, video) watch the run as observers and never change it.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/core/controller.hpp"
#include "app/judge/judges.hpp"
#include "app/judge/metrics.hpp"
#include "app/plan/terrain_moves.hpp"
#include "app/world/robot_model.hpp"
#include "app/world/lag_model_adapter.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/world/placed_scenario.hpp"
#include "app/scenario/scenario.hpp"

#include <mujoco/mujoco.h>

namespace rh1 {

struct RunResult {
  std::string controller;
  std::string estimator;
  Metrics metrics;
  std::vector<Failure> failures;
  bool passed = false;
  bool verdict_ok = false;  // passed == expected, and the expected reason is among failures
  std::string video_error;  // non-empty when a requested video could not be made
  long video_frames = 0;    // both set by the video's observer
  bool simulated = true;  // false when the plan's check failed the run before any physics
  TerrainMoves terrain_moves;  // what terrain following did to the steps (the plan's)
};

// What one tick left behind, for observers such as the video recorder (read-only).
struct StepView {
  const mjModel* m;
  const mjData* d;
  const TickSample& sample;
  const ControlReference& reference;
  const std::vector<Failure>& failures;  // so far: a live verdict
  Eigen::Vector2d start_base_xy;
};

// Watches a run without changing it: the telemetry, the video, a benchmark's recorder.
class RunObserver {
 public:
  virtual ~RunObserver() = default;
  // The world is built and the robot placed, before the plan check. A throw here ends the run
  // before any physics (an unwritable telemetry path is bad input, not a late crash).
  virtual void open(const mjModel* /*m*/, const RobotModel& /*robot*/,
                    const Scenario& /*scenario*/) {}
  // The plan was accepted (or forced): physics starts. Not called when the plan refused it.
  virtual void beginPhysics() {}
  virtual void step(const StepView& view) = 0;
  // Always last, simulated or not; may add what it made to the result (the video's frames).
  virtual void close(RunResult& /*result*/) {}
  // True for an observer that reads StepView::sample.support_hull on every tick: the judges
  // then build it on ticks they do not judge the ZMP on as well.
  virtual bool drawsSupportHull() const { return false; }
};

// Makes the controller for a run. `initial` is the state the robot starts in (placed in
// `home` on the terrain): the start pose a real robot's odometry would be initialised with.
// Controllers must not keep it: after construction they see only SensorState.
using ControllerFactory = std::function<std::unique_ptr<Controller>(
    const mjModel*, const RobotModel&, const Scenario&, const mjData* initial)>;

struct RunOptions {
  bool progress = false;  // a progress line on stderr
  // Replaces the scenario's own controller (tests inject faulty ones).
  ControllerFactory controller_factory;
  // Called after every physics step; never changes physics.
  std::function<void(const StepView&)> on_step;
  // Outputs that watch the run (app/output: telemetry, video), in this order; not owned.
  std::vector<RunObserver*> observers;
  // Simulate a walk whose plan breaks a limit (the plan's failure is still reported).
  bool force = false;
  // For a refused plan, search the nearest change that fits (findNearestFit) and add it to
  // the failure's detail; off, the detail says where to find it.
  bool nearest_fit = true;
  // When set, each tick's time is added to it part by part (closed_loop_bench --parts).
  TickParts* tick_parts = nullptr;
};

// Throws InputError for a scenario that cannot be built (unknown push body, bad terrain,
// model errors), std::runtime_error for internal failures (e.g. unwritable telemetry).
RunResult runScenario(const Scenario& scenario, const RunOptions& options);

// Every check runScenario makes before its first tick but the plan's (see plan_check.hpp):
// the world compiles, the robot model and its lag model have what the bench needs, the robot
// stands placed, every <push> names a body of the model. Throws InputError as runScenario
// does, at the scenario's FILE:LINE (`validate`).
PlacedScenario placeAndCheckScenario(const Scenario& scenario);

// True when the verdict matches the scenario's expectation (DESIGN.md).
bool verdictMatches(const Scenario& scenario, bool passed, const std::vector<Failure>& failures);

}  // namespace rh1
