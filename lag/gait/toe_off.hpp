// Toe-off of the swing foot: the heel leaves the ground first and the foot turns about its
// toe, then levels out before landing flat.
//
// Why: Rh-1's ankles pitch only ±25° (Table I). A swing foot kept flat, as the paper's
// interpolators keep it, needs the ankle to bend as much as the shank leans; lifting a foot
// that is still behind the hip asks for 28–30° at 1–2 cm of lift and 0.2 m steps. Turning
// the foot toe-down by θ relieves the ankle by θ. The toe follows the flat trajectory's toe
// point, so clearance is never less than the flat foot's.
#pragma once

#include "lag/footsteps/foot_pose.hpp"

namespace lag {

struct ToeOff {
  double max_pitch_rad = 0.0;  // [rad] peak toe-down pitch; 0: the paper's flat swing foot
  double toe_offset_m = 0.11;  // [m] sole centre to toe tip, along the foot's x axis
  double peak_fraction = 0.4;  // of the swing time, where the pitch peaks
  double end_fraction = 0.85;  // of the swing time, where the foot is flat again
  // [s] the heel starts to rise this long before lift-off, while the foot still stands (in
  // the double support before its swing): the trailing knee then bends before the foot
  // leaves the ground instead of reversing from straightening to fast bending at lift-off
  double lead_s = 0.0;
  // The whole profile in reverse time, for walking backwards down stairs (the time reverse
  // of climbing them forwards): the swing foot turns toe-down late, lands on its toe and
  // lowers its heel in the first lead_s of the double support; it lifts flat.
  bool reversed = false;
  // With reversed: the foot also lifts as the forward profile has it, its heel rising over
  // the last lead_s before lift-off, so that the swing is turned toe-down at both ends and the
  // foot lands on its toe all the same. For stepping down stairs facing forward: the trailing
  // foot on the higher tread rolls onto its toe while the body lowers over the lead foot
  // below, which a flat trailing foot cannot follow within the ankle's 25°. The heel rises
  // only while both feet stand (the double support's last lead_s), never in single support,
  // where a heel off the ground would leave the ZMP only the toe's line.
  bool stance_heel_rise = false;
  // With reversed: only the steps that land a level lower (lag::stepsDown) are reversed, the
  // others lift and land as the forward profile has it. For a walk that climbs and descends
  // (onto a board and off it): a toe-first landing up a step would meet the riser with its
  // toe, a heel-first one down a step asks the lead leg to reach the ankle's height further
  // down (onto a 2 cm board and off it, the trailing ankle in the double support after the step
  // down went 2.7 deg past its range).
  bool reversed_only_down = false;
  // With reversed: only the steps that land behind their stance foot (lag::stepsBehind) are
  // reversed (with reversed_only_down too: those and the steps down), the others lift and
  // land as the forward profile has it. Walking backwards, each foot lands behind the hip,
  // where a flat landing bends its ankle by the shank's lean: the forward gait's toe-off, in
  // reverse time, lands it on its toe instead. Backwards down a 5 deg ramp the landing
  // ankle went 3.9 deg past its range with the forward profile; on the flat the closed loop's
  // ZMP margin widened (0.7 km/h backwards: 18 -> 49 mm). Chosen per step, so that steps
  // commanded backwards during a walk forwards are landed so as they arrive. A step back whose
  // foot lifts from behind the stance foot (the first after steps forwards) lifts as with
  // stance_heel_rise, its heel rising first.
  bool reversed_only_backward = false;
};

// The swing foot's state at t_s of a swing of T_s, turned about its toe. t_s in [−lead_s, 0)
// is the heel rise before lift-off (`flat` is then the standing foot); reversed, t_s in
// (T_s, T_s + lead_s] is the heel coming down after the landing. Reversed with
// stance_heel_rise, the pitch share is 1 − (1 − lift)(1 − landing) of the two profiles'.
FootState applyToeOff(const FootState& flat, double t_s, double T_s, const ToeOff& toe_off);

}  // namespace lag
