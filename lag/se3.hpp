// Rigid motions and screws on SE(3): twists, their exponential in closed form, the adjoint
// and the product of exponentials (Lynch & Park, "Modern Robotics", ch. 3-4).
//
// Convention: a twist is V = (ω, v) and a wrench F = (m, f), angular part first. A twist
// "in frame A" has ω in A's axes and v the velocity of the point at A's origin, in A's axes;
// a wrench in A has m the moment about A's origin. Poses are Eigen::Isometry3d, X_AB being
// the pose of frame B in frame A (maps B coordinates to A coordinates).
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace lag {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// [w]: the matrix of w × (·).
Eigen::Matrix3d skew(const Eigen::Vector3d& w);

// Rodrigues' formula exp([ω]θ) for a unit axis ω.
Eigen::Matrix3d expRotation(const Eigen::Vector3d& w_unit, double theta_rad);

// Inverse of the exponential on rotations: ω·θ with θ in [0, π].
Eigen::Vector3d logRotation(const Eigen::Matrix3d& R);

// exp([S]θ) of a unit screw S = (ω, v) in closed form: revolute when |ω| = 1 (θ in rad),
// prismatic when ω = 0 and |v| = 1 (θ in m).
Eigen::Isometry3d expTwist(const Vector6d& S, double theta);

// The 6×6 adjoint Ad_X of X = X_AB: V_A = Ad_X · V_B.
Matrix6d adjoint(const Eigen::Isometry3d& X_AB);

// Ad_{X_AB} · V_B without forming the 6×6: the twist V_B expressed in A.
Vector6d transformTwist(const Eigen::Isometry3d& X_AB, const Vector6d& V_B);

// Ad_{X_AB}^{-T} · F_B: the wrench F_B expressed in A (the dual of transformTwist, so that
// the power V·F is the same in both frames).
Vector6d transformWrench(const Eigen::Isometry3d& X_AB, const Vector6d& F_B);

// The Lie bracket ad_V(W) = [V, W] of two twists in the same frame: the rate of change of W
// when it is carried along by the motion V.
Vector6d lieBracket(const Vector6d& V, const Vector6d& W);

// ad_V^T · F: the dual of lieBracket, the gyroscopic term of the Newton-Euler equations.
Vector6d lieBracketDual(const Vector6d& V, const Vector6d& F);

// Product of exponentials of a serial chain: exp([S_1]θ_1) ··· exp([S_n]θ_n) · M, the screws
// S_i given in the space frame at θ = 0 and M the end frame's pose at θ = 0.
Eigen::Isometry3d productOfExponentials(const std::vector<Vector6d>& S,
                                        const Eigen::VectorXd& theta, const Eigen::Isometry3d& M);

}  // namespace lag
