// Rigid motions and screws on SE(3): twists, their exponential in closed form, the adjoint
// and the product of exponentials (Lynch & Park, "Modern Robotics", ch. 3-4).
//
// Convention: a twist is V = (ω, v) and a wrench F = (m, f), angular part first. A twist
// "in frame A" has ω in A's axes and v the velocity of the point at A's origin, in A's axes;
// a wrench in A has m the moment about A's origin. Poses are Eigen::Isometry3d, X_AB being
// the pose of frame B in frame A (maps B coordinates to A coordinates).
#pragma once

#include <cmath>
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

// M·exp([S]θ) for a revolute joint's screw S = (ω, v) (|ω| = 1, zero pitch: ω·v = 0) and a
// fixed pose M, for many θ. MR eqs. 3.51 and 3.88 regroup, with u = ω × v, to
//   exp([S]θ) = (1 + sin θ [ω] + (1 − cos θ)[ω]²,  −sin θ [ω]u − (1 − cos θ)[ω]²u),
// affine in (sin θ, 1 − cos θ): M·exp([S]θ) = C₀ + sin θ C₁ + (1 − cos θ) C₂ with constant 3×4
// blocks, so a joint's pose costs a sine, a cosine and 24 multiply-adds instead of an
// exponential and a product.
class RevoluteMotion {
 public:
  RevoluteMotion() = default;  // a welded joint: M (the identity) for every θ
  // throws std::invalid_argument unless |ω| = 1 and ω·v = 0
  explicit RevoluteMotion(const Vector6d& S,
                          const Eigen::Isometry3d& M = Eigen::Isometry3d::Identity());
  Eigen::Isometry3d operator()(double theta) const { return at(std::cos(theta), std::sin(theta)); }
  // the same from the angle's cosine and sine, for a caller that has them without the angle
  Eigen::Isometry3d at(double cos_theta, double sin_theta) const;

 private:
  using Block = Eigen::Matrix<double, 3, 4>;
  Block C0_ = Block::Identity(), C1_ = Block::Zero(), C2_ = Block::Zero();
};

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

// A·B of two rigid motions, a column at a time on the whole 4×4 (B's last row is 0 0 0 1),
// which vectorizes. Eigen's own Isometry3d product goes through a generic 3×3 block product
// that it does not inline, at twice the time; forward kinematics is mostly such products.
inline Eigen::Isometry3d compose(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) {
  Eigen::Isometry3d AB;
  const Eigen::Matrix4d& a = A.matrix();
  const Eigen::Matrix4d& b = B.matrix();
  Eigen::Matrix4d& c = AB.matrix();
  c.col(0) = a.col(0) * b(0, 0) + a.col(1) * b(1, 0) + a.col(2) * b(2, 0);
  c.col(1) = a.col(0) * b(0, 1) + a.col(1) * b(1, 1) + a.col(2) * b(2, 1);
  c.col(2) = a.col(0) * b(0, 2) + a.col(1) * b(1, 2) + a.col(2) * b(2, 2);
  c.col(3) = a.col(0) * b(0, 3) + a.col(1) * b(1, 3) + a.col(2) * b(2, 3) + a.col(3);
  return AB;
}

// R·v and Rᵀ·v for X's rotation R, written out: Eigen's product of a 3×3 block of the 4×4 with
// a vector is not inlined either, and as plain scalar code these are (GCC inlines them).
inline Eigen::Vector3d rotate(const Eigen::Isometry3d& X, const Eigen::Vector3d& v) {
  const double* x = X.data();  // column-major 4×4
  return {x[0] * v.x() + x[4] * v.y() + x[8] * v.z(), x[1] * v.x() + x[5] * v.y() + x[9] * v.z(),
          x[2] * v.x() + x[6] * v.y() + x[10] * v.z()};
}
inline Eigen::Vector3d rotateBack(const Eigen::Isometry3d& X, const Eigen::Vector3d& v) {
  const double* x = X.data();
  return {x[0] * v.x() + x[1] * v.y() + x[2] * v.z(), x[4] * v.x() + x[5] * v.y() + x[6] * v.z(),
          x[8] * v.x() + x[9] * v.y() + x[10] * v.z()};
}

// M·v for a 3×3 M, written out like rotate() (Eigen's product is called out of line).
inline Eigen::Vector3d matVec(const Eigen::Matrix3d& M, const Eigen::Vector3d& v) {
  const double* m = M.data();  // column-major
  return {m[0] * v.x() + m[3] * v.y() + m[6] * v.z(), m[1] * v.x() + m[4] * v.y() + m[7] * v.z(),
          m[2] * v.x() + m[5] * v.y() + m[8] * v.z()};
}

// A⁻¹·B without forming A⁻¹: B's pose seen from A, (R_Aᵀ R_B, R_Aᵀ (p_B − p_A)).
inline Eigen::Isometry3d composeInverse(const Eigen::Isometry3d& A, const Eigen::Isometry3d& B) {
  Eigen::Isometry3d AB;
  for (int col = 0; col < 3; ++col) AB.linear().col(col) = rotateBack(A, B.linear().col(col));
  AB.translation() = rotateBack(A, B.translation() - A.translation());
  AB.makeAffine();
  return AB;
}

// X·p for a point p, written out like rotate().
inline Eigen::Vector3d transformPoint(const Eigen::Isometry3d& X, const Eigen::Vector3d& p) {
  const double* x = X.data();
  return {x[0] * p.x() + x[4] * p.y() + x[8] * p.z() + x[12],
          x[1] * p.x() + x[5] * p.y() + x[9] * p.z() + x[13],
          x[2] * p.x() + x[6] * p.y() + x[10] * p.z() + x[14]};
}

// Ad_{X_AB}⁻¹ · V_A = Ad_{X_BA} · V_A without inverting X_AB: the twist V_A expressed in B.
Vector6d transformTwistInverse(const Eigen::Isometry3d& X_AB, const Vector6d& V_A);

// Product of exponentials of a serial chain: exp([S_1]θ_1) ··· exp([S_n]θ_n) · M, the screws
// S_i given in the space frame at θ = 0 and M the end frame's pose at θ = 0.
Eigen::Isometry3d productOfExponentials(const std::vector<Vector6d>& S,
                                        const Eigen::VectorXd& theta, const Eigen::Isometry3d& M);

}  // namespace lag
