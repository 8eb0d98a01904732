// What the bench needs to know about the compiled Rh-1 model, read from the MJCF at run
// time (the model is the single source of truth: ranges, torques and speed limits are
// not repeated in C++).
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <string>
#include <vector>

namespace rh1 {

struct JointInfo {
  std::string name;
  int joint_id = -1, qpos_adr = -1, dof_adr = -1, actuator_id = -1;
  double range_lo = 0, range_hi = 0;  // [rad]
  double nominal_torque = 0;          // [N m] actuator user[0]
  double peak_torque = 0;             // [N m] actuator ctrlrange
  double max_speed = 0;               // [rad/s] actuator user[1]
};

// The 21 joints in the contract's order (DESIGN.md): legs, waist, arms.
const std::vector<std::string>& rh1JointNames();

struct RobotModel {
  std::vector<JointInfo> joints;  // rh1JointNames() order
  int root_body = -1;             // pelvis (free joint)
  int torso_body = -1;
  std::array<int, 2> sole_geoms{-1, -1};  // left, right
  std::array<int, 2> sole_sites{-1, -1};
  std::array<int, 2> foot_bodies{-1, -1};
  int imu_quat_adr = -1, imu_gyro_adr = -1, imu_acc_adr = -1;
  std::array<int, 2> foot_force_adr{-1, -1}, foot_torque_adr{-1, -1};
  int home_key = -1;
  double mass = 0;  // [kg]

  int jointIndex(const std::string& name) const;  // -1 if absent
  bool isRobotGeom(const mjModel* m, int geom) const;
  bool isSoleGeom(int geom) const { return geom == sole_geoms[0] || geom == sole_geoms[1]; }
};

// Reads and checks the model; throws InputError naming `model_file` when the MJCF does
// not have what the bench relies on (a joint, its actuator, the actuator's user data...).
RobotModel readRobotModel(const mjModel* m, const std::string& model_file);

// Height of the standing robot with straight legs: head top minus sole bottom [m],
// from the collision geoms' bounding boxes at qpos0.
double standingHeight(const mjModel* m);

}  // namespace rh1
