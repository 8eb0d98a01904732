// Velocities and accelerations of a sampled motion (base pose + joint angles), by central
// differences on SE(3) × Rⁿ, in the tree's generalized velocity layout (v_WB_W, ω_WB_B, q̇).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "lag/model/kinematic_tree.hpp"

namespace lag {

struct MotionRates {
  std::vector<Eigen::VectorXd> v;   // per sample, nv
  std::vector<Eigen::VectorXd> vd;  // per sample, nv
};

// Samples dt_s apart. Interior samples: second-order central differences; the first and last
// take their neighbour's rates (a planned walk starts and ends at rest). The base's angular
// rates use the rotation log in the base frame, so they are exact for a constant ω_B.
// Throws std::invalid_argument for fewer than 3 samples or dt_s ≤ 0.
MotionRates motionRates(const KinematicTree& tree, const std::vector<Configuration>& motion,
                        double dt_s);

// The same central differences at b, between a (dt_s before) and c (dt_s after), into v and
// v̇ (sized on first use, then reused: no allocation in a control tick). Floating base.
void centralRates(const Configuration& a, const Configuration& b, const Configuration& c,
                  double dt_s, Eigen::VectorXd& v, Eigen::VectorXd& vd);

}  // namespace lag
