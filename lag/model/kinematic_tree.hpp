// A tree of rigid bodies joined by revolute joints, on a floating or a fixed base, described
// by screws: each joint's unit twist and each body's pose in the reference configuration
// (q = 0), both in the base frame, so that forward kinematics is a product of exponentials.
//
// Frames: W world, B base (body 0), L any body, F a frame fixed on a body (a site).
// Generalized velocity v (size nv): with a floating base, (v_WB_W, ω_WB_B, q̇) — the base
// origin's linear velocity in world axes, then the base's angular velocity in base axes, then
// the joint rates (MuJoCo's free joint layout, so qvel goes in unchanged); with a fixed base,
// q̇ alone. Jacobians have nv columns in that order.
#pragma once

#include <cassert>

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "lag/math/se3.hpp"
#include "lag/math/spatial_inertia.hpp"

namespace lag {

using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

struct RevoluteJoint {
  std::string name;
  int body = -1;                                               // the body it turns (the child side)
  Vector6d S_B = Vector6d::Zero();                             // unit twist, base frame, at q = 0
  double armature = 0.0;                                       // [kg·m²] reflected rotor inertia
  double damping = 0.0;                                        // [N·m·s/rad] viscous loss
  double range_lo = -std::numeric_limits<double>::infinity();  // [rad]
  double range_hi = std::numeric_limits<double>::infinity();   // [rad]
};

struct Body {
  std::string name;
  int parent = -1;  // -1 for the base
  int joint = -1;   // the revolute joint between it and its parent; -1 = welded
  Eigen::Isometry3d M_BL = Eigen::Isometry3d::Identity();  // pose in the base frame at q = 0
  Eigen::Isometry3d M_PL = Eigen::Isometry3d::Identity();  // pose in its parent's frame, q = 0
  SpatialInertia inertia;                                  // in the body frame
  Vector6d A_L = Vector6d::Zero();  // its joint's unit twist in its own frame (constant)
  RevoluteMotion X_PL_of_q;         // its pose in its parent's frame, M_PL·exp([A_L]q), of q
};

// A frame rigidly attached to a body: a site, or the body frame itself.
struct Frame {
  int body = 0;
  Eigen::Isometry3d X_LF = Eigen::Isometry3d::Identity();
};

struct Site {
  std::string name;
  Frame frame;
};

// The robot's pose: the base's pose in the world and the joint angles.
struct Configuration {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();  // ignored when the base is fixed
  Eigen::VectorXd q;                                       // [rad] tree joint order
};

class KinematicTree {
 public:
  // A tree of one body, the base. floating: six free DOFs; else welded to the world at X_WB.
  KinematicTree(const std::string& base_name, const SpatialInertia& base_inertia, bool floating,
                const Eigen::Isometry3d& X_WB_fixed = Eigen::Isometry3d::Identity());

  // Adds a body welded to `parent` (for now): M_BL is its pose in the base frame at q = 0.
  // Parents come before children. Throws std::invalid_argument on a bad parent or name clash.
  int addBody(const std::string& name, int parent, const Eigen::Isometry3d& M_BL,
              const SpatialInertia& inertia);
  // Gives `body` a revolute joint about the line through p_B along axis_B (base frame, q = 0).
  // Joints are numbered in the order they are added: that is the order of q.
  int addRevoluteJoint(int body, const std::string& name, const Eigen::Vector3d& axis_B,
                       const Eigen::Vector3d& p_B, double armature = 0.0, double damping = 0.0,
                       double range_lo = -std::numeric_limits<double>::infinity(),
                       double range_hi = std::numeric_limits<double>::infinity());
  int addSite(const std::string& name, int body, const Eigen::Isometry3d& X_LF);

  bool floating() const { return floating_; }
  int numBodies() const { return static_cast<int>(bodies_.size()); }
  int numJoints() const { return static_cast<int>(joints_.size()); }
  int numSites() const { return static_cast<int>(sites_.size()); }
  int nv() const { return numJoints() + baseDofs(); }
  int baseDofs() const { return floating_ ? 6 : 0; }
  // column of joint j in v and in the Jacobians
  int dof(int joint) const { return baseDofs() + joint; }

  // unchecked in release builds: the dynamics' inner loops call these for every body of every
  // tick, and their indices come from the tree itself (at() cost 1.7 % of a plan, callgrind)
  const Body& body(int i) const {
    assert(i >= 0 && i < numBodies());
    return bodies_[static_cast<size_t>(i)];
  }
  const RevoluteJoint& joint(int j) const {
    assert(j >= 0 && j < numJoints());
    return joints_[static_cast<size_t>(j)];
  }
  const Site& site(int k) const { return sites_.at(static_cast<size_t>(k)); }
  const Eigen::Isometry3d& fixedBasePose() const { return X_WB_fixed_; }
  double totalMass() const { return total_mass_; }  // [kg]

  // -1 when absent
  int bodyIndex(const std::string& name) const;
  int jointIndex(const std::string& name) const;
  int siteIndex(const std::string& name) const;
  // as above, but throw std::invalid_argument naming what is missing
  int requireBody(const std::string& name) const;
  int requireJoint(const std::string& name) const;
  int requireSite(const std::string& name) const;

  Eigen::Vector3d gravity_W = Eigen::Vector3d(0, 0, -9.81);  // [m/s²]

 private:
  bool floating_;
  Eigen::Isometry3d X_WB_fixed_;
  std::vector<Body> bodies_;
  std::vector<RevoluteJoint> joints_;
  std::vector<Site> sites_;
  double total_mass_ = 0.0;
};

// Poses of every body and the world-frame joint screws at one configuration: the workspace
// that the Jacobians, the COM and the dynamics read.
struct TreeKinematics {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  std::vector<Eigen::Isometry3d> X_PL;  // per body: its pose in its parent's (the base: in W)
  std::vector<Eigen::Isometry3d> X_WL;  // per body: its pose in the world
  std::vector<Vector6d> S_W;            // per joint: its unit twist now, world frame
  // per joint: the angle its body's X_PL was last computed at. Most calls move only some joints
  // (the waist, elbows and most arm joints hold still while walking), so the rest are reused.
  std::vector<double> q_last;
};

// Forward kinematics by the product of exponentials, X_WL = X_WB · Π exp([S_j]q_j) · M_BL,
// evaluated link by link as X_WL = X_WP · M_PL · exp([A_L]q) (the same product regrouped:
// two rigid-motion products per body instead of three, and X_PL left for Newton-Euler).
// `with_screws` false skips the world-frame joint screws S_W (needed only by the Jacobians and
// the mass matrix; Newton-Euler reads X_PL).
void forwardKinematics(const KinematicTree& tree, const Configuration& config, TreeKinematics& kin,
                       bool with_screws = true);

Eigen::Isometry3d framePose(const TreeKinematics& kin, const Frame& frame);  // X_WF

// Spatial Jacobian of a body: its twist in W (ω_W, velocity of the point at W's origin).
void spatialJacobian(const KinematicTree& tree, const TreeKinematics& kin, int body, Jacobian& J);
// Body Jacobian of a frame: its twist in its own axes, at its own origin.
void bodyJacobian(const KinematicTree& tree, const TreeKinematics& kin, const Frame& frame,
                  Jacobian& J);
// World-aligned Jacobian of a frame: (ω_W, ṗ_WF) — MuJoCo's (jacr; jacp) of the frame origin.
void worldAlignedJacobian(const KinematicTree& tree, const TreeKinematics& kin, const Frame& frame,
                          Jacobian& J);

// Centre of mass of the whole tree in the world [m].
Eigen::Vector3d centerOfMass(const KinematicTree& tree, const TreeKinematics& kin);

}  // namespace lag
