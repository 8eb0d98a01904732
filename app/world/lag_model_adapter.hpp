// Builds lag's kinematic tree from the compiled MJCF (body poses, joint screws, inertias,
// armature, sites), so that no model number is repeated in lag/, and converts MuJoCo's
// qpos/qvel to lag's configuration and velocity.
#pragma once

#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include <Eigen/Core>

#include "app/world/robot_model.hpp"
#include "lag/model/kinematic_tree.hpp"
#include "lag/whole_body/plan_checks.hpp"

namespace rh1 {

// lag's tree of the robot and where its parts are in the mjModel.
struct LagModel {
  lag::KinematicTree tree;
  std::vector<int> mj_body;            // per lag body: mjModel body id
  std::vector<int> mj_site;            // per lag site: mjModel site id
  std::vector<int> qpos_adr, dof_adr;  // per lag joint
  int base_qpos_adr = -1;              // the free joint's qpos (-1 with a fixed base)
  int base_dof_adr = -1;
};

// The subtree of `root_body` (a child of the world with a free joint, or with none: then the
// base is fixed where the model puts it). Every other body of the subtree needs at most one
// hinge, with no reference angle (qpos0 = 0). Lag joints come in MuJoCo's dof order — for the
// Rh-1, rh1JointNames() order. Throws InputError naming `model_file` when the model does not fit.
LagModel buildLagModel(const mjModel* m, const std::string& model_file,
                       const std::string& root_body = "pelvis");

// qpos → (X_WB, q); qvel → v. lag's v has MuJoCo's free joint layout, so v is qvel reordered
// only when the model has joints outside the robot.
lag::Configuration lagConfiguration(const LagModel& model, const double* qpos);
Eigen::VectorXd lagVelocity(const LagModel& model, const double* qvel);
// (X_WB, q) → qpos; entries of other joints are left untouched.
void writeQpos(const LagModel& model, const lag::Configuration& config, double* qpos);

// The joints' ranges, speed limits and nominal torques in lag joint order, for the plan checks.
lag::JointLimits lagJointLimits(const LagModel& model, const RobotModel& robot);

// The sole rectangle of the left sole geom in the frame of the left sole site (both soles are
// alike in the Rh-1). Throws InputError when the geom is not a box aligned with the site.
lag::SoleRectangle soleRectangle(const mjModel* m, const RobotModel& robot,
                                 const std::string& model_file);

}  // namespace rh1
