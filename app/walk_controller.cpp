#include "app/walk_controller.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "app/errors.hpp"
#include "app/mujoco_handles.hpp"
#include "app/terrain_probe.hpp"

namespace rh1 {
namespace {

lag::FootPose solePose(const mjData* d, int site) {
  lag::FootPose p;
  p.p_W = Eigen::Map<const Eigen::Vector3d>(d->site_xpos + 3 * site);
  const double* R = d->site_xmat + 9 * site;
  p.rpy = Eigen::Vector3d(std::atan2(R[7], R[8]), std::asin(-R[6]), std::atan2(R[3], R[0]));
  return p;
}

// (v_WB_W, ω_WB_B, q̇) between two configurations dt apart
Eigen::VectorXd rate(const lag::Configuration& a, const lag::Configuration& b, double dt) {
  const int n = static_cast<int>(a.q.size());
  Eigen::VectorXd v(6 + n);
  v.head<3>() = (b.X_WB.translation() - a.X_WB.translation()) / dt;
  const Eigen::AngleAxisd turn(a.X_WB.rotation().transpose() * b.X_WB.rotation());
  v.segment<3>(3) = turn.angle() * turn.axis() / dt;
  v.tail(n) = (b.q - a.q) / dt;
  return v;
}

}  // namespace

WalkController::WalkController(const mjModel* m, const RobotModel& robot, const Scenario& s,
                               const mjData* initial)
    : robot_(robot),
      file_(s.file),
      lag_(buildLagModel(m, s.robot_model)),
      sites_(lag::FootSites::fromTree(lag_.tree)),
      dt_(m->opt.timestep),
      gains_(defaultGains(robot)) {
  // the terrain as the robot's "humanoid sensors" would see it: a private copy of the world
  // for ray casts (static geoms only, so its state never matters)
  auto probe = std::make_shared<DataPtr>(makeData(m));
  mj_copyData(probe->get(), m, initial);
  terrain_ = [m, probe](double x, double y) { return terrainHeight(m, probe->get(), x, y); };

  left0_ = solePose(initial, robot.sole_sites[0]);
  right0_ = solePose(initial, robot.sole_sites[1]);
  first_swing_ = s.walk->first == Foot::kLeft ? lag::Side::kLeft : lag::Side::kRight;
  steps_ = expandSteps(*s.walk);
  follow_terrain_ = s.walk->terrain == TerrainMode::kFollow;
  if (follow_terrain_) followTerrain(steps_, 0, left0_, right0_, first_swing_, terrain_);
  commands_ = s.commands;
  std::sort(commands_.begin(), commands_.end(),
            [](const CommandEvent& a, const CommandEvent& b) { return a.at < b.at; });

  const Eigen::Vector3d p_W_com0 =
      Eigen::Map<const Eigen::Vector3d>(initial->subtree_com + 3 * robot.root_body);
  const double sole_z = 0.5 * (left0_.p_W.z() + right0_.p_W.z());
  lag::WalkRequest request;
  request.left0 = left0_;
  request.right0 = right0_;
  request.p_W_com0 = p_W_com0;
  request.first_swing = first_swing_;
  for (const auto& step : steps_) request.steps.push_back(step.params);
  try {
    planner_ = std::make_unique<lag::GaitPlanner>(
        gaitParams(s.gait, p_W_com0.z() - sole_z, dt_, m->geom_size[3 * robot.sole_geoms[0]]),
        request);
  } catch (const std::exception& e) {
    throw InputError(fileLine(s.file, s.gait.line),
                     std::string("the gait cannot be planned: ") + e.what());
  }

  lag::WholeBodyParams params;
  params.q_nominal = lagConfiguration(lag_, m->key_qpos + robot.home_key * m->nq).q;
  params.com_tolerance_m = 1e-9;
  solver_ = std::make_unique<lag::WholeBodyReferenceSolver>(
      lag_.tree, lag::WholeBodyLayout::fromTree(lag_.tree), params);
  damping_.resize(static_cast<long>(robot.joints.size()));
  for (size_t i = 0; i < robot.joints.size(); ++i)
    damping_[static_cast<long>(i)] = m->dof_damping[robot.joints[i].dof_adr];

  estimator_ = std::make_unique<lag::BaseEstimator>(lag_.tree, lag_.tree.requireBody("torso"),
                                                    lag_.tree.requireJoint("waist_yaw"),
                                                    sites_.left, sites_.right, dt_);
  omega_ = std::sqrt(planner_->params().gravity_mps2 / planner_->params().com_height_m);
  const char* prefix[2] = {"l_", "r_"};
  for (int f = 0; f < 2; ++f) {
    ankle_pitch_[f] = robot.jointIndex(std::string(prefix[f]) + "ankle_pitch");
    ankle_roll_[f] = robot.jointIndex(std::string(prefix[f]) + "ankle_roll");
  }

  // prime samples k-1 = k (at rest) and k+1
  advance();
  config_[0] = config_[1] = config_[2];
  sample_[0] = sample_[1] = sample_[2];
  advance();
  reference_.q = config_[1].q;
}

void WalkController::applyDueCommands(double t) {
  while (next_command_ < commands_.size() && commands_[next_command_].at <= t + 1e-9) {
    const lag::StepCommand command = stepCommand(commands_[next_command_]);
    const size_t started = static_cast<size_t>(planner_->numStartedSteps());
    for (size_t i = started; i < steps_.size(); ++i) {
      if (isClosingStep(steps_, i)) continue;
      steps_[i].params = lag::applyCommand(steps_[i].params, command);
      if (command.lz) steps_[i].lz_given = true;
      if (command.roll) steps_[i].roll_given = true;
      if (command.pitch) steps_[i].pitch_given = true;
    }
    if (follow_terrain_) followTerrain(steps_, started, left0_, right0_, first_swing_, terrain_);
    std::vector<lag::StepParams> future;
    for (size_t i = started; i < steps_.size(); ++i) future.push_back(steps_[i].params);
    planner_->replaceFutureSteps(future);
    ++next_command_;
  }
}

void WalkController::advance() {
  config_[0] = config_[1];
  config_[1] = config_[2];
  sample_[0] = sample_[1];
  sample_[1] = sample_[2];
  applyDueCommands(planner_->time());
  if (!planner_->finished()) sample_[2] = planner_->step();
  const lag::WholeBodyReference ref = solver_->solve(sample_[2]);
  config_[2] = ref.config;
}

void WalkController::compute(const SensorState& state, Eigen::Ref<Eigen::VectorXd> tau) {
  if (tick_++ > 0) advance();
  const lag::Configuration& c = config_[1];
  const Eigen::VectorXd v = rate(config_[0], config_[2], 2 * dt_);
  const Eigen::VectorXd vd =
      (rate(config_[1], config_[2], dt_) - rate(config_[0], config_[1], dt_)) / dt_;
  lag::feedForwardTorques(lag_.tree, sites_, c, v, vd, sample_[1].support, ws_, ff_);

  const long n = static_cast<long>(robot_.joints.size());
  const Eigen::VectorXd qd_ref = v.tail(n);
  const lag::GaitSample& plan = sample_[1];

  // balance: estimate the COM from encoders and IMU, feed its DCM error back into the ZMP
  // (ankle torques) and the torso tilt into the pelvis target of the leg IK
  const Eigen::Matrix3d R_W_torso = state.imu_quat.normalized().toRotationMatrix();
  const lag::BaseEstimate& est =
      estimator_->update(state.q, R_W_torso, plan.left.pose, plan.right.pose, plan.support);
  const double heading = std::atan2(c.X_WB.rotation()(1, 0), c.X_WB.rotation()(0, 0));
  const lag::StabilizerOutput stab =
      lag::stabilize(stabilizer_gains_, omega_, est.p_W_com, est.v_W_com, plan.p_W_com,
                     plan.v_W_com, plan.zmp_ref_W, plan.left.pose, plan.right.pose, plan.support,
                     ff_.F_left[5], ff_.F_right[5], R_W_torso, heading);
  Eigen::VectorXd q_ref = c.q;
  Eigen::Isometry3d X_WB = c.X_WB;
  X_WB.linear() = stab.R_correction * X_WB.linear();
  const lag::WholeBodyLayout& layout = solver_->layout();
  lag::setLegAngles(layout.left,
                    lag::solveLegIk(lag_.tree, layout.left, X_WB, plan.left.pose.X_W()), q_ref);
  lag::setLegAngles(layout.right,
                    lag::solveLegIk(lag_.tree, layout.right, X_WB, plan.right.pose.X_W()), q_ref);

  tau =
      ff_.tau + gains_.kp.cwiseProduct(q_ref - state.q) + gains_.kd.cwiseProduct(qd_ref - state.qd);
  const Eigen::Vector2d* ankle[2] = {&stab.ankle_left, &stab.ankle_right};
  for (int f = 0; f < 2; ++f) {
    tau[ankle_pitch_[f]] += (*ankle[f])[0];
    tau[ankle_roll_[f]] += (*ankle[f])[1];
  }

  reference_.q = q_ref;
  reference_.zmp = sample_[1].zmp_ref_W;
  reference_.planned_base_xy = c.X_WB.translation().head<2>();
  reference_.upcoming_footsteps.clear();
  const auto& feet = planner_->footsteps();
  for (size_t i = static_cast<size_t>(planner_->numStartedSteps()) + 1; i < feet.size(); ++i) {
    const auto& p = feet[i].pose;
    reference_.upcoming_footsteps.emplace_back(p.p_W.x(), p.p_W.y(), p.p_W.z(), p.yaw());
  }
}

}  // namespace rh1
