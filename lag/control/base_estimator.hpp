// Estimates the floating base and the centre of mass from what a real robot measures: the
// joint encoders, the torso IMU's orientation, and which feet support it. The base
// orientation comes from the IMU (through the waist joint); its position from leg
// kinematics, anchored where the plan put the supporting soles (in double support, the mean
// of both anchors, weighted by the plan's load share). The COM velocity is a low-passed
// derivative of the COM as each supporting sole's kinematics move it, so that the anchor's
// handover between soles the plan has a little apart is not taken for motion.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lag/footsteps/foot_pose.hpp"
#include "lag/planning/gait_planner.hpp"
#include "lag/model/kinematic_tree.hpp"

namespace lag {

struct BaseEstimate {
  Configuration config;
  Eigen::Vector3d p_W_com = Eigen::Vector3d::Zero();  // [m]
  Eigen::Vector3d v_W_com = Eigen::Vector3d::Zero();  // [m/s]
};

class BaseEstimator {
 public:
  // `imu_body`: the tree body carrying the IMU (its frame = the IMU's; the joints between it and
  // the base, such as the waist, are taken from q). `velocity_cutoff_hz`: corner of the COM
  // velocity's first-order low-pass.
  BaseEstimator(const KinematicTree& tree, int imu_body, int left_sole_site, int right_sole_site,
                double dt_s, double velocity_cutoff_hz = 30.0);

  // One tick. `R_W_imu`: the IMU's orientation; `left`, `right`: the planned sole poses;
  // `support`: which of them are on the ground; in double support `right_share` (the plan's
  // GaitSample::right_share) weights them, negative: equally.
  const BaseEstimate& update(const Eigen::VectorXd& q, const Eigen::Matrix3d& R_W_imu,
                             const FootPose& left, const FootPose& right, SupportPhase support,
                             double right_share = -1.0);
  const BaseEstimate& estimate() const { return estimate_; }

 private:
  const KinematicTree& tree_;
  int imu_body_, sites_[2];
  double dt_, alpha_;
  TreeKinematics kin_;
  BaseEstimate estimate_;
  Eigen::Vector3d com_via_[2];  // last tick's COM as each sole's anchor put it
  bool started_ = false;
};

}  // namespace lag
