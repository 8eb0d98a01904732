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
  const Eigen::Vector3d com_B = centerOfMass(tree_, kin_);
  Eigen::Vector3d com_via[2];  // the COM as each sole's anchor puts it
  for (int f = 0; f < 2; ++f) {
    const Eigen::Vector3d p_B_sole = framePose(kin_, tree_.site(sites_[f]).frame).translation();
    const Eigen::Vector3d p_WB_f = planned[f]->p_W - R_WB * p_B_sole;
    com_via[f] = R_WB * com_B + p_WB_f;
    p_WB += weight[f] * p_WB_f;
  }
  c.X_WB.linear() = R_WB;
  c.X_WB.translation() = p_WB;
  const Eigen::Vector3d com = R_WB * com_B + p_WB;

  // The velocity: each supporting sole's own COM motion, weighted as above. The difference of
  // the blended position would add the two anchors' disagreement times the rate the weight
  // moves over: a foot that touched down early, short of a landing the stepping then moved
  // 2 cm on, made 0.2 m/s of sideways COM velocity that was not there through the 0.1 s double
  // support (the 10 N·s push to the left; docs/control-tick.md §8).
  if (started_) {
    Eigen::Vector3d raw = Eigen::Vector3d::Zero();
    for (int f = 0; f < 2; ++f)
      if (weight[f] != 0) raw += weight[f] * (com_via[f] - com_via_[f]) / dt_;
    estimate_.v_W_com += alpha_ * (raw - estimate_.v_W_com);
  }
  com_via_[0] = com_via[0];
  com_via_[1] = com_via[1];
  started_ = true;
  estimate_.p_W_com = com;
  return estimate_;
}

}  // namespace lag
