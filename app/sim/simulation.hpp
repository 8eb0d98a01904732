// Runs one scenario: builds the world, steps MuJoCo at a fixed 1 ms timestep with the
// controller closing the loop every step (1 kHz), applies the scenario's events, samples the
// judges and writes telemetry.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/control/controller.hpp"
#include "app/judge/judges.hpp"
#include "app/judge/metrics.hpp"
#include "app/scenario/robot_model.hpp"
#include "app/sim/lag_model_adapter.hpp"
#include "app/sim/mujoco_handles.hpp"
#include "app/scenario/scenario.hpp"

#include <mujoco/mujoco.h>

namespace rh1 {

struct VideoSettings {
  std::string path;
  int width = 640, height = 480, fps = 30;
  std::string camera = "follow";
  bool shadows = true;
};

struct RunResult {
  std::string controller;
  std::string estimator;
  Metrics metrics;
  std::vector<Failure> failures;
  bool passed = false;
  bool verdict_ok = false;  // passed == expected, and the expected reason is among failures
  std::string video_error;  // non-empty when a requested video could not be made
  long video_frames = 0;
  bool simulated = true;  // false when the plan's check failed the run before any physics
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

// Makes the controller for a run. `initial` is the state the robot starts in (placed in
// `home` on the terrain): the start pose a real robot's odometry would be initialised with.
// Controllers must not keep it: after construction they see only SensorState.
using ControllerFactory = std::function<std::unique_ptr<Controller>(
    const mjModel*, const RobotModel&, const Scenario&, const mjData* initial)>;

struct RunOptions {
  std::string telemetry_path;  // empty: no telemetry
  bool progress = false;       // a progress line on stderr
  // Replaces the scenario's own controller (tests inject faulty ones).
  ControllerFactory controller_factory;
  // Called after every physics step (e.g. to capture video frames); never changes physics.
  std::function<void(const StepView&)> on_step;
  // Renders the run to an MP4 when set. A failing video never stops the run: its error is
  // returned in RunResult::video_error with the verdict intact.
  std::optional<VideoSettings> video;
  // Simulate a walk whose plan breaks a limit (the plan's failure is still reported).
  bool force = false;
  // When set, each tick's time is added to it part by part (closed_loop_bench --parts).
  TickParts* tick_parts = nullptr;
};

// Throws InputError for a scenario that cannot be built (unknown push body, bad terrain,
// model errors), std::runtime_error for internal failures (e.g. unwritable telemetry).
RunResult runScenario(const Scenario& scenario, const RunOptions& options);

// Puts the robot in its `home` keyframe standing on whatever terrain is under its soles.
void placeRobot(const mjModel* m, mjData* d, const RobotModel& robot);

// A scenario's world built, the robot placed at its start, and the lag model of it: where
// `plan`, `tune` and the planning benchmark start from.
struct PlacedScenario {
  ModelPtr model;
  RobotModel robot;
  DataPtr data;  // the placed start state
  LagModel lag_model;
  const mjModel* m() const { return model.get(); }
};
// Throws InputError as buildWorld and readRobotModel do.
PlacedScenario placeScenario(const Scenario& scenario);

// True when the verdict matches the scenario's expectation (DESIGN.md).
bool verdictMatches(const Scenario& scenario, bool passed, const std::vector<Failure>& failures);

}  // namespace rh1
