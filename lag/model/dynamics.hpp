// Lagrangian dynamics of a kinematic tree (paper eqs. 18-24), with the velocity terms the
// paper leaves out:  M(q)·v̇ + C(q, v)·v + N(q) = τ.
//
// - M(q) = Σ_i J_iᵀ G_i J_i (eq. 23) over the bodies' body Jacobians J_i and spatial inertias
//   G_i, plus each joint's armature on the diagonal (as MuJoCo adds it).
// - C(q, v)·v and N(q) = ∂V/∂q (eq. 24) come from the recursive Newton-Euler algorithm on
//   body twists (Lynch & Park §8.3): forward pass for twists and their rates, backward pass
//   for the wrenches. tests/lag_mujoco checks it against a Christoffel form built from ∂M/∂q,
//   and both against MuJoCo's mj_rne.
// - With a floating base, v = (v_WB_W, ω_WB_B, q̇) (see kinematic_tree.hpp) and the first six
//   entries of τ are the generalized forces on the base: the world-axes force, then the
//   base-axes moment about the base origin — what the contacts must supply.
// Joint damping is not part of these (MuJoCo counts it as a passive force); the feed-forward
// in support_torques.hpp adds it.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "lag/model/kinematic_tree.hpp"

namespace lag {

// Scratch space of the recursions, reused from call to call (no allocation once sized).
struct DynamicsWorkspace {
  // one body in its own frame: twist (ω, v), its rate, and wrench (m, f) as 3-vector halves.
  // Kept apart on purpose: Eigen writes a 6-vector's halves with overlapping packet stores that
  // the next read cannot forward, and the recursion stalls on them.
  struct BodyState {
    Eigen::Vector3d w, v, wd, vd, m, f;
  };
  std::vector<BodyState> body;
  Eigen::Matrix<double, 6, Eigen::Dynamic> J, GJ;
  std::vector<int> cols;
};

// M(q), nv × nv, from forwardKinematics' output (with its screws).
void massMatrix(const KinematicTree& tree, const TreeKinematics& kin, DynamicsWorkspace& ws,
                Eigen::MatrixXd& M);

// τ = M(q)·v̇ + C(q, v)·v + N(q) by Newton-Euler (armature·q̈ included); reads the link poses
// X_PL and the base pose of forwardKinematics, not the screws.
void inverseDynamics(const KinematicTree& tree, const TreeKinematics& kin, const Eigen::VectorXd& v,
                     const Eigen::VectorXd& vd, DynamicsWorkspace& ws, Eigen::VectorXd& tau);

// C(q, v)·v + N(q): inverseDynamics at v̇ = 0 (MuJoCo's qfrc_bias).
void biasForces(const KinematicTree& tree, const TreeKinematics& kin, const Eigen::VectorXd& v,
                DynamicsWorkspace& ws, Eigen::VectorXd& tau);

// N(q) = ∂V/∂q: inverseDynamics at v = v̇ = 0.
void gravityForces(const KinematicTree& tree, const TreeKinematics& kin, DynamicsWorkspace& ws,
                   Eigen::VectorXd& tau);

// V(q) = Σ m_i g h_i (eq. 20) [J], zero at the world origin's height.
double potentialEnergy(const KinematicTree& tree, const TreeKinematics& kin);

}  // namespace lag
