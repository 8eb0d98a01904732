// Turns a scenario's <gait>, <walk> and <command> events into the LAG planner's inputs:
// gait parameters, the step list (with terrain following) and timed step changes.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/scenario/scenario.hpp"
#include "lag/planning/foothold.hpp"
#include "lag/planning/gait_planner.hpp"
#include "lag/footsteps/step_queue.hpp"

namespace rh1 {

// The planner's parameters; `home_com_height` [m] above the soles is the default Zc.
// `toe_offset` [m]: sole centre to toe tip, from the model.
lag::GaitParams gaitParams(const GaitSpec& gait, double home_com_height, double dt,
                           double toe_offset);

// The scenario's steps, repeats expanded, in lag's units and conventions: yaw, roll and pitch
// in radians; scenario pitch_deg is the surface's rise along the heading (positive uphill, the
// sign of a ramp's angle_deg), lag's pitch the right-hand angle (positive toe down), so
// pitch = -pitch_deg. With terrain="follow", each landing's lz, roll and pitch not given in the
// file come from the terrain under the landing sole (followTerrain).
struct PlannedStep {
  lag::StepParams params;
  bool lz_given = false, roll_given = false, pitch_given = false;
  int line = 0;  // in the scenario file
};
std::vector<PlannedStep> expandSteps(const WalkSpec& walk);

// Fills lz, roll and pitch of the steps from index `first` on from the terrain under each
// landing sole: a plane fitted to the heights over the sole, raised so the sole rests on the
// highest of them; lz is its height at the sole centre over the support sole. A landing whose
// terrain is more than 1 cm from planar (a stair edge under the sole) is refused with an
// InputError naming `file` and the step's line. Steps before `first` (already started) are
// kept and only used to lay out the feet; with first > 0 (a re-fit from where the feet are) the
// rise of step `first` is taken from the ground under its support sole.
void followTerrain(std::vector<PlannedStep>& steps, size_t first, const lag::FootPose& left0,
                   const lag::FootPose& right0, lag::Side first_swing,
                   const lag::GroundHeight& terrain, const lag::FootholdOptions& sole,
                   const std::string& file);

// A <command> as lag's StepCommand (radians, lag's pitch sign).
lag::StepCommand stepCommand(const CommandEvent& command);

// True for the step that ends a walk with the feet side by side: commands leave it alone,
// so that a walk changed on the way still ends standing square.
bool isClosingStep(const std::vector<PlannedStep>& steps, size_t index);

}  // namespace rh1
