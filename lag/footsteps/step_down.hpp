// Which footsteps step down a stair (facing forward or either way) or back: what shapes such
// a step (the ZMP point under the stance foot, a toe-first landing) needs one test of it, kept
// here.
#pragma once

#include "lag/footsteps/foot_pose.hpp"

namespace lag {

// While `stance` stands, the swing lands `landing`: true when that landing is a level lower
// (by more than kLevelChange_m) and ahead of the stance foot along its own x axis.
bool stepsDownAhead(const FootPose& stance, const FootPose& landing);
// The same landing a level lower, ahead or behind.
bool stepsDown(const FootPose& stance, const FootPose& landing);
// The landing more than 1 mm behind the stance foot along the stance foot's own x axis, at any
// height: a step backwards.
bool stepsBehind(const FootPose& stance, const FootPose& landing);

}  // namespace lag
