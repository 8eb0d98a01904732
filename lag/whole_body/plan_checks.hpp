// Checks of a planned walk against the robot's physical limits before it is run (paper §II:
// joint angles, angular velocities and torques; and the internal collision of the swing foot
// with the support foot). Limits are data, passed in (app reads them from the MJCF).
#pragma once

#include <array>
#include <functional>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "lag/planning/foothold.hpp"
#include "lag/footsteps/foot_pose.hpp"
#include "lag/planning/gait_planner.hpp"

namespace lag {

struct JointLimits {  // one entry per tree joint
  std::vector<std::string> names;
  Eigen::VectorXd lo, hi;          // [rad]
  Eigen::VectorXd max_speed;       // [rad/s]
  Eigen::VectorXd nominal_torque;  // [N·m]
};

// One tick of the planned motion.
struct PlannedJointSample {
  double t_s = 0.0;     // [s]
  int step = 0;         // the walk's step (Phase::step)
  Eigen::VectorXd q;    // [rad]
  Eigen::VectorXd qd;   // [rad/s]
  Eigen::VectorXd tau;  // [N·m] predicted (supportTorques); empty: not checked
};

struct PlanViolation {
  enum class Kind { kRange, kSpeed, kTorque, kFootClearance, kTerrainClearance };
  PlanViolation() = default;
  PlanViolation(Kind k, int at_step, double t, std::string name, double v, double bound)
      : kind(k), step(at_step), t_s(t), what(std::move(name)), value(v), limit(bound) {}
  Kind kind = Kind::kRange;
  int step = 0;
  double t_s = 0.0;    // [s]
  std::string what;    // the joint's name, or "l_sole" / "r_sole" for the swing foot
  double value = 0.0;  // [rad], [rad/s], [N·m] or [m]
  double limit = 0.0;  // the bound it crosses, same unit
  // Range, speed and torque: the worst of the same kind over the whole plan, when it is not
  // the first (the first is often a hair past the bound, the worst far past it: a stance
  // ankle 0.008 deg past -25 deg at 8.39 s and 17.9 deg past at 9.57 s)
  bool has_worst = false;
  int worst_step = 0;
  double worst_t_s = 0.0;
  std::string worst_what;
  double worst_value = 0.0, worst_limit = 0.0;
  std::string message() const;
};

// The first violation in time (at one tick: range, then speed, then torque, in joint order):
// q outside [lo, hi], |q̇| > max_speed, |τ| > nominal_torque. Nothing: std::nullopt.
std::optional<PlanViolation> checkJointLimits(const std::vector<PlannedJointSample>& plan,
                                              const JointLimits& limits);

// The first violation of each kind (range, speed, torque), earliest first: a plan can break
// several, and each is a different reason to refuse it.
std::vector<PlanViolation> firstViolationOfEachKind(const std::vector<PlannedJointSample>& plan,
                                                    const JointLimits& limits);

// The plan's peak use of each kind of limit, to see how near a passing plan comes to breaking
// one (or how far a failing one is past it): the joint angle nearest its bound (margin < 0:
// past it), and the peak |value| / limit of speed and of torque.
struct PeakUsage {
  PlanViolation range, speed, torque;  // kind, step, t, joint, value, limit of each peak
  double range_margin_rad = 1e300, speed_ratio = 0.0, torque_ratio = 0.0;
  bool has_torque = false;
};
PeakUsage peakUsage(const std::vector<PlannedJointSample>& plan, const JointLimits& limits);

// The sole's rectangle in its own frame (x forward, y left), from the model's sole geom.
struct SoleRectangle {
  double half_length_m = 0.0;
  double half_width_m = 0.0;
  Eigen::Vector2d offset_m = Eigen::Vector2d::Zero();  // rectangle centre − sole frame origin
};

// The sole's corners projected on the ground plane (x, y).
std::array<Eigen::Vector2d, 4> soleCorners(const FootPose& foot, const SoleRectangle& sole);

// Distance between two convex polygons in the plane [m]; 0 when they overlap.
double polygonDistance(const std::array<Eigen::Vector2d, 4>& a,
                       const std::array<Eigen::Vector2d, 4>& b);

// The paper's internal-collision check: in single support the swing sole keeps at least
// min_distance_m (2-D, projected on the ground) from the support sole. The first tick that
// does not, as a kFootClearance violation naming the swing sole ("l_sole" / "r_sole").
std::optional<PlanViolation> checkSwingFootClearance(const std::vector<GaitSample>& plan,
                                                     const SoleRectangle& sole,
                                                     double min_distance_m = 0.01);

// The swing sole's clearance above the terrain in single support: its bottom face's long
// edges, sampled every 2 cm, against the height of the ground under each sample (negative:
// inside the terrain, e.g. a toe meeting a riser). One scan gives the worst clearance, where
// and when, and the first tick a sole goes more than depth_m into the terrain (it would
// strike it, and the bench counts a sole touching the terrain with a side as a fall) as a
// kTerrainClearance violation (value: the clearance, limit: −depth_m). depth_m absorbs the
// sampling at lift-off and landing, where the sole lies on the ground. With a `ceiling`, a
// tick whose sole stays above the ceiling over it by more than the worst so far (and than
// −depth_m) is not sampled: the result is the same, for a fraction of the height queries.
struct TerrainClearance {
  double clearance_m = 1e300;
  double t_s = 0.0;
  int step = 0;
  std::string sole;  // "l_sole" / "r_sole"
  Eigen::Vector3d point_W = Eigen::Vector3d::Zero();
  std::optional<PlanViolation> first_violation;
};
TerrainClearance swingTerrainClearance(const std::vector<GaitSample>& plan,
                                       const SoleRectangle& sole, const GroundHeight& ground,
                                       double depth_m = 0.002,
                                       const GroundCeiling& ceiling = {});

}  // namespace lag
