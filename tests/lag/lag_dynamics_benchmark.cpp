// Per-call cost of lag's kinematics and dynamics on the Rh-1 (27 DOF): what the 1 kHz
// controller pays each tick. Run by hand, not by ctest.
#include <benchmark/benchmark.h>

#include <random>

#include "app/world/lag_model_adapter.hpp"
#include "app/world/robot_model.hpp"
#include "lag/control/base_estimator.hpp"
#include "lag/model/dynamics.hpp"
#include "lag/model/leg_ik.hpp"
#include "lag/whole_body/support_torques.hpp"
#include "lag/whole_body/whole_body_reference.hpp"
#include "tests/lag/mujoco_models.hpp"

namespace {

using Rh1 = rh1::testing::FloatingRh1;

const Rh1& rh1Model() {
  static const Rh1 m;
  return m;
}

// home, and home with every joint 0.01 rad off: alternating the two, each call recomputes every
// joint's exponential, as each control tick does
const lag::Configuration& configuration(long k) {
  static const lag::Configuration moved = [] {
    lag::Configuration c = rh1Model().home;
    c.q.array() += 0.01;
    return c;
  }();
  return k % 2 ? moved : rh1Model().home;
}

void BM_ForwardKinematics(benchmark::State& state) {
  const Rh1& m = rh1Model();
  lag::TreeKinematics kin;
  long k = 0;
  for (auto _ : state) {
    lag::forwardKinematics(m.lag.tree, configuration(k++), kin, state.range(0) != 0);
    benchmark::DoNotOptimize(kin.X_WL.back());
  }
}
BENCHMARK(BM_ForwardKinematics)->Arg(0)->Arg(1)->ArgName("with_screws");

void BM_LegIk(benchmark::State& state) {
  const Rh1& m = rh1Model();
  const lag::LegChain leg = lag::LegChain::fromTree(m.lag.tree, lag::legJointNames("l_"), "l_sole");
  lag::TreeKinematics kin;
  lag::forwardKinematics(m.lag.tree, m.home, kin);
  const Eigen::Isometry3d X_WS = lag::framePose(kin, leg.sole);
  for (auto _ : state) {
    lag::LegIkResult ik = lag::solveLegIk(m.lag.tree, leg, m.home.X_WB, X_WS);
    benchmark::DoNotOptimize(ik);
  }
}
BENCHMARK(BM_LegIk);

void BM_MassMatrix(benchmark::State& state) {
  const Rh1& m = rh1Model();
  lag::TreeKinematics kin;
  lag::DynamicsWorkspace ws;
  Eigen::MatrixXd M;
  lag::forwardKinematics(m.lag.tree, m.home, kin);
  for (auto _ : state) {
    lag::massMatrix(m.lag.tree, kin, ws, M);
    benchmark::DoNotOptimize(M.data());
  }
}
BENCHMARK(BM_MassMatrix);

void BM_InverseDynamics(benchmark::State& state) {
  const Rh1& m = rh1Model();
  std::mt19937 rng(1);
  const Eigen::VectorXd v = rh1::testing::randomVector(m.lag.tree.nv(), 1.0, rng);
  const Eigen::VectorXd vd = rh1::testing::randomVector(m.lag.tree.nv(), 1.0, rng);
  lag::TreeKinematics kin;
  lag::DynamicsWorkspace ws;
  Eigen::VectorXd tau;
  lag::forwardKinematics(m.lag.tree, m.home, kin);
  for (auto _ : state) {
    lag::inverseDynamics(m.lag.tree, kin, v, vd, ws, tau);
    benchmark::DoNotOptimize(tau.data());
  }
}
BENCHMARK(BM_InverseDynamics);

// the controller's per-tick feed-forward: FK + Newton-Euler + contact split + foot Jacobians
void BM_FeedForwardTorques(benchmark::State& state) {
  const Rh1& m = rh1Model();
  const lag::FootSites feet = lag::FootSites::fromTree(m.lag.tree);
  std::mt19937 rng(2);
  const Eigen::VectorXd v = rh1::testing::randomVector(m.lag.tree.nv(), 1.0, rng);
  const Eigen::VectorXd vd = rh1::testing::randomVector(m.lag.tree.nv(), 1.0, rng);
  const lag::SupportPhase phase =
      state.range(0) ? lag::SupportPhase::kDouble : lag::SupportPhase::kLeft;
  lag::SupportWorkspace ws;
  lag::SupportDynamics out;
  long k = 0;
  for (auto _ : state) {
    lag::feedForwardTorques(m.lag.tree, feet, configuration(k++), v, vd, phase, ws, out);
    benchmark::DoNotOptimize(out.tau.data());
  }
}
BENCHMARK(BM_FeedForwardTorques)->Arg(0)->Arg(1)->ArgName("double_support");

// one whole-body reference per tick: the COM target moving 0.5 mm per call, as in walking
void BM_WholeBodyReference(benchmark::State& state) {
  const Rh1& m = rh1Model();
  lag::WholeBodyParams params;
  params.q_nominal = m.home.q;
  lag::WholeBodyReferenceSolver solver(m.lag.tree, lag::WholeBodyLayout::fromTree(m.lag.tree),
                                       params);
  lag::FootPose left, right;
  left.p_W = {0.045, 0.09, 0.0};
  right.p_W = {0.045, -0.09, 0.0};
  double y = 0.0, dy = 0.0005;
  for (auto _ : state) {
    if (std::abs(y) > 0.05) dy = -dy;
    y += dy;
    lag::WholeBodyReference ref = solver.solve({0.0165, y, 0.74}, left, right);
    benchmark::DoNotOptimize(ref);
  }
}
BENCHMARK(BM_WholeBodyReference);

// the controller's per-tick state estimate: one pass of kinematics on the measured angles
void BM_BaseEstimator(benchmark::State& state) {
  const Rh1& m = rh1Model();
  const lag::FootSites feet = lag::FootSites::fromTree(m.lag.tree);
  lag::BaseEstimator estimator(m.lag.tree, m.lag.tree.requireBody("torso"), feet.left, feet.right,
                               0.001);
  lag::FootPose left, right;
  left.p_W = {0.045, 0.09, 0.0};
  right.p_W = {0.045, -0.09, 0.0};
  long k = 0;
  for (auto _ : state) {
    const lag::BaseEstimate& est = estimator.update(
        configuration(k++).q, Eigen::Matrix3d::Identity(), left, right, lag::SupportPhase::kDouble);
    benchmark::DoNotOptimize(est.p_W_com);
  }
}
BENCHMARK(BM_BaseEstimator);

}  // namespace

BENCHMARK_MAIN();
