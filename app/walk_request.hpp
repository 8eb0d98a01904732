// Turns a scenario's <gait>, <walk> and <command> events into the LAG planner's inputs:
// gait parameters, the step list (with terrain following) and timed step changes.
#pragma once

#include <functional>
#include <vector>

#include "app/scenario.hpp"
#include "lag/gait_planner.hpp"
#include "lag/step_queue.hpp"

namespace rh1 {

// Height [m] of the terrain under (x, y) in the world.
using TerrainHeight = std::function<double(double x, double y)>;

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

// Fills lz, roll and pitch of the steps from index `first` on from the terrain: lz is the rise
// of the terrain under the landing sole centre over the support sole, roll and pitch the
// surface's slope from heights 5 cm around the sole centre, in the heading frame. Steps before
// `first` (already started) are kept and only used to lay out the feet.
void followTerrain(std::vector<PlannedStep>& steps, size_t first, const lag::FootPose& left0,
                   const lag::FootPose& right0, lag::Side first_swing,
                   const TerrainHeight& terrain);

// A <command> as lag's StepCommand (radians, lag's pitch sign).
lag::StepCommand stepCommand(const CommandEvent& command);

// True for the step that ends a walk with the feet side by side: commands leave it alone,
// so that a walk changed on the way still ends standing square.
bool isClosingStep(const std::vector<PlannedStep>& steps, size_t index);

}  // namespace rh1
