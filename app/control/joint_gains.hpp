// PD gains of the joint servo loops, per joint, in rh1JointNames() order.
#pragma once

#include <Eigen/Core>

#include "app/world/robot_model.hpp"

namespace rh1 {

struct PdGains {
  Eigen::VectorXd kp;  // [N m/rad]
  Eigen::VectorXd kd;  // [N m s/rad]
};

// Stiff legs (they carry 50 kg and track the gait), soft arms. With the legs' armature
// of 0.3 kg m^2 plus link inertia, kp = 1500 gives a closed-loop bandwidth near 10 Hz, far
// below the 1 kHz control rate; kd gives about critical damping.
PdGains defaultGains(const RobotModel& robot);

}  // namespace rh1
