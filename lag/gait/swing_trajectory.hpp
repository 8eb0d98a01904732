// Swing foot motion over one single-support phase (paper §II-B, eqs. 3-13).
#pragma once

#include <array>

#include "lag/footsteps/foot_pose.hpp"
#include "lag/math/quintic.hpp"

namespace lag {

// The swing foot goes from `start` (where it lifts) to `goal` (where it lands) in duration_s,
// the single-support time T. Each of x, y, z, roll, pitch, yaw is a TwoZoneQuintic that leaves
// and lands with zero velocity and acceleration. The state at T/2:
//   x, y, roll, pitch, yaw: halfway, at velocity 15/8·(goal − start)/T and zero acceleration,
//     which is the mid state of the single minimum-jerk quintic over T: the two zones then join
//     into one smooth bell-shaped velocity profile instead of stopping or surging at T/2;
//   z: the apex, swing_height above the higher of start and goal, with zero vertical velocity
//     and acceleration, so the foot clears a stair edge before it moves down.
// Yaw goes the short way round: the difference is wrapped to (−π, π].
//
// Between levels (goal and start more than kLevelChange_m apart in height: a stair) the
// foot can move vertically alone for vertical_fraction of T: up first before it moves over
// on a step up, so its toe rises past the nosing ahead before it reaches the riser (moving
// all the way, the toe of a foot lifting 2.5 cm from a 6 cm riser met it 8 mm inside it),
// and over first, then down, on a step down, the time reverse of that. The other five axes
// then run the same quintics over the remaining (1 − vertical_fraction)·T.
class SwingTrajectory {
 public:
  // vertical_fraction in [0, 0.5); throws std::invalid_argument otherwise
  SwingTrajectory(const FootPose& start, const FootPose& goal, double duration_s,
                  double swing_height_m, double vertical_fraction = 0.0);

  double duration() const { return duration_s_; }
  // [s] when, within the swing, the foot moves other than vertically
  double moveBegin() const { return move_begin_s_; }
  double moveEnd() const { return move_begin_s_ + axes_[0].duration(); }
  double apexHeight() const { return apex_z_m_; }  // [m] world z of the sole centre at T/2

  // t_s local to the single support, clamped to [0, T]
  FootState evaluate(double t_s) const;

  // axis 0..5 = x, y, z, roll, pitch, yaw; all but z run from moveBegin() to moveEnd()
  const TwoZoneQuintic& axis(int i) const { return axes_[i]; }

 private:
  double duration_s_;
  double move_begin_s_;
  double move_duration_s_;  // of the axes other than z
  double apex_z_m_;
  std::array<TwoZoneQuintic, 6> axes_;
};

}  // namespace lag
