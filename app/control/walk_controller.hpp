// Closed-loop walking: the LAG plan (footsteps, swing feet, preview-control COM) turned into
// joint references by the whole-body reference (leg IK with the model's COM on the plan's),
// tracked by joint PD plus a model-based feed-forward (lag's inverse dynamics on the planned
// supports) plus a stabilizer on the measured torso attitude.
//
// State estimate: joint encoders, the torso IMU and the foot force/torque sensors only; the
// start pose comes from where the bench placed the robot (as a real robot's odometry would be
// initialised). MuJoCo's true base state is never read while walking.
#pragma once

#include <memory>

#include "app/core/controller.hpp"
#include "app/control/joint_gains.hpp"
#include "app/world/lag_model_adapter.hpp"
#include "app/world/robot_model.hpp"
#include "app/scenario/scenario.hpp"
#include "app/plan/walk_plan.hpp"
#include "app/walk/walk_request.hpp"
#include "app/walk/step_changes.hpp"
#include "lag/control/base_estimator.hpp"
#include "lag/control/dcm_stabilizer.hpp"
#include "lag/control/foot_force_control.hpp"
#include "lag/control/sole_bearing.hpp"
#include "lag/control/step_adjustment.hpp"
#include "lag/whole_body/support_torques.hpp"
#include "lag/whole_body/two_stage_planner.hpp"
#include "lag/whole_body/whole_body_reference.hpp"

namespace rh1 {

class WalkController : public Controller {
 public:
  // Walks the prepared setup (prepareWalk: the one the plan check planned from) on the lag
  // model it was prepared with. Throws InputError for a walk the planner refuses, naming the
  // scenario file.
  WalkController(const mjModel* m, const RobotModel& robot, const Scenario& scenario,
                 WalkSetup setup, LagModel lag_model);
  std::string name() const override { return "lag_walk"; }
  std::string estimator() const override { return "imu+encoders"; }
  void compute(const SensorState& state, Eigen::Ref<Eigen::VectorXd> tau) override;
  const ControlReference& reference() const override { return reference_; }
  void timeParts(TickParts* parts) override;

 private:
  // Plans and solves the whole-body reference one tick ahead (for central differences).
  void advance();
  // the steps of one tick, in compute()'s order
  void feedForward();
  void refitAtLanding(const SensorState& state);
  double raiseDescentSpeed(int step) const;
  void adjustLanding(const lag::BaseEstimate& est, double heading);
  void holdLiftOff();
  double splitWeight(const SensorState& state, const lag::StabilizerOutput& stab, double heading);
  void solveLegs(const lag::StabilizerOutput& stab, const lag::BaseEstimate& est, double heading,
                 double dz);
  void jointTorques(const SensorState& state, const lag::StabilizerOutput& stab,
                    Eigen::Ref<Eigen::VectorXd> tau);
  void bearOnSoles(const SensorState& state, Eigen::Ref<Eigen::VectorXd> tau) const;
  void holdAnklesToTheirRating(Eigen::Ref<Eigen::VectorXd> tau) const;
  void publishReference(const lag::BaseEstimate& est, double dz);
  // ends a lap of planner work: the look-ahead inside it is charged apart (by the planner)
  void markPlanner();

  const RobotModel& robot_;
  LagModel lag_;
  lag::FootSites sites_;
  double dt_;
  WalkSetup setup_;
  std::unique_ptr<lag::TwoStagePlanner> planner_;
  std::unique_ptr<StepChanges> changes_;
  std::unique_ptr<lag::WholeBodyReferenceSolver> solver_;
  PdGains gains_;

  // reference samples k-1, k, k+1 and their planner samples
  lag::Configuration config_[3];
  lag::GaitSample sample_[3];
  lag::WholeBodyReference whole_body_;  // the latest solve (k+1), its storage reused
  Eigen::VectorXd v_, vd_;              // rates of the reference, reused tick to tick
  lag::SupportWorkspace ws_;
  lag::SupportDynamics ff_;
  ControlReference reference_;
  long tick_ = 0;

  std::unique_ptr<lag::BaseEstimator> estimator_;
  lag::StabilizerGains stabilizer_gains_;
  lag::StepAdjustmentGains step_gains_;
  lag::SoleGeometry sole_;  // of either foot (the model is symmetric)
  lag::FootForceDifferenceControl force_split_;              // both feet down: the weight's split
  int adjusted_step_ = 0;                                    // the step whose landing was moved
  Eigen::Vector2d landing_shift_ = Eigen::Vector2d::Zero();  // [m] and by how much
  double omega_ = 0;                    // [1/s] natural frequency of the cart-table, sqrt(g / Zc)
  int ankle_pitch_[2], ankle_roll_[2];  // joint indices, left and right
  // the step whose flying foot is placed in the world (lag/control/swing_leg_base): its DCM
  // error ran ahead of the plan or behind it by more than the stepping's trigger
  int pushed_along_step_ = 0;
  // the step a push episode began in (the first off its plan after one on it), the latest step
  // off its plan, the step whose flying foot a push drove outwards, the step whose swing was
  // raised (adjustLanding)
  int push_step_ = -1, off_plan_step_ = -10, pushed_out_step_ = -1, raised_step_ = -1;
  // [m] this tick's estimated DCM, world (the lift-off hold and the soles' bearing read it)
  Eigen::Vector2d dcm_ = Eigen::Vector2d::Zero();
  double world_share_[2] = {0, 0};  // left, right: of its IK base each leg takes from there
  // the step whose lift-off is being held, how long so far, and when the hold ends [s, walk time]
  int held_step_ = -1;
  double held_s_ = 0, hold_end_s_ = -1;

  // the bench's per-part breakdown (off unless timeParts() attached one)
  TickParts* parts_ = nullptr;
  PartClock clock_;
  double lookahead_charged_ = 0;  // [s] of parts_'s look-ahead, already off the planner's laps
};

}  // namespace rh1
