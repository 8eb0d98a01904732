#include "app/control/stand_controller.hpp"

#include <Eigen/Dense>
#include <vector>

#include "app/world/mujoco_handles.hpp"

namespace rh1 {

Eigen::VectorXd homeGravityTorques(const mjModel* m, const RobotModel& robot) {
  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  DataPtr d = makeData(m);
  mj_resetDataKeyframe(m, d.get(), robot.home_key);
  mj_forward(m, d.get());  // qvel = 0: qfrc_bias is gravity alone

  const int nv = m->nv;
  RowMatrix J(12, nv);
  for (int s = 0; s < 2; ++s) {
    RowMatrix jacp(3, nv), jacr(3, nv);
    mj_jacSite(m, d.get(), jacp.data(), jacr.data(), robot.sole_sites[s]);
    J.middleRows(6 * s, 3) = jacp;
    J.middleRows(6 * s + 3, 3) = jacr;
  }
  const Eigen::Map<const Eigen::VectorXd> bias(d->qfrc_bias, nv);
  const int base = m->jnt_dofadr[m->body_jntadr[robot.root_body]];  // free joint's first dof
  const Eigen::MatrixXd A = J.middleCols(base, 6).transpose();      // 6 x 12
  const Eigen::VectorXd f = A.transpose() * (A * A.transpose()).ldlt().solve(bias.segment(base, 6));
  const Eigen::VectorXd generalized = bias - J.transpose() * f;

  Eigen::VectorXd tau(robot.joints.size());
  for (size_t i = 0; i < robot.joints.size(); ++i) tau[i] = generalized[robot.joints[i].dof_adr];
  return tau;
}

StandController::StandController(const mjModel* m, const RobotModel& robot)
    : gains_(defaultGains(robot)), tau_ff_(homeGravityTorques(m, robot)) {
  const double* key = m->key_qpos + robot.home_key * m->nq;
  reference_.q.resize(robot.joints.size());
  for (size_t i = 0; i < robot.joints.size(); ++i) reference_.q[i] = key[robot.joints[i].qpos_adr];
  reference_.planned_base_xy = {key[0], key[1]};
  // standing still, the ZMP belongs under the centre of mass of the home posture
  DataPtr d = makeData(m);
  mj_resetDataKeyframe(m, d.get(), robot.home_key);
  mj_forward(m, d.get());
  reference_.zmp =
      Eigen::Vector2d(d->subtree_com[3 * robot.root_body], d->subtree_com[3 * robot.root_body + 1]);
}

void StandController::compute(const SensorState& state, Eigen::Ref<Eigen::VectorXd> tau) {
  tau = tau_ff_ + gains_.kp.cwiseProduct(reference_.q - state.q) - gains_.kd.cwiseProduct(state.qd);
}

}  // namespace rh1
