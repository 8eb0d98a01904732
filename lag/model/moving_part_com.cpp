#include "lag/model/moving_part_com.hpp"

#include <limits>
#include <stdexcept>
#include <string>

namespace lag {
namespace {

Eigen::Isometry3d poseInParent(const Body& b, const Eigen::VectorXd& q) {
  return b.joint >= 0 ? b.X_PL_of_q(q[b.joint]) : b.M_PL;
}

}  // namespace

MovingPartCom::MovingPartCom(const KinematicTree& tree, const std::vector<int>& moving_joints)
    : tree_(tree) {
  const size_t nb = static_cast<size_t>(tree.numBodies());
  std::vector<char> moves_joint(static_cast<size_t>(tree.numJoints()), 0);
  for (const int j : moving_joints) {
    if (j < 0 || j >= tree.numJoints())
      throw std::invalid_argument("MovingPartCom: no joint " + std::to_string(j));
    moves_joint[static_cast<size_t>(j)] = 1;
  }
  // a body moves when a moving joint lies between it and the base
  std::vector<char> moves(nb, 0);
  X_BL_.assign(nb, Eigen::Isometry3d::Identity());
  X_PL_.resize(nb);
  q_last_.assign(nb, std::numeric_limits<double>::quiet_NaN());
  for (size_t i = 0; i < nb; ++i) {
    const Body& b = tree.body(static_cast<int>(i));
    if (i > 0)
      moves[i] = moves[static_cast<size_t>(b.parent)] ||
                 (b.joint >= 0 && moves_joint[static_cast<size_t>(b.joint)]);
    (moves[i] ? moving_bodies_ : still_bodies_).push_back(static_cast<int>(i));
  }
}

void MovingPartCom::setPosture(const Eigen::VectorXd& q) {
  if (q.size() != tree_.numJoints())
    throw std::invalid_argument("MovingPartCom::setPosture: q needs one angle per tree joint");
  // still bodies have still ancestors only: their poses in the base frame are fixed
  still_moment_B_.setZero();
  for (const int i : still_bodies_) {
    const Body& b = tree_.body(i);
    const size_t k = static_cast<size_t>(i);
    if (i > 0) {
      const double q_b = b.joint >= 0 ? q[b.joint] : 0.0;
      if (!(q_last_[k] == q_b)) {
        X_PL_[k] = poseInParent(b, q);
        q_last_[k] = q_b;
      }
      X_BL_[k] = compose(X_BL_[static_cast<size_t>(b.parent)], X_PL_[k]);
    }
    still_moment_B_ += b.inertia.mass * transformPoint(X_BL_[k], b.inertia.p_LC);
  }
  have_posture_ = true;
}

template <class PoseInParent>
Eigen::Vector3d MovingPartCom::comWith(const Eigen::Isometry3d& X_WB,
                                       const PoseInParent& pose_in_parent) {
  if (!have_posture_) throw std::logic_error("MovingPartCom::at: call setPosture first");
  Eigen::Vector3d moment_B = still_moment_B_;
  for (const int i : moving_bodies_) {
    const Body& b = tree_.body(i);
    const size_t k = static_cast<size_t>(i);
    X_BL_[k] = compose(X_BL_[static_cast<size_t>(b.parent)], pose_in_parent(b));
    moment_B += b.inertia.mass * transformPoint(X_BL_[k], b.inertia.p_LC);
  }
  const Eigen::Isometry3d& X = tree_.floating() ? X_WB : tree_.fixedBasePose();  // as FK does
  return transformPoint(X, moment_B / tree_.totalMass());
}

Eigen::Vector3d MovingPartCom::at(const Eigen::Isometry3d& X_WB, const Eigen::VectorXd& q) {
  if (q.size() != tree_.numJoints())
    throw std::invalid_argument("MovingPartCom::at: q needs one angle per tree joint");
  return comWith(X_WB, [&](const Body& b) { return poseInParent(b, q); });
}

Eigen::Vector3d MovingPartCom::at(const Eigen::Isometry3d& X_WB,
                                  const std::vector<Eigen::Vector2d>& cos_sin) {
  if (static_cast<int>(cos_sin.size()) != tree_.numJoints())
    throw std::invalid_argument("MovingPartCom::at: cos_sin needs one entry per tree joint");
  return comWith(X_WB, [&](const Body& b) {
    if (b.joint < 0) return b.M_PL;
    const Eigen::Vector2d& e = cos_sin[static_cast<size_t>(b.joint)];
    return b.X_PL_of_q.at(e.x(), e.y());
  });
}

}  // namespace lag
