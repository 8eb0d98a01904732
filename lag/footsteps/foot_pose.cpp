#include "lag/footsteps/foot_pose.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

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
  // The same few orientations come back many times a tick and tick after tick (a standing
  // foot's, the swing's on level ground), and each costs three angle-axis rotations: the last
  // few are kept, keyed by their exact bits so that the result is the same to the last bit.
  struct Recent {
    Eigen::Vector3d rpy;
    Eigen::Matrix3d R;
  };
  constexpr int kRecent = 4;
  thread_local std::array<Recent, kRecent> recent;
  thread_local int stored = 0, next = 0;
  for (int i = 0; i < stored; ++i)
    if (std::memcmp(recent[i].rpy.data(), rpy.data(), sizeof(double) * 3) == 0) return recent[i].R;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  recent[next] = {rpy, R};
  next = (next + 1) % kRecent;
  stored = std::min(stored + 1, kRecent);
  return R;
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
