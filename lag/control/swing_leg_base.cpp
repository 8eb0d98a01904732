#include "lag/control/swing_leg_base.hpp"

#include <algorithm>
#include <cmath>

namespace lag {

Eigen::Isometry3d sagittalSwingBase(const Eigen::Isometry3d& X_W_plan,
                                    const Eigen::Isometry3d& X_W_estimate, double heading,
                                    double share) {
  const double w = std::clamp(share, 0.0, 1.0);
  if (w == 0.0) return X_W_plan;  // every tick of an unpushed walk
  const Eigen::Vector3d forward(std::cos(heading), std::sin(heading), 0.0);
  const Eigen::Vector3d sideways(-forward.y(), forward.x(), 0.0);
  // the estimate's tilt from the plan as a rotation vector (world frame): its component about
  // the sideways axis is the pitch, positive tipping forward
  const Eigen::AngleAxisd tilt(X_W_estimate.linear() * X_W_plan.linear().transpose());
  const double pitch = (tilt.angle() * tilt.axis()).dot(sideways);
  const double ahead = (X_W_estimate.translation() - X_W_plan.translation()).dot(forward);
  Eigen::Isometry3d X = X_W_plan;
  X.linear() = Eigen::AngleAxisd(w * pitch, sideways).toRotationMatrix() * X_W_plan.linear();
  X.translation() += w * ahead * forward;
  return X;
}

Eigen::Isometry3d lateralSwingBase(const Eigen::Isometry3d& X_W_base,
                                   const Eigen::Isometry3d& X_W_plan,
                                   const Eigen::Isometry3d& X_W_estimate, double heading,
                                   double share) {
  const double w = std::clamp(share, 0.0, 1.0);
  if (w == 0.0) return X_W_base;
  const Eigen::Vector3d forward(std::cos(heading), std::sin(heading), 0.0);
  const Eigen::Vector3d sideways(-forward.y(), forward.x(), 0.0);
  // the roll is the tilt's component about the heading, positive the left side up
  const Eigen::AngleAxisd tilt(X_W_estimate.linear() * X_W_plan.linear().transpose());
  const double roll = (tilt.angle() * tilt.axis()).dot(forward);
  const double aside = (X_W_estimate.translation() - X_W_plan.translation()).dot(sideways);
  Eigen::Isometry3d X = X_W_base;
  X.linear() = Eigen::AngleAxisd(w * roll, forward).toRotationMatrix() * X_W_base.linear();
  X.translation() += w * aside * sideways;
  return X;
}

}  // namespace lag
