// Standing: joint PD to the `home` keyframe plus a gravity feed-forward.
#pragma once

#include <mujoco/mujoco.h>

#include "app/core/controller.hpp"
#include "app/control/joint_gains.hpp"
#include "app/world/robot_model.hpp"

namespace rh1 {

// Joint torques that hold the robot still in the `home` posture on flat ground, its
// weight shared by the two soles. From the floating-base statics
//   qfrc_bias = [0; tau] + J_c^T f     (J_c: both sole sites, 6 rows each)
// the base rows fix the contact wrenches f (minimum-norm solution of J_base^T f = bias_base)
// and the joint rows then give tau = bias_joints - J_joints^T f. Computed once, from the
// model alone.
Eigen::VectorXd homeGravityTorques(const mjModel* m, const RobotModel& robot);

class StandController : public Controller {
 public:
  StandController(const mjModel* m, const RobotModel& robot);
  std::string name() const override { return "stand"; }
  // joint encoders only: the standing servo needs no base state
  std::string estimator() const override { return "encoders"; }
  void compute(const SensorState& state, Eigen::Ref<Eigen::VectorXd> tau) override;
  const ControlReference& reference() const override { return reference_; }

 private:
  PdGains gains_;
  Eigen::VectorXd tau_ff_;
  ControlReference reference_;
};

}  // namespace rh1
