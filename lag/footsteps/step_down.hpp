// Which footsteps step down a stair facing forward: what shapes such a step (the ZMP point
// under the stance foot) needs one test of it, kept here.
#pragma once

#include "lag/footsteps/foot_pose.hpp"

namespace lag {

// While `stance` stands, the swing lands `landing`: true when that landing is a level lower
// (by more than kLevelChange_m) and ahead of the stance foot along its own x axis.
bool stepsDownAhead(const FootPose& stance, const FootPose& landing);

}  // namespace lag
