#include "lag/model/kinematic_tree.hpp"

#include <limits>
#include <stdexcept>

namespace lag {
namespace {

template <class T>
int indexByName(const std::vector<T>& items, const std::string& name) {
  for (size_t i = 0; i < items.size(); ++i)
    if (items[i].name == name) return static_cast<int>(i);
  return -1;
}

int require(int index, const char* what, const std::string& name) {
  if (index < 0)
    throw std::invalid_argument(std::string("the tree has no ") + what + " '" + name + "'");
  return index;
}

}  // namespace

KinematicTree::KinematicTree(const std::string& base_name, const SpatialInertia& base_inertia,
                             bool floating, const Eigen::Isometry3d& X_WB_fixed)
    : floating_(floating), X_WB_fixed_(X_WB_fixed) {
  Body base;
  base.name = base_name;
  base.inertia = base_inertia;
  bodies_.push_back(base);
  total_mass_ = base_inertia.mass;
}

int KinematicTree::addBody(const std::string& name, int parent, const Eigen::Isometry3d& M_BL,
                           const SpatialInertia& inertia) {
  if (parent < 0 || parent >= numBodies())
    throw std::invalid_argument("body '" + name + "': its parent must be added before it");
  if (bodyIndex(name) >= 0) throw std::invalid_argument("two bodies named '" + name + "'");
  Body b;
  b.name = name;
  b.parent = parent;
  b.M_BL = M_BL;
  b.M_PL = composeInverse(bodies_[static_cast<size_t>(parent)].M_BL, M_BL);
  b.inertia = inertia;
  bodies_.push_back(b);
  total_mass_ += inertia.mass;
  return numBodies() - 1;
}

int KinematicTree::addRevoluteJoint(int body, const std::string& name,
                                    const Eigen::Vector3d& axis_B, const Eigen::Vector3d& p_B,
                                    double armature, double damping, double range_lo,
                                    double range_hi) {
  if (body <= 0 || body >= numBodies())
    throw std::invalid_argument("joint '" + name + "': no such body (the base has no joint)");
  Body& b = bodies_[static_cast<size_t>(body)];
  if (b.joint >= 0) throw std::invalid_argument("body '" + b.name + "' already has a joint");
  if (jointIndex(name) >= 0) throw std::invalid_argument("two joints named '" + name + "'");
  if (!(axis_B.norm() > 1e-12)) throw std::invalid_argument("joint '" + name + "': zero axis");
  if (!(range_lo <= range_hi)) throw std::invalid_argument("joint '" + name + "': bad range");
  RevoluteJoint j;
  j.name = name;
  j.body = body;
  const Eigen::Vector3d w = axis_B.normalized();
  j.S_B << w, p_B.cross(w);  // v = −ω × p: the velocity at the origin of a turn about p
  j.armature = armature;
  j.damping = damping;
  j.range_lo = range_lo;
  j.range_hi = range_hi;
  joints_.push_back(j);
  b.joint = numJoints() - 1;
  b.A_L = transformTwist(b.M_BL.inverse(), j.S_B);
  b.X_PL_of_q = RevoluteMotion(b.A_L, b.M_PL);
  return b.joint;
}

int KinematicTree::addSite(const std::string& name, int body, const Eigen::Isometry3d& X_LF) {
  if (body < 0 || body >= numBodies())
    throw std::invalid_argument("site '" + name + "': no such body");
  if (siteIndex(name) >= 0) throw std::invalid_argument("two sites named '" + name + "'");
  sites_.push_back({name, {body, X_LF}});
  return numSites() - 1;
}

int KinematicTree::bodyIndex(const std::string& name) const {
  return indexByName(bodies_, name);
}
int KinematicTree::jointIndex(const std::string& name) const {
  return indexByName(joints_, name);
}
int KinematicTree::siteIndex(const std::string& name) const {
  return indexByName(sites_, name);
}
int KinematicTree::requireBody(const std::string& name) const {
  return require(bodyIndex(name), "body", name);
}
int KinematicTree::requireJoint(const std::string& name) const {
  return require(jointIndex(name), "joint", name);
}
int KinematicTree::requireSite(const std::string& name) const {
  return require(siteIndex(name), "site", name);
}

void forwardKinematics(const KinematicTree& tree, const Configuration& config, TreeKinematics& kin,
                       bool with_screws) {
  if (config.q.size() != tree.numJoints())
    throw std::invalid_argument("forwardKinematics: q has " + std::to_string(config.q.size()) +
                                " angles, the tree " + std::to_string(tree.numJoints()) +
                                " joints");
  const size_t nb = static_cast<size_t>(tree.numBodies());
  kin.X_PL.resize(nb);
  kin.X_WL.resize(nb);
  const size_t nj = static_cast<size_t>(tree.numJoints());
  kin.S_W.resize(nj);
  if (kin.q_last.size() != nj)
    kin.q_last.assign(nj, std::numeric_limits<double>::quiet_NaN());  // NaN: never computed
  kin.X_WB = tree.floating() ? config.X_WB : tree.fixedBasePose();

  kin.X_PL[0] = kin.X_WB;
  kin.X_WL[0] = kin.X_WB;
  for (size_t i = 1; i < nb; ++i) {
    const Body& b = tree.body(static_cast<int>(i));
    if (b.joint >= 0) {
      const size_t k = static_cast<size_t>(b.joint);
      const double q = config.q[b.joint];
      if (!(kin.q_last[k] == q)) {
        kin.X_PL[i] = b.X_PL_of_q(q);
        kin.q_last[k] = q;
      }
    } else {
      kin.X_PL[i] = b.M_PL;
    }
    kin.X_WL[i] = compose(kin.X_WL[static_cast<size_t>(b.parent)], kin.X_PL[i]);
    // the joint's screw, carried along by every joint above it, is its body-frame twist seen
    // from the world
    if (with_screws && b.joint >= 0)
      kin.S_W[static_cast<size_t>(b.joint)] = transformTwist(kin.X_WL[i], b.A_L);
  }
}

Eigen::Isometry3d framePose(const TreeKinematics& kin, const Frame& frame) {
  return compose(kin.X_WL[static_cast<size_t>(frame.body)], frame.X_LF);
}

void spatialJacobian(const KinematicTree& tree, const TreeKinematics& kin, int body, Jacobian& J) {
  J.setZero(6, tree.nv());
  if (tree.floating()) {
    // base translation: pure translation along the world axes
    J.block<3, 3>(3, 0).setIdentity();
    // base rotation about its own axes, through its origin
    const Eigen::Matrix3d& R_WB = kin.X_WB.linear();
    J.block<3, 3>(0, 3) = R_WB;
    J.block<3, 3>(3, 3) = skew(kin.X_WB.translation()) * R_WB;
  }
  for (int b = body; b > 0; b = tree.body(b).parent) {
    const int j = tree.body(b).joint;
    if (j >= 0) J.col(tree.dof(j)) = kin.S_W[static_cast<size_t>(j)];
  }
}

void bodyJacobian(const KinematicTree& tree, const TreeKinematics& kin, const Frame& frame,
                  Jacobian& J) {
  spatialJacobian(tree, kin, frame.body, J);
  const Eigen::Isometry3d X_FW = framePose(kin, frame).inverse();
  for (Eigen::Index c = 0; c < J.cols(); ++c) J.col(c) = transformTwist(X_FW, J.col(c));
}

void worldAlignedJacobian(const KinematicTree& tree, const TreeKinematics& kin, const Frame& frame,
                          Jacobian& J) {
  spatialJacobian(tree, kin, frame.body, J);
  // the frame origin moves at v_O + ω × p_WF
  const Eigen::Vector3d p_WF = framePose(kin, frame).translation();
  for (Eigen::Index c = 0; c < J.cols(); ++c)
    J.block<3, 1>(3, c) += J.block<3, 1>(0, c).cross(p_WF);
}

Eigen::Vector3d centerOfMass(const KinematicTree& tree, const TreeKinematics& kin) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < tree.numBodies(); ++i) {
    const SpatialInertia& I = tree.body(i).inertia;
    sum += I.mass * transformPoint(kin.X_WL[static_cast<size_t>(i)], I.p_LC);
  }
  return sum / tree.totalMass();
}

}  // namespace lag
