#include "lag/footsteps/foot_pose.hpp"

#include <cmath>

namespace lag {

Eigen::Matrix3d FootPose::R_W() const {
  return rotationFromRpy(rpy);
}

Eigen::Isometry3d FootPose::X_W() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R_W();
  X.translation() = p_W;
  return X;
}

Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Matrix3d rotationZ(double yaw_rad) {
  return Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

double wrapAngle(double angle_rad) {
  // remainder() lands in [−π, π]; move the −π end over so the range is half-open
  double wrapped = std::remainder(angle_rad, 2.0 * kPi);
  if (wrapped <= -kPi) wrapped += 2.0 * kPi;
  return wrapped;
}

}  // namespace lag
