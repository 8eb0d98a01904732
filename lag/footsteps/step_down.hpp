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
// The landing more than 1 mm behind the stance foot along the landing's own x axis, at any
// height: a step backwards (lx < 0: a step's lx is along the heading it lands with, so that a
// turn on the spot, lx = 0, is not taken for one; along the stance foot's axis its ly would
// put one foot of every turning pair behind).
bool stepsBehind(const FootPose& stance, const FootPose& landing);

}  // namespace lag
