#include "lag/planning/preview_control.hpp"

#include <algorithm>
#include <cmath>
#include <vector>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "lag/math/riccati.hpp"

namespace lag {
namespace {

void expectRelative(double actual, double expected, double rel) {
  EXPECT_NEAR(actual, expected, rel * std::abs(expected));
}

// jrl-walkgen's tests/TestRiccatiEquation: T = 5 ms, Zc = 0.814 m, g = 9.8, Qe = 1, R = 1e-6
class JrlReferenceTest : public ::testing::Test {
 protected:
  const CartTable model{0.005, 0.814, 9.8};
  const PreviewGains gains = computePreviewGains(model, {1.0, 1e-6}, 320);
};

TEST_F(JrlReferenceTest, IntegralAndStateGains) {
  expectRelative(gains.Gi, 618.556, 1e-3);
  expectRelative(gains.Gx(0), 72738.07, 1e-3);
  expectRelative(gains.Gx(1), 21565.61, 1e-3);
  expectRelative(gains.Gx(2), 177.089, 1e-3);
}

TEST_F(JrlReferenceTest, PreviewGains) {
  ASSERT_EQ(gains.Gp.size(), 320);
  const double first[] = {618.556, 777.45, 952.24, 1082.22, 1155.16, 1181.2};
  for (int j = 0; j < 6; ++j) expectRelative(std::abs(gains.Gp(j)), first[j], 1e-3);
  expectRelative(std::abs(gains.Gp(317)), 5.21907, 1e-3);
  expectRelative(std::abs(gains.Gp(318)), 5.1293, 1e-3);
  expectRelative(std::abs(gains.Gp(319)), 5.04108, 1e-3);
  // in the servo form the first preview gain is the integral gain
  EXPECT_NEAR(gains.Gp(0), -gains.Gi, 1e-9 * gains.Gi);
}

TEST(RiccatiTest, ScalarCaseIsTheGoldenRatio) {
  // p = p − p²/(1 + p) + 1  ⇒  p² − p − 1 = 0
  const Eigen::MatrixXd one = Eigen::MatrixXd::Ones(1, 1);
  const RiccatiSolution s = solveDiscreteRiccati(one, one, one, one);
  EXPECT_NEAR(s.P(0, 0), (1.0 + std::sqrt(5.0)) / 2.0, 1e-12);
}

TEST(RiccatiTest, ThrowsWhenNoStabilisingSolutionExists) {
  // an unstable mode the input cannot reach
  Eigen::MatrixXd A(2, 2), B(2, 1);
  A << 2.0, 0.0, 0.0, 0.5;
  B << 0.0, 1.0;
  const Eigen::MatrixXd Q = Eigen::MatrixXd::Identity(2, 2);
  const Eigen::MatrixXd R = Eigen::MatrixXd::Ones(1, 1);
  EXPECT_THROW(solveDiscreteRiccati(A, B, Q, R), std::runtime_error);
}

TEST(PreviewGainsTest, RejectsBadParameters) {
  EXPECT_THROW(computePreviewGains({0.0, 0.8, 9.8}, {}, 10), std::invalid_argument);
  EXPECT_THROW(computePreviewGains({0.005, 0.8, 9.8}, {1.0, 0.0}, 10), std::invalid_argument);
  EXPECT_THROW(computePreviewGains({0.005, 0.8, 9.8}, {}, 0), std::invalid_argument);
}

TEST(PreviewGainsTest, ClosedLoopIsStable) {
  const CartTable model{0.001, 0.72, 9.81};
  const PreviewGains g = computePreviewGains(model, {1.0, 2.5e-5}, 1600);
  // the cart under u(k) = −Gi·(E(k−1) + e(k)) − Gx·x(k), E the error sum: state (E(k−1), x(k))
  const Eigen::Matrix3d A = model.A();
  const Eigen::Vector3d b = model.b();
  const Eigen::RowVector3d c = model.c();
  Eigen::Matrix4d Acl = Eigen::Matrix4d::Zero();
  Acl(0, 0) = 1.0;
  Acl.block<1, 3>(0, 1) = c;
  Acl.block<3, 1>(1, 0) = -b * g.Gi;
  Acl.block<3, 3>(1, 1) = A - b * (g.Gi * c + g.Gx);
  EXPECT_LT(Acl.eigenvalues().cwiseAbs().maxCoeff(), 1.0);
  // and the preview gains fade over the horizon
  EXPECT_LT(std::abs(g.Gp(1599)), 0.02 * g.Gp.cwiseAbs().maxCoeff());
}

class PreviewGainsSweepTest : public ::testing::TestWithParam<double> {};

TEST_P(PreviewGainsSweepTest, RiccatiConvergesAcrossSampleTimes) {
  // R rescaled with the sample time as the planner does (R ∝ 1/T²)
  const double dt = GetParam();
  const CartTable model{dt, 0.72, 9.81};
  const double r = 1e-6 * (0.005 / dt) * (0.005 / dt);
  const int n = static_cast<int>(std::lround(1.6 / dt));
  const PreviewGains g = computePreviewGains(model, {1.0, r}, n);
  EXPECT_GT(g.Gi, 0.0);
  EXPECT_NEAR(g.Gp(0), -g.Gi, 1e-9 * g.Gi);
  EXPECT_LT(std::abs(g.Gp(n - 1)), 0.05 * g.Gp.cwiseAbs().maxCoeff());
}

INSTANTIATE_TEST_SUITE_P(SampleTimes, PreviewGainsSweepTest,
                         ::testing::Values(0.0005, 0.001, 0.002, 0.005, 0.01));

TEST(PreviewControllerTest, StaysAtRestOnAConstantReference) {
  const CartTable model{0.005, 0.814, 9.8};
  PreviewController controller(model, computePreviewGains(model, {1.0, 1e-6}, 320));
  controller.reset({0.3, -0.1});
  const Eigen::VectorXd x_ref = Eigen::VectorXd::Constant(321, 0.3);
  const Eigen::VectorXd y_ref = Eigen::VectorXd::Constant(321, -0.1);
  for (int k = 0; k < 1000; ++k) controller.update(x_ref, y_ref);
  EXPECT_LT((controller.position() - Eigen::Vector2d(0.3, -0.1)).norm(), 1e-12);
  EXPECT_LT(controller.velocity().norm(), 1e-12);
}

TEST(PreviewControllerTest, FollowsAStepOfTheReferenceWithoutOffset) {
  // the ZMP shifts by 10 cm 1 s from now; the COM starts early and ends exactly over it
  const CartTable model{0.005, 0.814, 9.8};
  const int n = 320;
  PreviewController controller(model, computePreviewGains(model, {1.0, 1e-6}, n));
  controller.reset({0.0, 0.0});
  Eigen::VectorXd x_ref(n + 1);
  const Eigen::VectorXd y_ref = Eigen::VectorXd::Zero(n + 1);
  double moved_before_step = 0.0;
  for (int k = 0; k < 1200; ++k) {
    for (int j = 0; j <= n; ++j) x_ref(j) = (k + j) >= 200 ? 0.1 : 0.0;
    controller.update(x_ref, y_ref);
    if (k == 199) moved_before_step = controller.position().x();
  }
  EXPECT_GT(moved_before_step, 0.01);
  EXPECT_NEAR(controller.position().x(), 0.1, 1e-6);
  EXPECT_NEAR(controller.zmp().x(), 0.1, 1e-6);
}

TEST(PreviewControllerTest, RejectsAWindowOfTheWrongLength) {
  const CartTable model{0.005, 0.814, 9.8};
  PreviewController controller(model, computePreviewGains(model, {1.0, 1e-6}, 20));
  EXPECT_THROW(controller.update(Eigen::VectorXd::Zero(20), Eigen::VectorXd::Zero(20)),
               std::invalid_argument);
}

// A walk-like reference: holds, ramps of 20 samples, a refill mid-way (steps replaced), and
// pushes with a declared slope. The window's run-by-run feed-forward and the dense dot product
// of the same samples drive two controllers the same way, to rounding, tick after tick.
TEST(PreviewControllerTest, RunByRunFeedForwardEqualsTheDotProduct) {
  const CartTable model{0.005, 0.814, 9.8};
  const int n = 320;
  const PreviewGains gains = computePreviewGains(model, {1.0, 1e-6}, n);
  PreviewController dense(model, gains), by_runs(model, gains);
  auto zmp = [](long i, double shift) {  // 0.3 m steps every 100 samples, 20-sample ramps
    const long step = i / 100, into = i % 100;
    const double x = 0.3 * static_cast<double>(step) + (into < 20 ? 0.3 * into / 20.0 - 0.3 : 0.0);
    return Eigen::Vector2d(x + shift, (step % 2 ? 0.09 : -0.09) + shift);
  };
  PreviewWindow window(n + 1);
  for (int j = 0; j <= n; ++j) window.set(j, zmp(j, 0.0));
  double shift = 0.0, worst = 0.0;
  for (long k = 0; k < 1500; ++k) {
    if (k == 700) {  // a refill, as when the future steps change
      shift = 0.02;
      for (int j = 0; j <= n; ++j) window.set(j, zmp(k + j, shift));
    }
    Eigen::VectorXd x_ref(n + 1), y_ref(n + 1);  // the same samples, for the dot product
    for (int j = 0; j <= n; ++j) {
      x_ref(j) = zmp(k + j, shift).x();
      y_ref(j) = zmp(k + j, shift).y();
    }
    ASSERT_EQ(window.front(), Eigen::Vector2d(x_ref(0), y_ref(0)));
    dense.update(x_ref, y_ref);
    by_runs.update(window);
    worst = std::max(worst, (dense.position() - by_runs.position()).norm());
    if (k % 3 == 0) {
      window.push(zmp(k + n + 1, shift));
    } else {  // a caller that knows the change
      window.push(zmp(k + n + 1, shift), zmp(k + n + 1, shift) - zmp(k + n, shift));
    }
  }
  EXPECT_LT(worst, 1e-12);  // [m], the COM moved metres
  EXPECT_GT(dense.position().x(), 4.0);
}

TEST(PreviewWindowTest, ChangeSumIsTheWeightedSumOfDifferences) {
  PreviewWindow w(6);
  const double values[] = {1.0, 1.0, 2.0, 2.0, 2.5, 3.0};
  for (int j = 0; j < 6; ++j) w.set(j, Eigen::Vector2d(values[j], -values[j]));
  // w(j) = j: W = 0, 1, 3, 6, 10, 15; differences of samples 1..5: 0, 1, 0, 0.5, 0.5
  const std::vector<double> W = {0, 1, 3, 6, 10, 15};
  EXPECT_DOUBLE_EQ(w.changeSum(W).x(), 2 * 1.0 + 4 * 0.5 + 5 * 0.5);
  EXPECT_DOUBLE_EQ(w.changeSum(W).y(), -(2 * 1.0 + 4 * 0.5 + 5 * 0.5));
  w.push(Eigen::Vector2d(3.0, -3.0));  // now 1, 2, 2, 2.5, 3, 3: changes 1, 0, 0.5, 0.5, 0
  EXPECT_DOUBLE_EQ(w.changeSum(W).x(), 1 * 1.0 + 3 * 0.5 + 4 * 0.5);
  EXPECT_THROW(w.changeSum({0, 1}), std::invalid_argument);
}

}  // namespace
}  // namespace lag
