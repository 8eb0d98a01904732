#include "lag/gait/swing_trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lag {
namespace {

// an axis that moves from a to b along the two halves of one minimum-jerk quintic
TwoZoneQuintic glide(double duration_s, double a, double b) {
  const QuinticState start{a, 0.0, 0.0};
  const QuinticState mid{0.5 * (a + b), 15.0 / 8.0 * (b - a) / duration_s, 0.0};
  const QuinticState end{b, 0.0, 0.0};
  return TwoZoneQuintic(duration_s, start, mid, end);
}

// the vertical axis: up to the apex, down to the goal
TwoZoneQuintic lift(double duration_s, double z_start, double z_apex, double z_goal) {
  return TwoZoneQuintic(duration_s, {z_start, 0.0, 0.0}, {z_apex, 0.0, 0.0}, {z_goal, 0.0, 0.0});
}

// [s] the part of a swing between levels that the foot spends moving only vertically
double verticalTime(const FootPose& start, const FootPose& goal, double duration_s,
                    double vertical_fraction) {
  if (!(vertical_fraction >= 0.0 && vertical_fraction < 0.5))
    throw std::invalid_argument("SwingTrajectory: vertical fraction outside [0, 0.5)");
  const double rise = goal.p_W.z() - start.p_W.z();
  return std::abs(rise) > kLevelChange_m ? vertical_fraction * duration_s : 0.0;
}

// [s] the part of the swing in which the foot moves other than vertically
double moveTime(const FootPose& start, const FootPose& goal, double duration_s,
                double vertical_fraction) {
  return duration_s - verticalTime(start, goal, duration_s, vertical_fraction);
}

}  // namespace

SwingTrajectory::SwingTrajectory(const FootPose& start, const FootPose& goal, double duration_s,
                                 double swing_height_m, double vertical_fraction)
    : duration_s_(duration_s),
      move_begin_s_(goal.p_W.z() > start.p_W.z()
                        ? verticalTime(start, goal, duration_s, vertical_fraction)
                        : 0.0),
      move_duration_s_(moveTime(start, goal, duration_s, vertical_fraction)),
      apex_z_m_(std::max(start.p_W.z(), goal.p_W.z()) + swing_height_m),
      axes_{
          glide(move_duration_s_, start.p_W.x(), goal.p_W.x()),
          glide(move_duration_s_, start.p_W.y(), goal.p_W.y()),
          lift(duration_s, start.p_W.z(), apex_z_m_, goal.p_W.z()),
          glide(move_duration_s_, start.rpy.x(), goal.rpy.x()),
          glide(move_duration_s_, start.rpy.y(), goal.rpy.y()),
          glide(move_duration_s_, start.yaw(), start.yaw() + wrapAngle(goal.yaw() - start.yaw()))} {
  if (swing_height_m < 0.0) throw std::invalid_argument("SwingTrajectory: swing height < 0");
}

FootState SwingTrajectory::evaluate(double t_s) const {
  FootState state;
  // the moving axes' own time: at rest (zero velocity) outside their window
  const double t_move = t_s - move_begin_s_;
  for (int i = 0; i < 3; ++i) {
    const QuinticState s = axes_[i].evaluate(i == 2 ? t_s : t_move);
    state.pose.p_W[i] = s.pos;
    state.v_W[i] = s.vel;
  }
  for (int i = 0; i < 3; ++i) {
    const QuinticState s = axes_[3 + i].evaluate(t_move);
    state.pose.rpy[i] = s.pos;
    state.rpy_rate[i] = s.vel;
  }
  return state;
}

}  // namespace lag
