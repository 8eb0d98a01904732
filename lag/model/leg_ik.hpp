// Analytic inverse kinematics of a 6-DOF leg whose hip axes (yaw → roll → pitch) meet at the
// hip centre and whose ankle axes (pitch → roll) meet at the ankle centre, with the knee and
// ankle on the hip's vertical in the reference configuration (Kajita's closed form, derived
// again for this joint order). The geometry is read from the kinematic tree, never typed in.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "lag/model/kinematic_tree.hpp"

namespace lag {

// One leg as the IK sees it.
struct LegChain {
  // tree joints: hip yaw, hip roll, hip pitch, knee, ankle pitch, ankle roll
  std::array<int, 6> joints{};
  // +1 when the joint turns about +z, +x, +y, +y, +y, +x of the base at q = 0; −1 when about
  // the opposite axis
  std::array<double, 6> sign{};
  int foot_body = -1;
  Frame sole;                                           // the foot pose the IK is asked for
  Eigen::Vector3d p_BH = Eigen::Vector3d::Zero();       // [m] hip centre, base frame
  Eigen::Vector3d p_LA = Eigen::Vector3d::Zero();       // [m] ankle centre, foot body frame
  Eigen::Matrix3d R_BL0 = Eigen::Matrix3d::Identity();  // foot body's orientation at q = 0
  double thigh_m = 0.0;                                 // [m] hip centre to knee axis
  double shank_m = 0.0;                                 // [m] knee axis to ankle centre

  // Reads and checks the geometry: throws std::invalid_argument naming the joint when the
  // axes are not arranged as above (e.g. the hip axes miss each other by more than 1 µm).
  static LegChain fromTree(const KinematicTree& tree, const std::array<std::string, 6>& joints,
                           const std::string& sole_site);
};

// The contract's names (DESIGN.md) of one leg's joints, "l_" or "r_" prefixed.
std::array<std::string, 6> legJointNames(const std::string& prefix);

struct LegIkResult {
  std::array<double, 6> q{};  // [rad] in LegChain::joints order
  // false when the ankle centre is out of the leg's reach (farther than thigh + shank, or
  // nearer than |thigh − shank|): the knee is then clamped straight (or folded) and the leg
  // points at the target, which it misses by reach_error_m. This is a choice: a planner that
  // stretches the leg a little still gets a usable, continuous reference, and is told.
  bool reachable = true;
  double reach_error_m = 0.0;  // [m]
  // [m] the hip centre's distance to the target ankle centre, and (when not reachable) the
  // bound it crosses: thigh + shank, or |thigh − shank| for a target too near. The plan check
  // reports these, in the leg's own terms, rather than the angles of a leg that misses.
  double hip_to_ankle_m = 0.0;
  double reach_m = 0.0;
  // first joint (index into q, chain order) outside its range, −1 if none. The angle is not
  // clamped: the caller decides (plan checks report it).
  int out_of_range = -1;
};

// A sole pose as the IK reads it. The whole-body reference solves the same targets for many
// pelvis positions, so it prepares them once.
struct LegIkTarget {
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();       // [m] ankle centre, world
  Eigen::Matrix3d R_WL0 = Eigen::Matrix3d::Identity();  // foot body's turn from q = 0: R_WL·R_BL0ᵀ
};
LegIkTarget legIkTarget(const LegChain& leg, const Eigen::Isometry3d& X_WS);

// The leg's angles that put the sole frame at X_WS (prepared as `target`), the base being at
// X_WB.
LegIkResult solveLegIk(const KinematicTree& tree, const LegChain& leg,
                       const Eigen::Isometry3d& X_WB, const LegIkTarget& target);
inline LegIkResult solveLegIk(const KinematicTree& tree, const LegChain& leg,
                              const Eigen::Isometry3d& X_WB, const Eigen::Isometry3d& X_WS) {
  return solveLegIk(tree, leg, X_WB, legIkTarget(leg, X_WS));
}

// The cosine and sine of each of the six angles solveLegIk() would return, without the inverse
// trigonometric functions that cost most of it: into cos_sin[joint] (size n, tree joint order).
// The whole-body reference's COM iterations need only these (RevoluteMotion::at).
void legJointCosSin(const LegChain& leg, const Eigen::Isometry3d& X_WB, const LegIkTarget& target,
                    std::vector<Eigen::Vector2d>& cos_sin);

// Writes the six angles into the tree's q.
void setLegAngles(const LegChain& leg, const LegIkResult& ik, Eigen::VectorXd& q);

}  // namespace lag
