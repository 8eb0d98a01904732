// COG by preview control of the cart-table model (paper eqs. 16-17; Kajita et al., ICRA 2003).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "lag/planning/preview_window.hpp"

namespace lag {

// Cart-table on one horizontal axis, sampled at dt: state x = (x, ẋ, ẍ), input the jerk u,
// output the ZMP p = x − (Zc/g)·ẍ. Jerk is held over each sample, so the state update is exact.
struct CartTable {
  double dt_s = 0.005;          // [s] sample time T
  double com_height_m = 0.814;  // [m] Zc, COM height above the support
  double gravity_mps2 = 9.81;   // [m/s²]

  Eigen::Matrix3d A() const;  // x(k+1) = A x(k) + b u(k)
  Eigen::Vector3d b() const;
  Eigen::RowVector3d c() const;  // p(k) = c x(k)
};

// Cost Σ Qe·e(k)² + R·Δu(k)², e = p − p_ref, Δu the change of jerk between samples.
struct PreviewWeights {
  double zmp_error = 1.0;   // Qe
  double jerk_rate = 1e-6;  // R
};

// Gains of the servo (augmented) form: the state is (e(k), Δx(k)) with Δx(k) = x(k) − x(k−1),
// as in Kajita 2003 and jrl-walkgen, and the optimal control reads (Kajita's eq. 10)
//   u(k) = −Gi·Σ_{i≤k} e(i) − Gx·x(k) − Σ_{j=1..N} Gp(j)·p_ref(k+j).
// In this form Gp(1) = −Gi.
struct PreviewGains {
  double Gi = 0.0;
  Eigen::RowVector3d Gx = Eigen::RowVector3d::Zero();
  Eigen::VectorXd Gp;                           // Gp[j − 1] = Gp(j), j = 1..N
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();  // Riccati solution of the augmented system
};

// Solves the Riccati equation once and derives the N = num_preview preview gains.
// Throws std::invalid_argument on bad parameters, std::runtime_error if Riccati fails.
PreviewGains computePreviewGains(const CartTable& model, const PreviewWeights& weights,
                                 int num_preview);

// The COM on the x and y axes, driven by the same gains. It runs the incremental form of the
// law above, Δu(k) = −Gi·e(k) − Gx·Δx(k) − Σ_j Gp(j)·(p_ref(k+j) − p_ref(k+j−1)), which is the
// same law for a walk that starts at rest, but holds no hidden constant: when the future
// reference is rewritten (steps replaced) the feed-forward simply sees the new one, and the
// state (x, ẋ, ẍ) stays continuous because it is only ever integrated.
class PreviewController {
 public:
  PreviewController(const CartTable& model, const PreviewGains& gains);

  int previewLength() const { return static_cast<int>(ff_weights_.size()) - 1; }  // N
  const CartTable& model() const { return model_; }

  // the COM at rest at p_W_xy (its ZMP is there too)
  void reset(const Eigen::Vector2d& p_W_xy);

  // Moves one sample ahead. p_ref_x and p_ref_y hold p_ref(k), ..., p_ref(k+N): N + 1 values.
  void update(const Eigen::Ref<const Eigen::VectorXd>& p_ref_x,
              const Eigen::Ref<const Eigen::VectorXd>& p_ref_y);
  // The same from a window of N + 1 samples, its feed-forward summed over the window's runs
  // of equal change (the planner's tick: a few hundred terms instead of 2·(N + 1)).
  void update(const PreviewWindow& p_ref);

  Eigen::Vector2d position() const { return x_.row(0).transpose(); }      // [m]
  Eigen::Vector2d velocity() const { return x_.row(1).transpose(); }      // [m/s]
  Eigen::Vector2d acceleration() const { return x_.row(2).transpose(); }  // [m/s²]
  Eigen::Vector2d zmp() const { return (c_ * x_).transpose(); }           // [m] cart-table ZMP

 private:
  // one sample on, given p_ref(k) and Σ_j Gp(j)·(p_ref(k+j) − p_ref(k+j−1))
  void advance(const Eigen::Vector2d& p_ref_now, const Eigen::Vector2d& feedforward);

  CartTable model_;
  Eigen::Matrix3d A_;
  Eigen::Vector3d b_;
  Eigen::RowVector3d c_;
  double Gi_;
  Eigen::RowVector3d Gx_;
  // Σ_j Gp(j)·(p_ref(k+j) − p_ref(k+j−1)) rewritten as one dot product with p_ref(k..k+N)
  Eigen::VectorXd ff_weights_;
  std::vector<double> gp_prefix_;  // Gp(1) + … + Gp(j) at j = 0 … N
  Eigen::Matrix<double, 3, 2> x_;       // columns: x axis, y axis
  Eigen::Matrix<double, 3, 2> x_prev_;  // the state one sample ago
  Eigen::Vector2d u_prev_;              // [m/s³] the jerk applied over the last sample
};

}  // namespace lag
