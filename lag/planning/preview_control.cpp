#include "lag/planning/preview_control.hpp"

#include <stdexcept>

#include "lag/math/riccati.hpp"

namespace lag {

Eigen::Matrix3d CartTable::A() const {
  const double T = dt_s;
  Eigen::Matrix3d A;
  A << 1.0, T, T * T / 2.0,  //
      0.0, 1.0, T,           //
      0.0, 0.0, 1.0;
  return A;
}

Eigen::Vector3d CartTable::b() const {
  const double T = dt_s;
  return {T * T * T / 6.0, T * T / 2.0, T};
}

Eigen::RowVector3d CartTable::c() const {
  return {1.0, 0.0, -com_height_m / gravity_mps2};
}

PreviewGains computePreviewGains(const CartTable& model, const PreviewWeights& weights,
                                 int num_preview) {
  if (!(model.dt_s > 0.0) || !(model.com_height_m > 0.0) || !(model.gravity_mps2 > 0.0)) {
    throw std::invalid_argument("preview control: dt, com height and gravity must be > 0");
  }
  if (!(weights.zmp_error > 0.0) || !(weights.jerk_rate > 0.0)) {
    throw std::invalid_argument("preview control: weights Qe and R must be > 0");
  }
  if (num_preview < 1) throw std::invalid_argument("preview control: need >= 1 preview sample");

  // augmented system on (e, Δx): e(k+1) = e(k) + cA·Δx(k) + cb·Δu(k) − Δp_ref(k+1)
  const Eigen::Matrix3d A = model.A();
  const Eigen::Vector3d b = model.b();
  const Eigen::RowVector3d c = model.c();
  Eigen::Matrix4d At = Eigen::Matrix4d::Zero();
  At(0, 0) = 1.0;
  At.block<1, 3>(0, 1) = c * A;
  At.block<3, 3>(1, 1) = A;
  Eigen::Vector4d bt;
  bt << c * b, b;
  const Eigen::Vector4d It = Eigen::Vector4d::UnitX();
  Eigen::Matrix4d Qt = Eigen::Matrix4d::Zero();
  Qt(0, 0) = weights.zmp_error;
  const Eigen::MatrixXd R = Eigen::MatrixXd::Constant(1, 1, weights.jerk_rate);

  // the LQR gain [Gi Gx] of the augmented system
  PreviewGains gains;
  gains.P = solveDiscreteRiccati(At, bt, Qt, R).P;
  const double s = weights.jerk_rate + bt.dot(gains.P * bt);
  const Eigen::RowVector4d K = (bt.transpose() * gains.P * At) / s;
  gains.Gi = K(0);
  gains.Gx = K.tail<3>();

  // preview gains Gp(j) = −bᵀ(Acᵀ)^{j−1} P I / s, with the closed loop Ac = A − bK
  const Eigen::Matrix4d Act = (At - bt * K).transpose();
  Eigen::Vector4d X = gains.P * It;
  gains.Gp.resize(num_preview);
  for (int j = 0; j < num_preview; ++j) {
    gains.Gp(j) = -bt.dot(X) / s;
    X = Act * X;
  }
  return gains;
}

PreviewController::PreviewController(const CartTable& model, const PreviewGains& gains)
    : model_(model), A_(model.A()), b_(model.b()), c_(model.c()), Gi_(gains.Gi), Gx_(gains.Gx) {
  const Eigen::Index n = gains.Gp.size();
  if (n < 1) throw std::invalid_argument("PreviewController: gains have no preview");

  // weight of p_ref(k + j) in Σ_j Gp(j)·(p_ref(k+j) − p_ref(k+j−1))
  ff_weights_.resize(n + 1);
  ff_weights_(0) = -gains.Gp(0);
  for (Eigen::Index j = 1; j < n; ++j) ff_weights_(j) = gains.Gp(j - 1) - gains.Gp(j);
  ff_weights_(n) = gains.Gp(n - 1);
  gp_prefix_.assign(static_cast<size_t>(n) + 1, 0.0);
  for (Eigen::Index j = 1; j <= n; ++j)
    gp_prefix_[static_cast<size_t>(j)] = gp_prefix_[static_cast<size_t>(j - 1)] + gains.Gp(j - 1);
  reset(Eigen::Vector2d::Zero());
}

void PreviewController::reset(const Eigen::Vector2d& p_W_xy) {
  x_.setZero();
  x_.row(0) = p_W_xy.transpose();
  x_prev_ = x_;
  u_prev_.setZero();
}

void PreviewController::update(const Eigen::Ref<const Eigen::VectorXd>& p_ref_x,
                               const Eigen::Ref<const Eigen::VectorXd>& p_ref_y) {
  if (p_ref_x.size() != ff_weights_.size() || p_ref_y.size() != ff_weights_.size()) {
    throw std::invalid_argument("PreviewController::update: window must hold N + 1 samples");
  }
  advance(Eigen::Vector2d(p_ref_x(0), p_ref_y(0)),
          Eigen::Vector2d(ff_weights_.dot(p_ref_x), ff_weights_.dot(p_ref_y)));
}

void PreviewController::update(const PreviewWindow& p_ref) {
  if (p_ref.size() != ff_weights_.size()) {
    throw std::invalid_argument("PreviewController::update: window must hold N + 1 samples");
  }
  // the same feed-forward summed run by run: equal to the dot product but for rounding
  advance(p_ref.front(), p_ref.changeSum(gp_prefix_));
}

void PreviewController::advance(const Eigen::Vector2d& p_ref_now,
                                const Eigen::Vector2d& feedforward) {
  // change of jerk from the ZMP error, the state change and the coming reference changes
  const Eigen::Vector2d e(c_.dot(x_.col(0)) - p_ref_now.x(), c_.dot(x_.col(1)) - p_ref_now.y());
  const Eigen::Matrix<double, 1, 2> gx_dx = Gx_ * (x_ - x_prev_);
  const Eigen::Vector2d u = u_prev_ - Gi_ * e - gx_dx.transpose() - feedforward;

  // integrate the cart under that jerk
  x_prev_ = x_;
  x_ = A_ * x_ + b_ * u.transpose();
  u_prev_ = u;
}

}  // namespace lag
