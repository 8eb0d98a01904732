// The ankle torques a stance sole bears: closed-form statics of the foot, checked by
// recomputing the centre of pressure from the bound torques.
#include "lag/control/sole_bearing.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/Geometry>

namespace lag {
namespace {

// the centre of pressure (foot frame, on the sole plane) of the ground's force when the leg
// applies force f and torques (roll τx, pitch τy) to the foot, from the foot's statics
Eigen::Vector2d centreOfPressure(const SoleGeometry& sole, const Eigen::Vector3d& f, double tau_x,
                                 double tau_y, const Eigen::Vector3d& g) {
  const Eigen::Vector3d W = sole.foot_mass_kg * g;
  const Eigen::Vector3d F = -f - W;
  // moments about the ankle: τ + c × F + r × W = 0, solved for c = (cx, cy, -h)
  const Eigen::Vector3d m = Eigen::Vector3d(tau_x, tau_y, 0) + sole.foot_com_F.cross(W);
  const double h = sole.ankle_height_m;
  return {(m.y() - h * F.x()) / F.z(), -(m.x() + h * F.y()) / F.z()};
}

TEST(SoleBearing, LevelFootUnderItsLoadBearsTorqueUpToItsEdgesLessTheMargin) {
  const SoleGeometry sole;
  const Eigen::Vector3d g(0, 0, -9.81);
  const Eigen::Vector3d leg_push(0, 0, -460);  // the leg presses the foot down
  const double margin = 0.01;
  const AnkleTorqueBounds b = soleBearingBounds(sole, leg_push, g, margin);
  const double fz = 460 + sole.foot_mass_kg * 9.81;
  const double weight_moment = sole.foot_com_F.x() * sole.foot_mass_kg * 9.81;
  EXPECT_NEAR(b.pitch_lo, -fz * (0.065 - margin) - weight_moment, 1e-9);
  EXPECT_NEAR(b.pitch_hi, fz * (0.155 - margin) - weight_moment, 1e-9);
  EXPECT_NEAR(b.roll_lo, -fz * (0.065 - margin), 1e-9);
  EXPECT_NEAR(b.roll_hi, fz * (0.065 - margin), 1e-9);
  // at the bounds the centre of pressure is on the shrunk sole's edges
  EXPECT_NEAR(centreOfPressure(sole, leg_push, 0, b.pitch_lo, g).x(), -0.065 + margin, 1e-12);
  EXPECT_NEAR(centreOfPressure(sole, leg_push, 0, b.pitch_hi, g).x(), 0.155 - margin, 1e-12);
  EXPECT_NEAR(centreOfPressure(sole, leg_push, b.roll_hi, 0, g).y(), -(0.065 - margin), 1e-12);
}

TEST(SoleBearing, ShearAtTheSoleMovesTheBoundsByItsMomentAboutTheAnkle) {
  // on a 5° upslope the ground pushes the foot up the slope (+x): the same ankle torque puts
  // the centre of pressure further back, so the heel bound needs more toe-down torque
  const SoleGeometry sole;
  const double a = 5.0 * 3.14159265358979 / 180;
  const Eigen::Vector3d g(-9.81 * std::sin(a), 0.0, -9.81 * std::cos(a));  // foot frame
  const Eigen::Vector3d leg_push(-43.0, 12.0, -460.0);
  const double margin = 0.008;
  const AnkleTorqueBounds b = soleBearingBounds(sole, leg_push, g, margin);
  const AnkleTorqueBounds level = soleBearingBounds(sole, {0, 0, -460}, {0, 0, -9.81}, margin);
  EXPECT_GT(b.pitch_lo, level.pitch_lo + 3.0);  // h·Fx = 0.11 × ~45 N
  for (double tau_y : {b.pitch_lo, b.pitch_hi})
    for (double tau_x : {b.roll_lo, b.roll_hi}) {
      const Eigen::Vector2d c = centreOfPressure(sole, leg_push, tau_x, tau_y, g);
      EXPECT_NEAR(std::abs(c.y()), 0.065 - margin, 1e-12);
      EXPECT_TRUE(std::abs(c.x() - (-0.065 + margin)) < 1e-12 ||
                  std::abs(c.x() - (0.155 - margin)) < 1e-12)
          << c.x();
    }
}

TEST(SoleBearing, AnUnloadedSoleBearsNoTorqueBeyondItsOwnWeight) {
  const SoleGeometry sole;
  const AnkleTorqueBounds b =
      soleBearingBounds(sole, Eigen::Vector3d(0, 0, 30.0), Eigen::Vector3d(0, 0, -9.81), 0.01);
  EXPECT_EQ(b.pitch_lo, b.pitch_hi);
  EXPECT_EQ(b.roll_lo, b.roll_hi);
}

}  // namespace
}  // namespace lag
