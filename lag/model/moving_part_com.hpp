// The centre of mass of a tree whose base pose and a few joints (the moving part) change while
// the other joints hold still, evaluated many times: the whole-body reference iterates on the
// pelvis and the legs alone, with the torso, waist and arms fixed within one solve.
//
// The bodies no moving joint carries keep one mass-weighted position in the base frame,
// summed once per posture (setPosture); each at() then poses only the bodies below the moving
// joints, from the base frame. It equals centerOfMass() after forwardKinematics() up to
// rounding (tests check 1e-12 m), at a fraction of the cost.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lag/model/kinematic_tree.hpp"

namespace lag {

class MovingPartCom {
 public:
  // Keeps a reference to `tree`: it must outlive this. Throws std::invalid_argument on a
  // joint index out of range.
  MovingPartCom(const KinematicTree& tree, const std::vector<int>& moving_joints);

  // The still bodies' share at the angles of q (n); q's moving angles are not read.
  void setPosture(const Eigen::VectorXd& q);

  // [m] the whole tree's COM in the world, the base at X_WB, the moving joints at q's angles
  // and the others as at the last setPosture(). X_WB is ignored when the base is fixed.
  Eigen::Vector3d at(const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q);
  // The same with the moving joints given by their angles' cosines and sines, cos_sin[joint]
  // (tree joint order, size n; only the moving joints' entries are read).
  Eigen::Vector3d at(const Eigen::Isometry3d& X_WB, const std::vector<Eigen::Vector2d>& cos_sin);

 private:
  // the COM with each moving body's pose in its parent from pose_in_parent(body)
  template <class PoseInParent>
  Eigen::Vector3d comWith(const Eigen::Isometry3d& X_WB, const PoseInParent& pose_in_parent);

  const KinematicTree& tree_;
  std::vector<int> moving_bodies_, still_bodies_;  // parents before children
  std::vector<Eigen::Isometry3d> X_BL_;            // per body: its pose in the base frame
  // per still body: its pose in its parent and the angle it was computed at (NaN: not yet);
  // from one posture to the next only the shoulders' swing changes
  std::vector<Eigen::Isometry3d> X_PL_;
  std::vector<double> q_last_;
  Eigen::Vector3d still_moment_B_ = Eigen::Vector3d::Zero();  // [kg·m] Σ m·p_B, still bodies
  bool have_posture_ = false;
};

}  // namespace lag
