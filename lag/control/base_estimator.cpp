#include "lag/control/base_estimator.hpp"

#include <algorithm>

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
                                          SupportPhase support, double right_share) {
  // one pass of kinematics with the base at the origin: every pose in the base frame B
  // (into the estimate's own configuration: no allocation once sized)
  Configuration& c = estimate_.config;
  c.q = q;
  c.X_WB = Eigen::Isometry3d::Identity();
  forwardKinematics(tree_, c, kin_, /*with_screws=*/false);

  // orientation: the IMU's, less the IMU body's rotation relative to the base
  const Eigen::Matrix3d R_B_imu = kin_.X_WL[static_cast<size_t>(imu_body_)].rotation();
  const Eigen::Matrix3d R_WB = R_W_imu * R_B_imu.transpose();

  // position: the supporting soles where the plan put them, each weighted by its share of the
  // load, so the anchor moves over continuously as the weight does (an equal average jumps
  // when the trailing foot lifts, by as much as the two anchors disagree)
  double weight[2] = {support == SupportPhase::kRight ? 0.0 : 1.0,
                      support == SupportPhase::kLeft ? 0.0 : 1.0};
  if (support == SupportPhase::kDouble) {
    const double s = right_share >= 0 ? std::min(right_share, 1.0) : 0.5;
    weight[0] = 1.0 - s;
    weight[1] = s;
  }
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  const FootPose* planned[2] = {&left, &right};
  for (int f = 0; f < 2; ++f) {
    if (weight[f] == 0) continue;
    const Eigen::Vector3d p_B_sole = framePose(kin_, tree_.site(sites_[f]).frame).translation();
    p_WB += weight[f] * (planned[f]->p_W - R_WB * p_B_sole);
  }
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
