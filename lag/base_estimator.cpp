#include "lag/base_estimator.hpp"

#include <cmath>

namespace lag {

BaseEstimator::BaseEstimator(const KinematicTree& tree, int imu_body, int left_sole_site,
                             int right_sole_site, double dt_s, double velocity_cutoff_hz)
    : tree_(tree),
      imu_body_(imu_body),
      sites_{left_sole_site, right_sole_site},
      dt_(dt_s),
      alpha_(1.0 - std::exp(-2.0 * kPi * velocity_cutoff_hz * dt_s)) {}

const BaseEstimate& BaseEstimator::update(const Eigen::VectorXd& q, const Eigen::Matrix3d& R_W_imu,
                                          const FootPose& left, const FootPose& right,
                                          SupportPhase support) {
  // one pass of kinematics with the base at the origin: every pose in the base frame B
  // (into the estimate's own configuration: no allocation once sized)
  Configuration& c = estimate_.config;
  c.q = q;
  c.X_WB = Eigen::Isometry3d::Identity();
  forwardKinematics(tree_, c, kin_, /*with_screws=*/false);

  // orientation: the IMU's, less the IMU body's rotation relative to the base
  const Eigen::Matrix3d R_B_imu = kin_.X_WL[static_cast<size_t>(imu_body_)].rotation();
  const Eigen::Matrix3d R_WB = R_W_imu * R_B_imu.transpose();

  // position: the supporting soles where the plan put them
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  int anchors = 0;
  const FootPose* planned[2] = {&left, &right};
  for (int s = 0; s < 2; ++s) {
    const bool on_ground = support == SupportPhase::kDouble ||
                           (s == 0 && support == SupportPhase::kLeft) ||
                           (s == 1 && support == SupportPhase::kRight);
    if (!on_ground) continue;
    const Eigen::Vector3d p_B_sole = framePose(kin_, tree_.site(sites_[s]).frame).translation();
    p_WB += planned[s]->p_W - R_WB * p_B_sole;
    ++anchors;
  }
  p_WB /= anchors;
  c.X_WB.linear() = R_WB;
  c.X_WB.translation() = p_WB;
  const Eigen::Vector3d com = R_WB * centerOfMass(tree_, kin_) + p_WB;

  if (started_) {
    const Eigen::Vector3d raw = (com - estimate_.p_W_com) / dt_;
    estimate_.v_W_com += alpha_ * (raw - estimate_.v_W_com);
  }
  started_ = true;
  estimate_.p_W_com = com;
  return estimate_;
}

}  // namespace lag
