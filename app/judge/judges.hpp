// The pass/fail judges of DESIGN.md, sampled once per control tick after the physics step:
// fall, ZMP margin, joint ranges and speeds, torque over nominal, self-collision, final
// error, and MuJoCo's own health (any new warning, any non-finite state).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include <array>
#include <optional>
#include <vector>

#include "app/core/controller.hpp"
#include "app/judge/metrics.hpp"
#include "app/world/robot_model.hpp"
#include "app/world/terrain_probe.hpp"
#include "app/scenario/scenario.hpp"
#include "app/judge/support_polygon.hpp"

namespace rh1 {

// What one tick measured, for the telemetry and a live verdict.
struct TickSample {
  char support = '-';  // L, R, D (both soles loaded) or - (none)
  Zmp zmp;
  double zmp_margin = 0;                      // [m] NaN when not evaluated this tick
  // [m] convex hull of the ground contacts: built only on the ticks the ZMP is judged (else
  // empty), or on every tick after Judges::keepHullEveryTick (the video draws it)
  std::vector<Eigen::Vector2d> support_hull;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
};

class Judges {
 public:
  static constexpr double kSettleTime = 0.5;           // [s] before the ZMP is judged
  static constexpr double kLoadedFraction = 0.10;      // of body weight, for the ZMP judge
  static constexpr double kFallTilt = 45.0;            // [deg] torso tilt
  static constexpr double kFallHeightFraction = 0.6;   // of the standing base height
  static constexpr double kJointRangeTolerance = 0.5;  // [deg]

  // `standing_base_height`: base height above the terrain at the start [m].
  Judges(const mjModel* m, const RobotModel& robot, const Criteria& criteria,
         double standing_base_height, const Eigen::Vector2d& start_base_xy);

  // `reference`: what the controller aimed at this tick (its walking phase sets the speed).
  void sample(const mjModel* m, const mjData* d, const ControlReference& reference);
  const TickSample& last() const { return last_; }
  // Builds TickSample::support_hull on every tick, judged or not (for an observer drawing it).
  void keepHullEveryTick(bool on) { hull_every_tick_ = on; }

  // The simulation can stop: MuJoCo is unhealthy, or the robot has been down a while.
  bool shouldStop(double t) const;
  // Failures so far (for a live verdict); finish() adds the end-of-run criteria.
  const std::vector<Failure>& failures() const { return failures_; }

  // Closes the run: final error against the plan's base position, percentiles, rms.
  Metrics finish(const mjData* d, const Eigen::Vector2d& planned_base_xy, double wall_time);

 private:
  // Records a failed criterion once (first time kept, value and detail updated to the worst);
  // `key` separates two checks reported under one criterion (joint range and joint speed).
  void fail(Criterion criterion, double value, double limit, double t,
            const std::string& detail, const std::string& key = "");
  bool hasFailed(Criterion criterion) const;
  void checkHealth(const mjModel* m, const mjData* d);
  void checkContacts(const mjModel* m, const mjData* d, std::vector<PointContact>& world);
  void checkFall(const mjData* d);
  void checkJoints(const mjModel* m, const mjData* d);

  const RobotModel& robot_;
  Criteria criteria_;
  double weight_;  // [N]
  double standing_base_height_;
  TerrainProbe terrain_;  // the fall check's ground
  double terrain_top_;    // [m] no point of it is higher (+inf: unknown)
  Eigen::Vector2d start_base_xy_;
  std::array<int, mjNWARNING> warnings_seen_{};
  TickSample last_;
  Metrics metrics_;
  std::vector<double> margins_;
  std::vector<double> torque_sq_sum_;
  std::vector<double> torque_peak_;  // per joint, robot order; into the by-name map at finish()
  long ticks_ = 0;
  bool unhealthy_ = false;
  bool hull_every_tick_ = false;
  std::vector<Failure> failures_;
  std::vector<std::string> failure_keys_;
  double worst_excess_time_ = 0, worst_speed_time_ = 0, worst_torque_time_ = 0;
  std::string worst_excess_joint_, worst_speed_joint_;
  double first_self_collision_time_ = -1;
  std::string self_collision_pair_;
  std::string fall_detail_;
  std::vector<PointContact> contacts_;  // reused per tick
  std::vector<Eigen::Vector2d> points_;

  // the base sampled once a stride (same gait phase, so the sway cancels) during the walk:
  // its polyline length is the distance walked, along curves too
  std::vector<Eigen::Vector2d> stride_xy_;
  double first_stride_t_ = -1, last_stride_t_ = -1;
};

}  // namespace rh1
