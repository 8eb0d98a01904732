#include "lag/control/swing_leg_base.hpp"

#include <algorithm>
#include <cmath>

namespace lag {
namespace {

// The estimate's departure from the plan's pelvis in the walk's axes (world): its tilt as a
// rotation vector and its shift.
struct Departure {
  Eigen::Vector3d forward, sideways, tilt, shift;
};

Departure departure(const Eigen::Isometry3d& X_W_plan, const Eigen::Isometry3d& X_W_estimate,
                    double heading) {
  Departure d;
  d.forward = Eigen::Vector3d(std::cos(heading), std::sin(heading), 0.0);
  d.sideways = Eigen::Vector3d(-d.forward.y(), d.forward.x(), 0.0);
  const Eigen::AngleAxisd tilt(X_W_estimate.linear() * X_W_plan.linear().transpose());
  d.tilt = tilt.angle() * tilt.axis();
  d.shift = X_W_estimate.translation() - X_W_plan.translation();
  return d;
}

// `base` turned by `angle` about `axis` and moved by `distance` along `direction`
Eigen::Isometry3d moved(const Eigen::Isometry3d& base, double angle, const Eigen::Vector3d& axis,
                        double distance, const Eigen::Vector3d& direction) {
  Eigen::Isometry3d X = base;
  X.linear() = Eigen::AngleAxisd(angle, axis).toRotationMatrix() * base.linear();
  X.translation() += distance * direction;
  return X;
}

}  // namespace

Eigen::Isometry3d sagittalSwingBase(const Eigen::Isometry3d& X_W_plan,
                                    const Eigen::Isometry3d& X_W_estimate, double heading,
                                    double share) {
  const double w = std::clamp(share, 0.0, 1.0);
  if (w == 0.0) return X_W_plan;  // every tick of an unpushed walk
  const Departure d = departure(X_W_plan, X_W_estimate, heading);
  // the pitch is the tilt's component about the sideways axis, positive tipping forward
  return moved(X_W_plan, w * d.tilt.dot(d.sideways), d.sideways, w * d.shift.dot(d.forward),
               d.forward);
}

Eigen::Isometry3d lateralSwingBase(const Eigen::Isometry3d& X_W_base,
                                   const Eigen::Isometry3d& X_W_plan,
                                   const Eigen::Isometry3d& X_W_estimate, double heading,
                                   double share) {
  const double w = std::clamp(share, 0.0, 1.0);
  if (w == 0.0) return X_W_base;
  const Departure d = departure(X_W_plan, X_W_estimate, heading);
  // the roll is the tilt's component about the heading, positive the left side up
  return moved(X_W_base, w * d.tilt.dot(d.forward), d.forward, w * d.shift.dot(d.sideways),
               d.sideways);
}

}  // namespace lag
