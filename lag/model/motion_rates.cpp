#include "lag/model/motion_rates.hpp"

#include <stdexcept>

#include "lag/math/se3.hpp"

namespace lag {

MotionRates motionRates(const KinematicTree& tree, const std::vector<Configuration>& motion,
                        double dt_s) {
  const size_t n = motion.size();
  if (n < 3 || !(dt_s > 0))
    throw std::invalid_argument("motionRates: needs 3 samples or more and dt_s > 0");
  const int nb = tree.baseDofs();
  MotionRates out;
  out.v.assign(n, Eigen::VectorXd::Zero(tree.nv()));
  out.vd.assign(n, Eigen::VectorXd::Zero(tree.nv()));
  for (size_t k = 1; k + 1 < n; ++k) {
    const Configuration &a = motion[k - 1], &b = motion[k], &c = motion[k + 1];
    Eigen::VectorXd& v = out.v[k];
    Eigen::VectorXd& vd = out.vd[k];
    if (nb == 6) {
      centralRates(a, b, c, dt_s, v, vd);
    } else {
      v = (c.q - a.q) / (2 * dt_s);
      vd = (c.q - 2 * b.q + a.q) / (dt_s * dt_s);
    }
  }
  out.v[0] = out.v[1];
  out.vd[0] = out.vd[1];
  out.v[n - 1] = out.v[n - 2];
  out.vd[n - 1] = out.vd[n - 2];
  return out;
}

void centralRates(const Configuration& a, const Configuration& b, const Configuration& c,
                  double dt_s, Eigen::VectorXd& v, Eigen::VectorXd& vd) {
  const Eigen::Index n = b.q.size();
  v.resize(6 + n);
  vd.resize(6 + n);
  v.tail(n) = (c.q - a.q) / (2 * dt_s);
  vd.tail(n) = (c.q - 2 * b.q + a.q) / (dt_s * dt_s);
  const Eigen::Vector3d pa = a.X_WB.translation(), pb = b.X_WB.translation(),
                        pc = c.X_WB.translation();
  v.head<3>() = (pc - pa) / (2 * dt_s);
  vd.head<3>() = (pc - 2 * pb + pa) / (dt_s * dt_s);
  // rotation to the next and from the previous sample, in the base frame at b
  const Eigen::Matrix3d& R = b.X_WB.linear();
  const Eigen::Vector3d fwd = logRotation(R.transpose() * c.X_WB.linear());
  const Eigen::Vector3d back = logRotation(a.X_WB.linear().transpose() * R);
  v.segment<3>(3) = (fwd + back) / (2 * dt_s);
  vd.segment<3>(3) = (fwd - back) / (dt_s * dt_s);
}

}  // namespace lag
