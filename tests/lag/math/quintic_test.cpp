#include "lag/math/quintic.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Dense>

namespace lag {
namespace {

constexpr double kTol = 1e-9;

void expectState(const QuinticState& actual, const QuinticState& expected) {
  EXPECT_NEAR(actual.pos, expected.pos, kTol);
  EXPECT_NEAR(actual.vel, expected.vel, kTol);
  EXPECT_NEAR(actual.acc, expected.acc, kTol);
}

TEST(QuinticTest, MeetsBoundaryConditionsAtBothEnds) {
  const QuinticState start{0.12, -0.4, 1.5};
  const QuinticState end{-0.3, 0.7, -2.0};
  const Quintic q(0.35, start, end);
  expectState(q.evaluate(0.0), start);
  expectState(q.evaluate(0.35), end);
}

TEST(QuinticTest, FirstCoefficientsAreEqs5To7) {
  const Quintic q(0.5, {0.2, 0.3, 0.8}, {1.0, 0.0, 0.0});
  EXPECT_DOUBLE_EQ(q.coefficient(1), 0.2);
  EXPECT_DOUBLE_EQ(q.coefficient(2), 0.3);
  EXPECT_DOUBLE_EQ(q.coefficient(3), 0.4);
}

TEST(QuinticTest, RestToRestIsTheMinimumJerkPolynomial) {
  // 10t³ − 15t⁴ + 6t⁵ for a unit move in unit time
  const Quintic q(1.0, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0});
  EXPECT_NEAR(q.coefficient(4), 10.0, 1e-12);
  EXPECT_NEAR(q.coefficient(5), -15.0, 1e-12);
  EXPECT_NEAR(q.coefficient(6), 6.0, 1e-12);
}

TEST(QuinticTest, CoefficientsSolveTheBoundaryLinearSystem) {
  // an independent check of the closed form: solve the 6×6 system for w directly
  const double T = 0.27;
  const QuinticState s{0.05, 0.9, -3.0}, e{0.4, -0.2, 4.0};
  Eigen::Matrix<double, 6, 6> M;
  Eigen::Matrix<double, 6, 1> rhs;
  for (int k = 0; k < 6; ++k) {
    M(0, k) = k == 0 ? 1.0 : 0.0;
    M(1, k) = k == 1 ? 1.0 : 0.0;
    M(2, k) = k == 2 ? 2.0 : 0.0;
    M(3, k) = std::pow(T, k);
    M(4, k) = k >= 1 ? k * std::pow(T, k - 1) : 0.0;
    M(5, k) = k >= 2 ? k * (k - 1) * std::pow(T, k - 2) : 0.0;
  }
  rhs << s.pos, s.vel, s.acc, e.pos, e.vel, e.acc;
  const Eigen::Matrix<double, 6, 1> w = M.fullPivLu().solve(rhs);
  const Quintic q(T, s, e);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(q.coefficient(k + 1), w(k), 1e-9 * (1 + std::abs(w(k))));
}

TEST(QuinticTest, JerkIsTheDerivativeOfAcceleration) {
  const Quintic q(0.4, {0.0, 0.1, 0.2}, {0.3, -0.1, 0.5});
  const double h = 1e-6;
  for (double t : {0.05, 0.2, 0.33}) {
    const double fd = (q.evaluate(t + h).acc - q.evaluate(t - h).acc) / (2 * h);
    EXPECT_NEAR(q.jerk(t), fd, 1e-5 * (1 + std::abs(fd)));
  }
}

TEST(QuinticTest, RejectsNonPositiveDuration) {
  EXPECT_THROW(Quintic(0.0, {}, {}), std::invalid_argument);
}

TEST(TwoZoneQuinticTest, IsC2ContinuousAtHalfTime) {
  const double T = 0.6;
  const TwoZoneQuintic p(T, {0.0, 0.0, 0.0}, {0.5, 1.2, -0.7}, {0.9, 0.0, 0.0});
  const QuinticState end_of_climb = p.zone(1).evaluate(T / 2);
  const QuinticState start_of_landing = p.zone(2).evaluate(0.0);
  expectState(end_of_climb, start_of_landing);
  expectState(p.evaluate(T / 2), {0.5, 1.2, -0.7});
  // just before and at T/2 the curve agrees to first order
  const QuinticState before = p.evaluate(T / 2 - 1e-9);
  EXPECT_NEAR(before.pos, 0.5, 1e-8);
  EXPECT_NEAR(before.vel, 1.2, 1e-7);
}

}  // namespace
}  // namespace lag
