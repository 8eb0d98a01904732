// The pelvis's lean into slopes: the profile's levels and timing, the planner's samples (off
// by default, following the ground when asked) and the stabilizer holding the planned lean.
#include "lag/gait/torso_lean.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "lag/control/dcm_stabilizer.hpp"
#include "lag/footsteps/footsteps.hpp"
#include "lag/planning/gait_planner.hpp"

namespace lag {
namespace {

constexpr double kDeg = kPi / 180.0;

// flat, three steps onto and along a 10° ramp (pitch −10°: toe up), two back onto flat ground,
// a closing step
std::vector<StepParams> rampSteps() {
  const double a = 10 * kDeg;
  std::vector<StepParams> steps;
  steps.push_back({0.09, 0.18, 0.0, 0.0, 0.0});
  for (int i = 0; i < 3; ++i) steps.push_back({0.09, 0.18, 0.09 * std::tan(a), 0.0, -a});
  steps.push_back({0.09, 0.18, 0.0, 0.0, 0.0});
  steps.push_back({0.09, 0.18, 0.0, 0.0, 0.0});
  steps.push_back({0.0, 0.18, 0.0, 0.0, 0.0});
  return steps;
}

WalkRequest rampWalk() {
  WalkRequest walk;
  walk.left0.p_W = {0.0, 0.09, 0.0};
  walk.right0.p_W = {0.0, -0.09, 0.0};
  walk.p_W_com0 = {0.0, 0.0, 0.72};
  walk.steps = rampSteps();
  return walk;
}

TEST(TorsoLean, PitchForwardUphillAndBackDownhill) {
  const TorsoLean lean{1.2, 0.5};
  EXPECT_NEAR(lean.pitchFor(10 * kDeg), 12 * kDeg, 1e-12);
  EXPECT_NEAR(lean.pitchFor(-10 * kDeg), -5 * kDeg, 1e-12);
  EXPECT_EQ(TorsoLean{}.pitchFor(10 * kDeg), 0.0);
  FootPose toe_up;
  toe_up.rpy.y() = -10 * kDeg;
  EXPECT_NEAR(slopeUnder(toe_up), 10 * kDeg, 1e-15);
}

TEST(TorsoLean, LeansWhileEitherFootStandsOnTheSlope) {
  const WalkRequest walk = rampWalk();
  const std::vector<Footstep> feet =
      planFootsteps(walk.left0, walk.right0, walk.first_swing, walk.steps);
  const int n = static_cast<int>(walk.steps.size());
  const GaitSchedule schedule(0.8, 0.1, n);
  const SupportProfile pitch = torsoLeanProfile(feet, schedule, TorsoLean{1.0, 0.0});

  // at mid single support of step k the level of double support k − 1 holds: feet[k - 1]
  // and feet[k] are the feet down after step k − 1 landed
  for (int k = 1; k <= n; ++k) {
    const double t = schedule.startDuration() + (k - 1) * schedule.stepTime() +
                     0.5 * schedule.singleSupportTime();
    const bool on_slope = feet[k - 1].pose.rpy.y() != 0 || feet[k].pose.rpy.y() != 0;
    EXPECT_NEAR(pitch.at(t).pos, on_slope ? 10 * kDeg : 0.0, 1e-12) << "step " << k;
    EXPECT_NEAR(pitch.at(t).vel, 0.0, 1e-12) << "step " << k;
  }
  // upright at the start and at the end, and never beyond the slope
  EXPECT_EQ(pitch.at(0.0).pos, 0.0);
  EXPECT_NEAR(pitch.at(schedule.endBegin() + 1.0).pos, 0.0, 1e-12);
  double max_step = 0.0, prev = pitch.at(0.0).pos;
  for (double t = 0.0; t < schedule.endBegin() + 1.0; t += 1e-3) {
    const double p = pitch.at(t).pos;
    EXPECT_LE(p, 10 * kDeg + 1e-12);
    EXPECT_GE(p, -1e-12);
    max_step = std::max(max_step, std::abs(p - prev));
    prev = p;
  }
  // smooth: 10° over one 0.8 s step peaks at 15/8 · Δ/T per second
  EXPECT_LT(max_step, 1.9 * 10 * kDeg / 0.8 * 1e-3);
}

// two flat steps, then tread at a time up two 10 cm stairs (lead onto the tread above, trail
// beside it), a closing step
std::vector<StepParams> stairSteps() {
  return {{0.1, 0.18, 0.0, 0.0, 0.0},   {0.0, 0.18, 0.0, 0.0, 0.0},   {0.265, 0.18, 0.1, 0.0, 0.0},
          {0.035, 0.18, 0.0, 0.0, 0.0}, {0.265, 0.18, 0.1, 0.0, 0.0}, {0.035, 0.18, 0.0, 0.0, 0.0},
          {0.0, 0.18, 0.0, 0.0, 0.0}};
}

TEST(TorsoLean, LeansOnStairsOnlyWhileTheFeetStandOnTwoLevels) {
  WalkRequest walk = rampWalk();
  walk.steps = stairSteps();
  const std::vector<Footstep> feet =
      planFootsteps(walk.left0, walk.right0, walk.first_swing, walk.steps);
  const int n = static_cast<int>(walk.steps.size());
  const GaitSchedule schedule(1.2, 0.2, n);
  const SupportProfile pitch = torsoLeanProfile(feet, schedule, TorsoLean{1.0, 1.0, 8 * kDeg});
  int leaning = 0;
  for (int k = 1; k <= n; ++k) {
    const double t = schedule.startDuration() + (k - 1) * schedule.stepTime() +
                     0.5 * schedule.singleSupportTime();
    const bool two_levels = std::abs(feet[k].pose.p_W.z() - feet[k - 1].pose.p_W.z()) > 0.05;
    EXPECT_NEAR(pitch.at(t).pos, two_levels ? 8 * kDeg : 0.0, 1e-12) << "step " << k;
    leaning += two_levels;
  }
  EXPECT_EQ(leaning, 2);  // after each lead step, until the trailing foot has come up
  // a ramp's feet stand on two heights too, but on a slope: its own lean, not the stairs'
  const std::vector<Footstep> ramp_feet =
      planFootsteps(walk.left0, walk.right0, walk.first_swing, rampSteps());
  const GaitSchedule ramp_schedule(0.8, 0.1, static_cast<int>(rampSteps().size()));
  const SupportProfile ramp = torsoLeanProfile(ramp_feet, ramp_schedule, TorsoLean{0, 0, 8 * kDeg});
  for (double t = 0.0; t < ramp_schedule.endBegin(); t += 0.01) ASSERT_EQ(ramp.at(t).pos, 0.0);
}

TEST(TorsoLean, NeedsOneFootstepPerStepPlusTwo) {
  const GaitSchedule schedule(0.8, 0.1, 3);
  EXPECT_THROW(torsoLeanProfile(std::vector<Footstep>(4), schedule, TorsoLean{}),
               std::invalid_argument);
}

TEST(TorsoLean, PlannerKeepsThePelvisUprightUnlessAsked) {
  GaitPlanner upright(GaitParams{}, rampWalk());
  while (!upright.finished()) ASSERT_EQ(upright.step().pelvis_pitch_rad, 0.0);

  GaitParams params;
  params.torso_lean.up = 1.2;
  GaitPlanner leaning(params, rampWalk());
  double max_pitch = 0.0;
  while (!leaning.finished()) max_pitch = std::max(max_pitch, leaning.step().pelvis_pitch_rad);
  EXPECT_NEAR(max_pitch, 12 * kDeg, 1e-9);
}

TEST(TorsoLean, StabilizerHoldsThePlannedLeanNotUpright) {
  const StabilizerGains gains;
  FootPose left, right;
  left.p_W = {0.0, 0.09, 0.0};
  right.p_W = {0.0, -0.09, 0.0};
  const Eigen::Vector3d c(0.0, 0.0, 0.72), v = Eigen::Vector3d::Zero();
  const double heading = 0.3, lean = 8 * kDeg;
  const Eigen::Matrix3d R_leaning =
      rotationZ(heading) * Eigen::AngleAxisd(lean, Eigen::Vector3d::UnitY()).toRotationMatrix();
  auto correction = [&](double pitch_ref) {
    return stabilize(gains, 3.7, c, v, c, v, Eigen::Vector2d::Zero(), left, right,
                     SupportPhase::kDouble, 250.0, 250.0, R_leaning, heading, pitch_ref)
        .R_correction;
  };
  // the torso at the planned lean: nothing to correct
  EXPECT_LT((correction(lean) - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  // planned upright: the lean is a tilt, turned back by 0.8 of it (within the 0.15 rad clamp)
  const Eigen::AngleAxisd back(correction(0.0));
  EXPECT_NEAR(back.angle(), 0.8 * lean, 1e-9);
  EXPECT_LT((back.axis() + rotationZ(heading).col(1)).norm(), 1e-9);  // about −y of the heading
}

}  // namespace
}  // namespace lag
