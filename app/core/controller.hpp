// The controller side of a control tick: sensor readings and time in, joint torques out.
// Controllers see only what the real robot's sensors would give (SensorState); a
// controller that needs more must say so through its estimator name in the report.
#pragma once

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "app/core/tick_parts.hpp"

namespace rh1 {

struct SensorState {
  double t = 0;                             // [s]
  Eigen::VectorXd q, qd;                    // [rad], [rad/s] joint encoders, rh1JointNames() order
  Eigen::Quaterniond imu_quat{1, 0, 0, 0};  // torso orientation in the world
  Eigen::Vector3d imu_gyro = Eigen::Vector3d::Zero();  // [rad/s] torso frame
  Eigen::Vector3d imu_acc = Eigen::Vector3d::Zero();   // [m/s^2] torso frame, specific force
  std::array<Eigen::Vector3d, 2> foot_force{}, foot_torque{};  // [N], [N m] left, right; foot frame
  // [m] foothold localisation: where each sole centre is on the terrain map (on a robot:
  // vision or a foot-mounted range sensor registering the map to the feet; here the sole
  // sites). Only terrain following may use it, to re-fit the steps not yet started to the
  // ground where the feet really are; never balance or state estimation.
  std::array<Eigen::Vector3d, 2> sole_position_W{};
};

// What the controller aims at this tick, for telemetry and the judges.
struct ControlReference {
  Eigen::VectorXd q;                      // [rad] joint references
  std::optional<Eigen::Vector2d> zmp;     // [m] reference ZMP, when the controller has one
  Eigen::Vector2d planned_base_xy{0, 0};  // [m] where the plan puts the base now
  // [m, m, m, rad] planned sole centres still to come (x, y, z, yaw), for the video
  std::vector<Eigen::Vector4d> upcoming_footsteps;
  // [s] the plan's walking phase, first lift-off to last touchdown; negative: no walk
  double walk_begin_s = -1, walk_end_s = -1;
  double stride_s = 0;  // [s] two steps: the base's sway repeats with this period
  // [N] the normal load the plan puts on the left and right sole (NaN: no plan), and [m] the
  // force-split control's height offset between the feet (left raised by half of it)
  double load_ref_left = std::nan(""), load_ref_right = std::nan(""), foot_height_split = 0;
  // [m] the plan's COM now, and the controller's estimate of the COM (NaN: none)
  Eigen::Vector3d com_ref = Eigen::Vector3d::Constant(std::nan(""));
  Eigen::Vector3d com_estimate = Eigen::Vector3d::Constant(std::nan(""));
};

class Controller {
 public:
  virtual ~Controller() = default;
  virtual std::string name() const = 0;
  // Which state estimate the controller uses (reported): e.g. "sensors" or "mujoco_truth".
  virtual std::string estimator() const = 0;
  // Joint torques [N m] for this tick, rh1JointNames() order. The bench clips them to the
  // actuators' range.
  virtual void compute(const SensorState& state, Eigen::Ref<Eigen::VectorXd> tau) = 0;
  virtual const ControlReference& reference() const = 0;
  // The bench's per-part breakdown: a controller that can tell its parts apart charges them
  // to `parts` (null: stop timing); one that cannot leaves them to the run loop's "other".
  virtual void timeParts(TickParts* /*parts*/) {}
};

}  // namespace rh1
