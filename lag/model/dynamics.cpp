#include "lag/model/dynamics.hpp"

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
  ws.body.resize(nb);
  tau.resize(nv);

  // base: body twist (ω_B, R_WBᵀ v_W) and its rate; gravity enters as an upward acceleration
  // of the base, so that every body feels it through the forward pass
  const Eigen::Vector3d g_B = rotateBack(kin.X_WB, tree.gravity_W);
  DynamicsWorkspace::BodyState& base = ws.body[0];
  if (tree.floating()) {
    base.w = v.segment<3>(3);
    base.v = rotateBack(kin.X_WB, v.head<3>());
    base.wd = vd.segment<3>(3);
    base.vd = rotateBack(kin.X_WB, vd.head<3>()) - base.w.cross(base.v) - g_B;
  } else {
    base.w.setZero();
    base.v.setZero();
    base.wd.setZero();
    base.vd = -g_B;
  }

  // forward pass: twists and their rates, each in its body's frame (Ad_{X_PL}⁻¹, then the
  // joint's own twist A and its rate [V, A]·q̇ + A·q̈)
  for (size_t i = 1; i < nb; ++i) {
    const Body& b = tree.body(static_cast<int>(i));
    const Eigen::Isometry3d& X = kin.X_PL[i];
    const Eigen::Vector3d t = X.translation();
    const DynamicsWorkspace::BodyState& P = ws.body[static_cast<size_t>(b.parent)];
    DynamicsWorkspace::BodyState& B = ws.body[i];
    B.w = rotateBack(X, P.w);
    B.v = rotateBack(X, P.v - t.cross(P.w));
    B.wd = rotateBack(X, P.wd);
    B.vd = rotateBack(X, P.vd - t.cross(P.wd));
    if (b.joint >= 0) {
      const double qd = v[tree.dof(b.joint)], qdd = vd[tree.dof(b.joint)];
      const Eigen::Vector3d a_w = b.A_L.head<3>(), a_v = b.A_L.tail<3>();
      B.w += a_w * qd;
      B.v += a_v * qd;
      B.wd += B.w.cross(a_w) * qd + a_w * qdd;
      B.vd += (B.w.cross(a_v) + B.v.cross(a_w)) * qd + a_v * qdd;
    }
  }
  // Newton-Euler of each body: F = G·V̇ − ad_Vᵀ(G·V), G·V being the momentum (h_w, h_v)
  for (size_t i = 0; i < nb; ++i) {
    const SpatialInertia& I = tree.body(static_cast<int>(i)).inertia;
    DynamicsWorkspace::BodyState& B = ws.body[i];
    const Eigen::Vector3d h_v = I.mass * (B.v + B.w.cross(I.p_LC));
    const Eigen::Vector3d h_w = matVec(I.I_C, B.w) + I.p_LC.cross(h_v);
    const Eigen::Vector3d hd_v = I.mass * (B.vd + B.wd.cross(I.p_LC));
    const Eigen::Vector3d hd_w = matVec(I.I_C, B.wd) + I.p_LC.cross(hd_v);
    B.m = hd_w + B.w.cross(h_w) + B.v.cross(h_v);
    B.f = hd_v + B.w.cross(h_v);
  }
  // backward pass: each body's wrench is what its joint must carry, children included
  for (size_t i = nb - 1; i >= 1; --i) {
    const Body& b = tree.body(static_cast<int>(i));
    const DynamicsWorkspace::BodyState& B = ws.body[i];
    if (b.joint >= 0) {
      const int d = tree.dof(b.joint);
      tau[d] = b.A_L.head<3>().dot(B.m) + b.A_L.tail<3>().dot(B.f) +
               tree.joint(b.joint).armature * vd[d];
    }
    // the wrench carried into the parent's frame: Ad_{X_PL}⁻ᵀ
    const Eigen::Isometry3d& X = kin.X_PL[i];
    DynamicsWorkspace::BodyState& P = ws.body[static_cast<size_t>(b.parent)];
    const Eigen::Vector3d f_P = rotate(X, B.f);
    P.f += f_P;
    P.m += rotate(X, B.m) + X.translation().cross(f_P);
  }
  if (tree.floating()) {
    tau.head<3>() = rotate(kin.X_WB, base.f);  // world-axes force on the base
    tau.segment<3>(3) = base.m;                // base-axes moment about its origin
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
