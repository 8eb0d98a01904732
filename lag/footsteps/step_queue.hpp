// The walk's step list, with the steps not yet started open to real-time change.
#pragma once

#include <optional>
#include <vector>

#include "lag/footsteps/footsteps.hpp"

namespace lag {

// A real-time command: every field it sets replaces that field of every step not yet started;
// fields it leaves empty keep their values (DESIGN.md, `command` events).
struct StepCommand {
  std::optional<double> lx;     // [m]
  std::optional<double> ly;     // [m]
  std::optional<double> lz;     // [m]
  std::optional<double> roll;   // [rad]
  std::optional<double> pitch;  // [rad]
  std::optional<double> yaw;    // [rad]
};

// step with the fields command names replaced
StepParams applyCommand(const StepParams& step, const StepCommand& command);

// Owns the step list and the footsteps it leads to. A step starts when its swing foot lifts;
// from then on it is fixed, so its landing, and every landing before it, never moves.
class StepQueue {
 public:
  StepQueue(const FootPose& left0, const FootPose& right0, Side first_swing,
            std::vector<StepParams> steps);

  int numSteps() const { return static_cast<int>(steps_.size()); }
  int numStarted() const { return num_started_; }
  const std::vector<StepParams>& steps() const { return steps_; }

  // feet as planFootsteps() lays them out: feet[n + 1] is the landing of step n
  const std::vector<Footstep>& footsteps() const { return feet_; }

  // records that steps 1..count have started (never goes back)
  void markStarted(int count);

  // applies command to every step not yet started
  void apply(const StepCommand& command);

  // replaces the steps not yet started by steps (which may be more or fewer)
  void replaceFuture(std::vector<StepParams> steps);
  // moves the landing of `step` (started or not) by `shift` (world), and every later landing
  // with it (they are placed from it)
  void shiftLanding(int step, const Eigen::Vector3d& shift);

 private:
  void replan();

  FootPose left0_;
  FootPose right0_;
  Side first_swing_;
  std::vector<StepParams> steps_;
  int num_started_ = 0;
  std::vector<Eigen::Vector3d> landing_shifts_;  // per step, from shiftLanding()
  std::vector<Footstep> feet_;
};

}  // namespace lag
