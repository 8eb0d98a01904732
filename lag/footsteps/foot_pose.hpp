// Pose of a sole centre, and the small rotation helpers the planner needs.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lag/math/angles.hpp"

namespace lag {

// [m] two soles further apart in height than this stand on two levels (a stair between them):
// the swing then lifts before it moves (SwingTrajectory), the pelvis takes its stair lean
// (torsoLeanProfile)
inline constexpr double kLevelChange_m = 0.01;

enum class Side { kLeft, kRight };

inline Side opposite(Side side) {
  return side == Side::kLeft ? Side::kRight : Side::kLeft;
}

// Pose of a foot's sole centre in the world frame W.
//
// The orientation is kept as roll, pitch, yaw with R_W_foot = Rz(yaw)·Ry(pitch)·Rx(roll), the
// form the paper's step parameters (θx, θy, θz) use: yaw is the foot's heading, roll and pitch
// the tilt of the surface it stands on, measured in the heading frame. Yaw is never wrapped, so
// the heading accumulates (36 steps of +10° end at exactly 2π); compare yaws with wrapAngle().
struct FootPose {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // [m] sole centre, world frame
  Eigen::Vector3d rpy = Eigen::Vector3d::Zero();  // [rad] roll, pitch, yaw

  double yaw() const { return rpy.z(); }
  Eigen::Matrix3d R_W() const;
  Eigen::Isometry3d X_W() const;
};

// A foot's pose and its rates; the rates are zero while it stands.
struct FootState {
  FootPose pose;
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();       // [m/s] sole centre velocity, world
  Eigen::Vector3d rpy_rate = Eigen::Vector3d::Zero();  // [rad/s] d(roll, pitch, yaw)/dt
};

// R = Rz(rpy.z)·Ry(rpy.y)·Rx(rpy.x).
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy);

// Rotation about the world vertical by yaw_rad.
Eigen::Matrix3d rotationZ(double yaw_rad);

// Wraps an angle to (−π, π]; used where an angle difference must go the short way round.
double wrapAngle(double angle_rad);

}  // namespace lag
