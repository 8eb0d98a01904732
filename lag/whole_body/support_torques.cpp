#include "lag/whole_body/support_torques.hpp"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Cholesky>

#include "lag/model/motion_rates.hpp"

namespace lag {
namespace {

// A_i: a wrench at p_i (world axes) as the same wrench about the base origin.
Matrix6d shiftToBase(const Eigen::Vector3d& d_BF_W) {
  Matrix6d A = Matrix6d::Identity();
  A.topRightCorner<3, 3>() = skew(d_BF_W);
  return A;
}

// τ −= J_footᵀ·F for the wrench F = (m, f) at p_WF (world axes): each joint between the foot and
// the base takes its world screw's share of F moved to the world origin, S_W·(m + p_WF × f, f).
// The same as the world-aligned Jacobian's transpose, without forming its 6 × nv.
void subtractFootWrench(const KinematicTree& tree, const TreeKinematics& kin, int foot_body,
                        const Eigen::Vector3d& p_WF, const Vector6d& F, Eigen::VectorXd& tau) {
  const Eigen::Vector3d f = F.tail<3>();
  const Eigen::Vector3d m_O = F.head<3>() + p_WF.cross(f);
  for (int b = foot_body; b > 0; b = tree.body(b).parent) {
    const Body& body = tree.body(b);
    if (body.joint < 0) continue;
    const Eigen::Isometry3d& X = kin.X_WL[static_cast<size_t>(b)];
    const Eigen::Vector3d w = rotate(X, body.A_L.head<3>());
    const Eigen::Vector3d v = rotate(X, body.A_L.tail<3>()) + X.translation().cross(w);
    tau[body.joint] -= w.dot(m_O) + v.dot(f);
  }
}

}  // namespace

FootSites FootSites::fromTree(const KinematicTree& tree) {
  return {tree.requireSite("l_sole"), tree.requireSite("r_sole")};
}

void feedForwardTorques(const KinematicTree& tree, const FootSites& feet,
                        const Configuration& config, const Eigen::VectorXd& v,
                        const Eigen::VectorXd& vd, SupportPhase support, SupportWorkspace& ws,
                        SupportDynamics& out, double right_share) {
  if (!tree.floating())
    throw std::invalid_argument("feedForwardTorques: the tree's base must be floating");
  forwardKinematics(tree, config, ws.kin, /*with_screws=*/false);
  inverseDynamics(tree, ws.kin, v, vd, ws.dyn, ws.generalized);

  // the total contact wrench about the base origin, world axes, from the base rows
  const Eigen::Matrix3d& R_WB = ws.kin.X_WB.linear();
  const Eigen::Vector3d p_WB = ws.kin.X_WB.translation();
  Vector6d W;
  W << R_WB * ws.generalized.segment<3>(3), ws.generalized.head<3>();

  const Frame& fl = tree.site(feet.left).frame;
  const Frame& fr = tree.site(feet.right).frame;
  const Eigen::Vector3d p_WL = framePose(ws.kin, fl).translation();
  const Eigen::Vector3d p_WR = framePose(ws.kin, fr).translation();
  const Matrix6d A_L = shiftToBase(p_WL - p_WB), A_R = shiftToBase(p_WR - p_WB);

  // the right foot's share s
  double s = support == SupportPhase::kRight ? 1.0 : 0.0;
  if (support == SupportPhase::kDouble && right_share >= 0) {
    s = std::min(right_share, 1.0);
  } else if (support == SupportPhase::kDouble) {
    s = 0.5;
    const Eigen::Vector3d c = 0.5 * (p_WL + p_WR);
    const Eigen::Vector3d f = W.tail<3>();
    const Eigen::Vector3d m_c = W.head<3>() + (p_WB - c).cross(f);
    const Eigen::Vector2d seg = (p_WR - p_WL).head<2>();
    if (f.z() > 1e-6 && seg.squaredNorm() > 1e-12) {
      const Eigen::Vector2d cop = c.head<2>() + Eigen::Vector2d(-m_c.y(), m_c.x()) / f.z();
      s = std::clamp((cop - p_WL.head<2>()).dot(seg) / seg.squaredNorm(), 0.0, 1.0);
    }
  }
  out.right_share = s;
  {
    const double h = (1.0 - s) * p_WL.z() + s * p_WR.z();
    const Eigen::Vector3d f = W.tail<3>();
    const Eigen::Vector3d m_o = W.head<3>() + p_WB.cross(f);  // about the world origin
    if (f.z() > 1e-6) out.cop_W = Eigen::Vector2d(h * f.x() - m_o.y(), m_o.x() + h * f.y()) / f.z();
  }

  // weighted minimum norm: F_i = w_i A_iᵀ (Σ w_k A_k A_kᵀ)⁻¹ W; with one weight zero it is the
  // unique single-support wrench A_i⁻¹ W
  const double wl = 1.0 - s, wr = s;
  const Matrix6d S = wl * A_L * A_L.transpose() + wr * A_R * A_R.transpose();
  const Vector6d y = S.llt().solve(W);
  out.F_left = wl * A_L.transpose() * y;
  out.F_right = wr * A_R.transpose() * y;

  // joint rows: τ = ID − Σ J_footᵀ F_foot, plus what the damping takes
  const int n = tree.numJoints(), nb = tree.baseDofs();
  out.tau = ws.generalized.tail(n);
  if (wl > 0) subtractFootWrench(tree, ws.kin, fl.body, p_WL, out.F_left, out.tau);
  if (wr > 0) subtractFootWrench(tree, ws.kin, fr.body, p_WR, out.F_right, out.tau);
  for (int j = 0; j < n; ++j) out.tau[j] += tree.joint(j).damping * v[nb + j];
}

std::vector<SupportDynamics> supportTorques(const KinematicTree& tree, const FootSites& feet,
                                            const std::vector<Configuration>& motion,
                                            const std::vector<SupportPhase>& support, double dt_s,
                                            const std::vector<double>& right_shares) {
  return supportTorques(tree, feet, motion, motionRates(tree, motion, dt_s), support,
                        right_shares);
}

std::vector<SupportDynamics> supportTorques(const KinematicTree& tree, const FootSites& feet,
                                            const std::vector<Configuration>& motion,
                                            const MotionRates& rates,
                                            const std::vector<SupportPhase>& support,
                                            const std::vector<double>& right_shares) {
  if (support.size() != motion.size() || rates.v.size() != motion.size())
    throw std::invalid_argument("supportTorques: one support phase and rate per sample is needed");
  if (!right_shares.empty() && right_shares.size() != motion.size())
    throw std::invalid_argument("supportTorques: one right share per sample is needed");
  SupportWorkspace ws;
  std::vector<SupportDynamics> out(motion.size());
  for (size_t k = 0; k < motion.size(); ++k)
    feedForwardTorques(tree, feet, motion[k], rates.v[k], rates.vd[k], support[k], ws, out[k],
                       right_shares.empty() ? -1.0 : right_shares[k]);
  return out;
}

}  // namespace lag
