// The scenario's online step changes (<command>) and the re-fits of the steps to the ground
// where the feet really landed, applied to a running planner.
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "app/scenario/scenario.hpp"
#include "app/walk/walk_setup.hpp"
#include "lag/whole_body/two_stage_planner.hpp"

namespace rh1 {

// Applies the scenario's <command> events to the planner when their time comes: each replaces
// the named parameters of every step not yet started (but the closing step), after which the
// terrain under the moved landings is followed again.
//
// With terrain following, each landing also re-fits the steps not yet started to the ground
// where the feet really are: the feet drift from the plan (a few millimetres a step on a
// slope, where a swing foot touches down early), and a landing fitted to the planned spot
// would meet a ramp's edge or a stair nosing elsewhere.
class StepChanges {
 public:
  StepChanges(const WalkSetup& setup, const Scenario& scenario);
  void applyDue(double t, lag::TwoStagePlanner& planner);
  // a foot has landed; `drift`: where the stance foot really is less where the plan has it
  void landed(const Eigen::Vector2d& drift, lag::TwoStagePlanner& planner);
  // Terrain following: the flying foot of started step `step` (1-based) is to land `change`
  // (world, horizontal) from where the plan has it, to catch a push. The landing moves by the
  // largest of change, 3/4, 1/2 and 1/4 of it whose spot the sole rests on as on the planned
  // one: the same face (slopes within 0.3 deg), even, its ZMP point the edge clearance inside
  // and its toe clear of a riser when the walk asks for those. It rises or falls with the
  // ground there, the steps later re-fits lay out from keep it, and the steps not yet started
  // are fitted again from it. Returns the horizontal move made (nothing: none fits).
  std::optional<Eigen::Vector2d> moveLanding(int step, const Eigen::Vector2d& change,
                                             lag::TwoStagePlanner& planner);
  int refits() const { return refits_; }  // re-fits that changed the plan
  // the walk's steps as changed so far; a step a command changed carries the command's line
  const std::vector<PlannedStep>& steps() const { return setup_.steps; }

 private:
  void refit(lag::TwoStagePlanner& planner);

  WalkSetup setup_;
  Eigen::Vector2d drift_ = Eigen::Vector2d::Zero();
  int refits_ = 0;
  std::vector<CommandEvent> commands_;
  size_t next_ = 0;
};

}  // namespace rh1
