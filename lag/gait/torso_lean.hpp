// The pelvis (and with it the torso, which turns only about the waist's yaw) leaning into a
// slope. A forward lean moves the upper body's mass ahead, so for the same COM the hips sit
// further back, the shanks stand more upright and the stance ankle needs less dorsiflexion
// on a ramp up: Rh-1's ankles stop at ±25°, and a 10° ramp's toe-up foot alone takes 10° of
// that (the home posture on it needs −25.5°).
#pragma once

#include <vector>

#include "lag/footsteps/foot_pose.hpp"
#include "lag/footsteps/footsteps.hpp"
#include "lag/gait/gait_schedule.hpp"
#include "lag/gait/support_profile.hpp"

namespace lag {

// The share of the ground's slope the pelvis pitches by: 1 tilts it with the ground (square
// to a ramp: forward going up, back going down), 0 keeps it upright, as the paper does;
// negative values lean against the slope.
struct TorsoLean {
  double up = 0.0;    // [rad/rad] on ground rising along the heading
  double down = 0.0;  // [rad/rad] on ground falling along the heading
  // [rad] forward pitch while the two feet stand level on different heights (a stair
  // between them): leading onto a tread 10 cm up, the hips must come over the lead foot
  // while the trailing ankle, flat on the tread below, stops at −25°; a forward lean keeps
  // the hips back for the same COM, as on a ramp
  double stairs = 0.0;

  // [rad] the pelvis pitch (positive: forward) on ground of this slope (positive: rising)
  double pitchFor(double slope_rad) const { return (slope_rad >= 0.0 ? up : down) * slope_rad; }
};

// [rad] the slope of a foot's ground along its heading: a foot pitched toe-up stands uphill
inline double slopeUnder(const FootPose& foot) {
  return -foot.rpy.y();
}

// [rad] feet pitched less than this stand on level ground (for TorsoLean::stairs)
inline constexpr double kLevelGround_rad = 0.5 * kPi / 180.0;

// The pelvis pitch over the walk. Level i (SupportProfile: changing over one step around the
// double support of step i) is the larger of the leans the two feet down after step i
// call for, feet[i] and feet[i + 1]: the lean is there as soon as the leading foot stands on
// the slope, and stays until the trailing one has left it (at the top of a ramp the trailing
// foot, toe-up on the slope behind, needs it most). Where neither foot stands on a slope
// but they stand more than kLevelChange_m apart in height, the level is TorsoLean::stairs.
// From upright (0) at the start.
// feet: numSteps + 2 footsteps, as planFootsteps gives them; throws std::invalid_argument
// otherwise.
SupportProfile torsoLeanProfile(const std::vector<Footstep>& feet, const GaitSchedule& schedule,
                                const TorsoLean& lean);

}  // namespace lag
