// The numbers behind a verdict: what the judges measured, and which criteria failed.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "app/scenario/criterion.hpp"

namespace rh1 {

struct Failure {
  Criterion criterion = Criterion::kFall;
  double value = 0;
  double limit = 0;
  double time = 0;  // [s] when it first failed (or the worst moment, as `detail` says)
  std::string detail;
};

struct Metrics {
  bool fell = false;
  double fall_time = -1;           // [s], -1 when it did not fall
  double min_zmp_margin = 0;       // [m] NaN when never evaluated
  double zmp_margin_p01 = 0;       // [m] 1st percentile
  double min_zmp_margin_time = 0;  // [s]
  double max_joint_limit_excess_deg = 0;
  double max_speed_ratio = 0;
  double max_torque_ratio = 0;
  std::string worst_torque_joint;
  std::map<std::string, double> torque_ratio;      // peak |tau| / nominal
  std::map<std::string, double> torque_rms_ratio;  // rms |tau| / nominal
  double distance = 0;                             // [m] base displacement, horizontal
  double mean_speed_kmh = 0;
  double final_error = 0;  // [m] horizontal distance of the final base from the plan's
  int mujoco_warnings = 0;
  int self_collisions = 0;  // ticks with a robot-robot contact
  double sim_time = 0;      // [s]
  double wall_time = 0;     // [s]
  double realtime_factor = 0;
};

}  // namespace rh1
