#include "lag/math/se3.hpp"

#include <cmath>
#include <stdexcept>

namespace lag {

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d m;
  m << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return m;
}

Eigen::Matrix3d expRotation(const Eigen::Vector3d& w_unit, double theta_rad) {
  const Eigen::Matrix3d W = skew(w_unit);
  return Eigen::Matrix3d::Identity() + std::sin(theta_rad) * W +
         (1.0 - std::cos(theta_rad)) * W * W;
}

Eigen::Vector3d logRotation(const Eigen::Matrix3d& R) {
  // through the quaternion: accurate near θ = 0 and near θ = π alike
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

Eigen::Isometry3d expTwist(const Vector6d& S, double theta) {
  const Eigen::Vector3d w = S.head<3>(), v = S.tail<3>();
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (w.squaredNorm() < 1e-24) {
    X.translation() = v * theta;
    return X;
  }
  // Modern Robotics eqs. 3.51 and 3.88, R = 1 + sin θ [ω] + (1 − cos θ)[ω]² and
  // p = (1θ + (1 − cos θ)[ω] + (θ − sin θ)[ω]²) v, with [ω]² = ωωᵀ − |ω|²·1 written out entry
  // by entry: the 3×3 products through Eigen cost several times more
  const double s = std::sin(theta), k = 1.0 - std::cos(theta);
  const double ww = w.squaredNorm();
  Eigen::Matrix4d& x = X.matrix();
  x(0, 0) = 1.0 + k * (w.x() * w.x() - ww);
  x(1, 1) = 1.0 + k * (w.y() * w.y() - ww);
  x(2, 2) = 1.0 + k * (w.z() * w.z() - ww);
  x(0, 1) = k * w.x() * w.y() - s * w.z();
  x(1, 0) = k * w.x() * w.y() + s * w.z();
  x(0, 2) = k * w.x() * w.z() + s * w.y();
  x(2, 0) = k * w.x() * w.z() - s * w.y();
  x(1, 2) = k * w.y() * w.z() - s * w.x();
  x(2, 1) = k * w.y() * w.z() + s * w.x();
  const Eigen::Vector3d w_x_v = w.cross(v);
  const double wv = w.dot(v);
  for (int r = 0; r < 3; ++r)
    x(r, 3) = theta * v[r] + k * w_x_v[r] + (theta - s) * (w[r] * wv - ww * v[r]);
  return X;
}

RevoluteMotion::RevoluteMotion(const Vector6d& S, const Eigen::Isometry3d& M) {
  const Eigen::Vector3d w = S.head<3>(), v = S.tail<3>();
  if (std::abs(w.norm() - 1.0) > 1e-12 || std::abs(w.dot(v)) > 1e-12 * (1.0 + v.norm()))
    throw std::invalid_argument("RevoluteMotion: the screw must be a unit turn (|ω| = 1, ω·v = 0)");
  const Eigen::Matrix3d R = M.linear(), W = skew(w), W2 = W * W;
  const Eigen::Vector3d u = w.cross(v);
  C0_ = M.matrix().topRows<3>();
  C1_ << R * W, -R * (W * u);
  C2_ << R * W2, -R * (W2 * u);
}

Eigen::Isometry3d RevoluteMotion::at(double cos_theta, double sin_theta) const {
  Eigen::Isometry3d X;
  X.matrix().topRows<3>() = C0_ + sin_theta * C1_ + (1.0 - cos_theta) * C2_;
  X.matrix().row(3) << 0.0, 0.0, 0.0, 1.0;
  return X;
}

Matrix6d adjoint(const Eigen::Isometry3d& X_AB) {
  const Eigen::Matrix3d R = X_AB.linear();
  Matrix6d Ad = Matrix6d::Zero();
  Ad.topLeftCorner<3, 3>() = R;
  Ad.bottomRightCorner<3, 3>() = R;
  Ad.bottomLeftCorner<3, 3>() = skew(X_AB.translation()) * R;
  return Ad;
}

Vector6d transformTwist(const Eigen::Isometry3d& X_AB, const Vector6d& V_B) {
  Vector6d V_A;
  V_A.head<3>() = rotate(X_AB, V_B.head<3>());
  V_A.tail<3>() = rotate(X_AB, V_B.tail<3>()) + X_AB.translation().cross(V_A.head<3>());
  return V_A;
}

Vector6d transformTwistInverse(const Eigen::Isometry3d& X_AB, const Vector6d& V_A) {
  Vector6d V_B;
  V_B.head<3>() = rotateBack(X_AB, V_A.head<3>());
  V_B.tail<3>() = rotateBack(X_AB, V_A.tail<3>() - X_AB.translation().cross(V_A.head<3>()));
  return V_B;
}

Vector6d transformWrench(const Eigen::Isometry3d& X_AB, const Vector6d& F_B) {
  Vector6d F_A;
  F_A.tail<3>() = rotate(X_AB, F_B.tail<3>());
  F_A.head<3>() = rotate(X_AB, F_B.head<3>()) + X_AB.translation().cross(F_A.tail<3>());
  return F_A;
}

Vector6d lieBracket(const Vector6d& V, const Vector6d& W) {
  // ad_V = [[ω], 0; [v], [ω]]
  Vector6d out;
  out.head<3>() = V.head<3>().cross(W.head<3>());
  out.tail<3>() = V.head<3>().cross(W.tail<3>()) + V.tail<3>().cross(W.head<3>());
  return out;
}

Vector6d lieBracketDual(const Vector6d& V, const Vector6d& F) {
  // ad_V^T = [[−[ω], −[v]]; [0, −[ω]]]
  Vector6d out;
  out.head<3>() = -V.head<3>().cross(F.head<3>()) - V.tail<3>().cross(F.tail<3>());
  out.tail<3>() = -V.head<3>().cross(F.tail<3>());
  return out;
}

Eigen::Isometry3d productOfExponentials(const std::vector<Vector6d>& S,
                                        const Eigen::VectorXd& theta, const Eigen::Isometry3d& M) {
  if (static_cast<Eigen::Index>(S.size()) != theta.size())
    throw std::invalid_argument("productOfExponentials: as many screws as angles are needed");
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  for (size_t i = 0; i < S.size(); ++i) X = X * expTwist(S[i], theta[static_cast<Eigen::Index>(i)]);
  return X * M;
}

}  // namespace lag
