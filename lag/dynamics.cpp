#include "lag/dynamics.hpp"

#include <stdexcept>

namespace lag {
namespace {

void checkSize(const KinematicTree& tree, const TreeKinematics& kin) {
  if (static_cast<int>(kin.X_WL.size()) != tree.numBodies())
    throw std::invalid_argument("dynamics: run forwardKinematics on this tree first");
}

}  // namespace

void massMatrix(const KinematicTree& tree, const TreeKinematics& kin, DynamicsWorkspace& ws,
                Eigen::MatrixXd& M) {
  checkSize(tree, kin);
  const int nv = tree.nv();
  M.setZero(nv, nv);
  for (int i = 0; i < tree.numBodies(); ++i) {
    const Body& body = tree.body(i);
    if (body.inertia.mass <= 0 && body.inertia.I_C.isZero()) continue;

    // the body Jacobian's nonzero columns: the base's six, then the joints above the body
    ws.cols.clear();
    for (int c = 0; c < tree.baseDofs(); ++c) ws.cols.push_back(c);
    for (int b = i; b > 0; b = tree.body(b).parent)
      if (tree.body(b).joint >= 0) ws.cols.push_back(tree.dof(tree.body(b).joint));
    const int k = static_cast<int>(ws.cols.size());
    if (k == 0) continue;
    ws.J.resize(6, k);
    ws.GJ.resize(6, k);

    // world spatial columns carried into the body frame: J_i = Ad_{X_LW} J_s
    const Eigen::Isometry3d X_LW = kin.X_WL[static_cast<size_t>(i)].inverse();
    int c = 0;
    if (tree.floating()) {
      const Eigen::Matrix3d& R_WB = kin.X_WB.linear();
      const Eigen::Matrix3d P = skew(kin.X_WB.translation()) * R_WB;
      for (int a = 0; a < 3; ++a, ++c) {
        Vector6d S;
        S << Eigen::Vector3d::Zero(), Eigen::Vector3d::Unit(a);
        ws.J.col(c) = transformTwist(X_LW, S);
      }
      for (int a = 0; a < 3; ++a, ++c) {
        Vector6d S;
        S << R_WB.col(a), P.col(a);
        ws.J.col(c) = transformTwist(X_LW, S);
      }
    }
    for (int b = i; b > 0; b = tree.body(b).parent) {
      const int j = tree.body(b).joint;
      if (j >= 0) ws.J.col(c++) = transformTwist(X_LW, kin.S_W[static_cast<size_t>(j)]);
    }

    // eq. 23, one body's share
    for (int col = 0; col < k; ++col) ws.GJ.col(col) = body.inertia.momentum(ws.J.col(col));
    for (int r = 0; r < k; ++r)
      for (int col = r; col < k; ++col) {
        const double m = ws.J.col(r).dot(ws.GJ.col(col));
        M(ws.cols[static_cast<size_t>(r)], ws.cols[static_cast<size_t>(col)]) += m;
        if (col != r) M(ws.cols[static_cast<size_t>(col)], ws.cols[static_cast<size_t>(r)]) += m;
      }
  }
  for (int j = 0; j < tree.numJoints(); ++j) M(tree.dof(j), tree.dof(j)) += tree.joint(j).armature;
}

void inverseDynamics(const KinematicTree& tree, const TreeKinematics& kin, const Eigen::VectorXd& v,
                     const Eigen::VectorXd& vd, DynamicsWorkspace& ws, Eigen::VectorXd& tau) {
  checkSize(tree, kin);
  const int nv = tree.nv();
  if (v.size() != nv || vd.size() != nv)
    throw std::invalid_argument("inverseDynamics: v and v̇ need nv = " + std::to_string(nv) +
                                " entries");
  const size_t nb = static_cast<size_t>(tree.numBodies());
  ws.V.resize(nb);
  ws.Vd.resize(nb);
  ws.F.resize(nb);
  tau.resize(nv);

  // base: body twist (ω_B, R_WBᵀ v_W) and its rate; gravity enters as an upward acceleration
  // of the base, so that every body feels it through the forward pass
  const Eigen::Matrix3d& R_WB = kin.X_WB.linear();
  const Eigen::Vector3d g_B = R_WB.transpose() * tree.gravity_W;
  if (tree.floating()) {
    const Eigen::Vector3d w_B = v.segment<3>(3);
    const Eigen::Vector3d v_B = R_WB.transpose() * v.head<3>();
    ws.V[0] << w_B, v_B;
    ws.Vd[0] << vd.segment<3>(3), R_WB.transpose() * vd.head<3>() - w_B.cross(v_B) - g_B;
  } else {
    ws.V[0].setZero();
    ws.Vd[0] << Eigen::Vector3d::Zero(), -g_B;
  }

  // forward pass: twists and their rates, each in its body's frame
  for (size_t i = 1; i < nb; ++i) {
    const Body& b = tree.body(static_cast<int>(i));
    const size_t p = static_cast<size_t>(b.parent);
    ws.V[i] = transformTwistInverse(kin.X_PL[i], ws.V[p]);
    ws.Vd[i] = transformTwistInverse(kin.X_PL[i], ws.Vd[p]);
    if (b.joint >= 0) {
      const double qd = v[tree.dof(b.joint)], qdd = vd[tree.dof(b.joint)];
      ws.V[i] += b.A_L * qd;
      ws.Vd[i] += lieBracket(ws.V[i], b.A_L) * qd + b.A_L * qdd;
    }
  }
  // Newton-Euler of each body: F = G·V̇ − ad_Vᵀ(G·V)
  for (size_t i = 0; i < nb; ++i) {
    const SpatialInertia& I = tree.body(static_cast<int>(i)).inertia;
    ws.F[i] = I.momentum(ws.Vd[i]) - lieBracketDual(ws.V[i], I.momentum(ws.V[i]));
  }
  // backward pass: each body's wrench is what its joint must carry, children included
  for (size_t i = nb - 1; i >= 1; --i) {
    const Body& b = tree.body(static_cast<int>(i));
    if (b.joint >= 0) {
      const int d = tree.dof(b.joint);
      tau[d] = b.A_L.dot(ws.F[i]) + tree.joint(b.joint).armature * vd[d];
    }
    ws.F[static_cast<size_t>(b.parent)] += transformWrench(kin.X_PL[i], ws.F[i]);
  }
  if (tree.floating()) {
    tau.head<3>() = R_WB * ws.F[0].tail<3>();  // world-axes force on the base
    tau.segment<3>(3) = ws.F[0].head<3>();     // base-axes moment about its origin
  }
}

void biasForces(const KinematicTree& tree, const TreeKinematics& kin, const Eigen::VectorXd& v,
                DynamicsWorkspace& ws, Eigen::VectorXd& tau) {
  inverseDynamics(tree, kin, v, Eigen::VectorXd::Zero(tree.nv()), ws, tau);
}

void gravityForces(const KinematicTree& tree, const TreeKinematics& kin, DynamicsWorkspace& ws,
                   Eigen::VectorXd& tau) {
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(tree.nv());
  inverseDynamics(tree, kin, zero, zero, ws, tau);
}

double potentialEnergy(const KinematicTree& tree, const TreeKinematics& kin) {
  double V = 0.0;
  for (int i = 0; i < tree.numBodies(); ++i) {
    const SpatialInertia& I = tree.body(i).inertia;
    V -= I.mass * tree.gravity_W.dot(kin.X_WL[static_cast<size_t>(i)] * I.p_LC);
  }
  return V;
}

}  // namespace lag
