// lag's Lagrangian dynamics (M = Σ Jᵢᵀ Gᵢ Jᵢ, Newton-Euler C·v + N) against MuJoCo's
// mj_fullM and mj_rne, against a Christoffel form built from ∂M/∂q, and N against ∂V/∂q.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "app/world/lag_model_adapter.hpp"
#include "lag/model/dynamics.hpp"
#include "lag/model/kinematic_tree.hpp"
#include "tests/lag/mujoco_models.hpp"

namespace rh1 {
namespace {

using testing::randomConfiguration;
using testing::randomVector;
using testing::relativeError;

constexpr double kRelTol = 1e-8;

struct Mj {
  ModelPtr model;
  DataPtr data;
  std::unique_ptr<LagModel> lag;
};

Mj load(bool floating) {
  Mj mj;
  mj.model = floating ? testing::loadFloatingRh1() : testing::loadFixedBaseRh1();
  mj.data = makeData(mj.model.get());
  mj.lag = std::make_unique<LagModel>(buildLagModel(mj.model.get(), "rh1.xml"));
  return mj;
}

// MuJoCo's M (armature included) and qfrc_bias = C·v + N at (c, v)
void mujocoDynamics(Mj& mj, const lag::Configuration& c, const Eigen::VectorXd& v,
                    Eigen::MatrixXd& M, Eigen::VectorXd& bias) {
  const mjModel* m = mj.model.get();
  mjData* d = mj.data.get();
  writeQpos(*mj.lag, c, d->qpos);
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = v[i];
  mj_forward(m, d);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> full(m->nv, m->nv);
  mj_fullM(m, full.data(), d->qM);
  M = full;
  bias = Eigen::Map<const Eigen::VectorXd>(d->qfrc_bias, m->nv);
}

void expectMatchesMujoco(bool floating) {
  Mj mj = load(floating);
  const lag::KinematicTree& tree = mj.lag->tree;
  ASSERT_EQ(tree.floating(), floating);
  ASSERT_EQ(tree.nv(), mj.model->nv);
  std::mt19937 rng(floating ? 11 : 12);
  lag::TreeKinematics kin;
  lag::DynamicsWorkspace ws;
  Eigen::MatrixXd M, M_mj;
  Eigen::VectorXd bias, bias_mj;
  for (int trial = 0; trial < 30; ++trial) {
    const lag::Configuration c = randomConfiguration(tree, rng);
    const Eigen::VectorXd v = randomVector(tree.nv(), 3.0, rng);  // [rad/s], [m/s]
    lag::forwardKinematics(tree, c, kin);
    lag::massMatrix(tree, kin, ws, M);
    lag::biasForces(tree, kin, v, ws, bias);
    mujocoDynamics(mj, c, v, M_mj, bias_mj);
    EXPECT_LT(relativeError(M, M_mj), kRelTol) << "trial " << trial;
    EXPECT_LT(relativeError(bias, bias_mj), kRelTol) << "trial " << trial;
  }
}

TEST(LagDynamics, FixedBaseMassMatrixAndBiasMatchMujoco) {
  expectMatchesMujoco(false);
}
TEST(LagDynamics, FloatingBaseMassMatrixAndBiasMatchMujoco) {
  expectMatchesMujoco(true);
}

TEST(LagDynamics, InverseDynamicsIsMassTimesAccelerationPlusBias) {
  for (const bool floating : {false, true}) {
    Mj mj = load(floating);
    const lag::KinematicTree& tree = mj.lag->tree;
    std::mt19937 rng(13);
    lag::TreeKinematics kin;
    lag::DynamicsWorkspace ws;
    Eigen::MatrixXd M;
    Eigen::VectorXd tau, bias;
    for (int trial = 0; trial < 10; ++trial) {
      const lag::Configuration c = randomConfiguration(tree, rng);
      const Eigen::VectorXd v = randomVector(tree.nv(), 3.0, rng);
      const Eigen::VectorXd vd = randomVector(tree.nv(), 20.0, rng);
      lag::forwardKinematics(tree, c, kin);
      lag::massMatrix(tree, kin, ws, M);
      lag::biasForces(tree, kin, v, ws, bias);
      lag::inverseDynamics(tree, kin, v, vd, ws, tau);
      EXPECT_LT(relativeError(tau, M * vd + bias), 1e-12) << (floating ? "floating" : "fixed");
    }
  }
}

// ∂M/∂q_k of a fixed-base tree, from the body Jacobians' derivatives
// ∂J_{b,a}/∂q_k = ad_{J_{b,a}} J_{b,k} for joint k below joint a on the body's path, else 0.
std::vector<Eigen::MatrixXd> massMatrixDerivatives(const lag::KinematicTree& tree,
                                                   const lag::TreeKinematics& kin) {
  const int n = tree.numJoints();
  std::vector<Eigen::MatrixXd> dM(static_cast<size_t>(n), Eigen::MatrixXd::Zero(n, n));
  for (int i = 1; i < tree.numBodies(); ++i) {
    std::vector<int> path;  // joints from the base down to body i
    for (int b = i; b > 0; b = tree.body(b).parent)
      if (tree.body(b).joint >= 0) path.insert(path.begin(), tree.body(b).joint);
    const int k = static_cast<int>(path.size());
    const Eigen::Isometry3d X_LW = kin.X_WL[i].inverse();
    lag::Jacobian J(6, k);
    for (int a = 0; a < k; ++a) J.col(a) = lag::transformTwist(X_LW, kin.S_W[path[a]]);
    const lag::Matrix6d G = tree.body(i).inertia.matrix();
    for (int c = 0; c < k; ++c) {
      lag::Jacobian dJ = lag::Jacobian::Zero(6, k);
      for (int a = 0; a < c; ++a) dJ.col(a) = lag::lieBracket(J.col(a), J.col(c));
      const Eigen::MatrixXd d = dJ.transpose() * G * J + J.transpose() * G * dJ;
      for (int r = 0; r < k; ++r)
        for (int s = 0; s < k; ++s) dM[path[c]](path[r], path[s]) += d(r, s);
    }
  }
  return dM;
}

TEST(LagDynamics, NewtonEulerCoriolisEqualsChristoffelForm) {
  Mj mj = load(false);
  const lag::KinematicTree& tree = mj.lag->tree;
  const int n = tree.numJoints();
  std::mt19937 rng(14);
  lag::TreeKinematics kin, kp, km;
  lag::DynamicsWorkspace ws;
  const double h = std::cbrt(std::numeric_limits<double>::epsilon());
  for (int trial = 0; trial < 5; ++trial) {
    const lag::Configuration c = randomConfiguration(tree, rng);
    const Eigen::VectorXd v = randomVector(n, 3.0, rng);
    lag::forwardKinematics(tree, c, kin);
    const std::vector<Eigen::MatrixXd> dM = massMatrixDerivatives(tree, kin);

    // the analytic ∂M/∂q against central differences of massMatrix
    for (int k = 0; k < n; k += 4) {
      lag::Configuration cp = c, cm = c;
      cp.q[k] += h;
      cm.q[k] -= h;
      Eigen::MatrixXd Mp, Mm;
      lag::forwardKinematics(tree, cp, kp);
      lag::forwardKinematics(tree, cm, km);
      lag::massMatrix(tree, kp, ws, Mp);
      lag::massMatrix(tree, km, ws, Mm);
      EXPECT_LT(relativeError((Mp - Mm) / (2 * h), dM[k]),
                std::sqrt(std::numeric_limits<double>::epsilon()))
          << "joint " << k;
    }

    // C(q, q̇)q̇ with Christoffel symbols: c_i = Σ_jk (∂M_ij/∂q_k − ½ ∂M_jk/∂q_i) q̇_j q̇_k
    Eigen::MatrixXd Mdot = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd half_grad(n);
    for (int k = 0; k < n; ++k) {
      Mdot += dM[k] * v[k];
      half_grad[k] = 0.5 * v.dot(dM[k] * v);
    }
    const Eigen::VectorXd christoffel = Mdot * v - half_grad;

    Eigen::VectorXd bias, gravity;
    lag::biasForces(tree, kin, v, ws, bias);
    lag::gravityForces(tree, kin, ws, gravity);
    EXPECT_LT(relativeError(bias - gravity, christoffel), 1e-10) << "trial " << trial;
    EXPECT_GT(christoffel.norm(), 1.0);  // the velocity terms are not negligible here
  }
}

TEST(LagDynamics, GravityIsTheGradientOfThePotential) {
  // eq. 24: N = ∂V/∂θ with V = Σ m g h (eq. 20)
  Mj mj = load(false);
  const lag::KinematicTree& tree = mj.lag->tree;
  std::mt19937 rng(15);
  lag::TreeKinematics kin, kp, km;
  lag::DynamicsWorkspace ws;
  const double h = std::cbrt(std::numeric_limits<double>::epsilon());
  const lag::Configuration c = randomConfiguration(tree, rng);
  lag::forwardKinematics(tree, c, kin);
  Eigen::VectorXd N;
  lag::gravityForces(tree, kin, ws, N);
  for (int k = 0; k < tree.numJoints(); ++k) {
    lag::Configuration cp = c, cm = c;
    cp.q[k] += h;
    cm.q[k] -= h;
    lag::forwardKinematics(tree, cp, kp);
    lag::forwardKinematics(tree, cm, km);
    const double dV = (lag::potentialEnergy(tree, kp) - lag::potentialEnergy(tree, km)) / (2 * h);
    EXPECT_NEAR(N[k], dV, std::sqrt(std::numeric_limits<double>::epsilon()) * (1 + std::abs(dV)))
        << tree.joint(k).name;
  }
}

}  // namespace
}  // namespace rh1
