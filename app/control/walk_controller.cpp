#include "app/control/walk_controller.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "lag/control/swing_leg_base.hpp"
#include "lag/model/motion_rates.hpp"

namespace rh1 {
namespace {

// an ankle's command, the stabilizer's share and everything else, stays within this share of
// its nominal torque
constexpr double kAnkleTorqueShare = 0.9;

// [m] the stance sole's centre of pressure is kept this far inside its edges: twice the ZMP
// criterion's 5 mm, for the measured force a tick old and the foot's own motion left out
// (the 5 N·s push up the 5° ramp kept 7.0 mm with 8 mm here, 8.7 mm with 10, 10.4 with 12)
constexpr double kSoleBearingMargin_m = 0.010;

// [m] the divergent component of motion ξ = c + ċ/ω, horizontally
Eigen::Vector2d dcmOf(const Eigen::Vector3d& p_com, const Eigen::Vector3d& v_com, double omega) {
  return (p_com + v_com / omega).head<2>();
}

// [m] a world point's horizontal offset from a foot's centre, along its heading (x) and across
// it (y)
Eigen::Vector2d inSoleFrame(const lag::FootPose& foot, const Eigen::Vector2d& p_W) {
  const double c = std::cos(foot.yaw()), s = std::sin(foot.yaw());
  const Eigen::Vector2d d = p_W - foot.p_W.head<2>();
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

// with both feet down, a foot bearing at least this share of the body's weight keeps its centre
// of pressure kSoleBearingMargin_m inside its sole as well (WalkController::bearOnSoles)
constexpr double kDoubleSupportBearingShare = 0.2;

// step timing (WalkController::holdLiftOff): a lift-off waits in increments of kLiftOffHold_s,
// at most kMaxLiftOffHold_s a step, for the measured DCM to be kLiftOffHoldMargin_m inside the
// sole that will stand alone
constexpr double kLiftOffHold_s = 0.05;
constexpr double kMaxLiftOffHold_s = 0.5;
constexpr double kLiftOffHoldMargin_m = 0.010;

// [s] a flying leg pushed along the heading moves onto its world-placed IK base over this time, and a leg
// back onto the plan's pelvis over kWorldBaseRelease_s once its foot is down. Sooner is
// better on the 10 N·s forward push (r_hip_pitch 0.969 x nominal at 0.01 s, 0.984 at 0.03,
// 1.012 at 0.05, 1.051 at 0.1: the swing leg lags the pushed body meanwhile); not at once,
// which would step the leg's reference.
constexpr double kWorldBaseTake_s = 0.01;
constexpr double kWorldBaseRelease_s = 0.1;

// [m] a flying foot whose landing the stepping has moved by more than kRaiseAfterShift_m swings
// kRaiseSwing_m higher (GaitPlanner::raiseSwing), once a step. Pushed from the left on
// push_lateral's walk, the body rolls over the flying foot and brings it down before it
// reaches its moved landing; placed in the world and raised 1.5 cm it lands there (without the
// raise: a fall at 7.3 s). The 10 N·s forward push's moved landing is raised too (10.8 -> 8.3
// mm of ZMP margin, 0.968 -> 0.973 x nominal).
constexpr double kRaiseAfterShift_m = 0.02;
constexpr double kRaiseSwing_m = 0.015;
// [s] not raised this close to its landing: the blend would be too quick to follow
constexpr double kRaiseBeforeLanding_s = 0.1;
// [m/s] and raised less when its landing is near, so that the raise's own descent (a quintic
// over the second half of the time left, peaking at kQuinticPeakOverMean of its mean speed)
// stays under this: the full 1.5 cm from 0.375 s before the landing, 8.4 mm at 0.21 s. Raised
// 1.5 cm with 0.21 s left (newcomer/nc_curve_pushed_from_behind), the knee met 1.06 x its
// speed limit and the hip pitch 1.36 x nominal; now 0.90 x. At 0.1 m/s the 10 N·s push from
// the front, which needs its full raise early, fell; at 0.15 it keeps what it had
// (expected_fail/push_10Ns_backward).
constexpr double kRaiseDescentSpeed_mps = 0.15;
// a quintic from rest to rest: its peak speed over its mean
constexpr double kQuinticPeakOverMean = 15.0 / 8.0;
// [rad/s per m/s] the swing knee's rate for the foot's descent, late in a swing (0.8 s steps:
// 5.23 rad/s at 0.46 m/s). A raise comes down no faster than the knee's headroom in the plan
// of its step allows at this rate: pushed from behind at 8.3 s, a straight walk's next landing
// moved early and was raised the full 1.5 cm over a swing whose knee the plan runs at 0.89 x
// its limit, and met 1.01 x.
constexpr double kKneeRatePerFootDescent = 11.4;

// [m] sideways ZMP shifts of the stabilizer up to this leave the planned load split alone
constexpr double kSplitDeadband_m = 0.02;

// [N] left and right normal loads: the plan's right share moved by a ZMP shift along the line
// from the left sole centre to the right's
std::pair<double, double> desiredLoads(const lag::GaitSample& plan, const Eigen::Vector2d& shift,
                                       double total_N) {
  const Eigen::Vector2d across = (plan.right.pose.p_W - plan.left.pose.p_W).head<2>();
  double share = plan.right_share;
  if (across.squaredNorm() > 1e-6) share += shift.dot(across) / across.squaredNorm();
  share = std::clamp(share, 0.0, 1.0);
  return {(1.0 - share) * total_N, share * total_N};
}

}  // namespace

WalkController::WalkController(const mjModel* m, const RobotModel& robot, const Scenario& s,
                               WalkSetup setup, LagModel lag_model)
    : robot_(robot),
      lag_(std::move(lag_model)),
      sites_(lag::FootSites::fromTree(lag_.tree)),
      dt_(m->opt.timestep),
      setup_(std::move(setup)),
      gains_(defaultGains(robot)) {
  planner_ = makePlanner(setup_, s, lag_);
  changes_ = std::make_unique<StepChanges>(setup_, s);

  const lag::WholeBodyParams& params = setup_.whole_body;
  solver_ = std::make_unique<lag::WholeBodyReferenceSolver>(
      lag_.tree, lag::WholeBodyLayout::fromTree(lag_.tree), params);

  estimator_ = std::make_unique<lag::BaseEstimator>(lag_.tree, lag_.tree.requireBody("torso"),
                                                    sites_.left, sites_.right, dt_);
  omega_ = std::sqrt(planner_->params().gravity_mps2 / planner_->params().com_height_m);
  // the left foot's sole as the sole-bearing limit sees it: the sole site under its ankle
  const lag::Site& sole_site = lag_.tree.site(sites_.left);
  const Eigen::Vector3d sole_centre = sole_site.frame.X_LF.translation();
  sole_.ankle_height_m = -sole_centre.z();
  sole_.heel_m = stabilizer_gains_.sole_half_length - sole_centre.x();
  sole_.toe_m = stabilizer_gains_.sole_half_length + sole_centre.x();
  sole_.half_width_m = stabilizer_gains_.sole_half_width;
  const lag::SpatialInertia& foot = lag_.tree.body(sole_site.frame.body).inertia;
  sole_.foot_mass_kg = foot.mass;
  sole_.foot_com_F = foot.p_LC;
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

void WalkController::timeParts(TickParts* parts) {
  parts_ = parts;
  clock_.attach(parts);
  planner_->timeLookaheadInto(parts ? &parts->seconds[kPartLookahead] : nullptr);
  lookahead_charged_ = parts ? parts->seconds[kPartLookahead] : 0.0;
}

void WalkController::markPlanner() {
  if (!parts_) return;
  clock_.mark(kPartPlanner);
  parts_->seconds[kPartPlanner] -= parts_->seconds[kPartLookahead] - lookahead_charged_;
  lookahead_charged_ = parts_->seconds[kPartLookahead];
}

void WalkController::advance() {
  config_[0] = config_[1];
  config_[1] = config_[2];
  sample_[0] = sample_[1];
  sample_[1] = sample_[2];
  changes_->applyDue(planner_->time(), *planner_);
  if (!planner_->finished()) sample_[2] = planner_->step();
  markPlanner();
  solver_->solve(sample_[2], whole_body_);
  config_[2] = whole_body_.config;
  clock_.mark(kPartReference);
}

void WalkController::compute(const SensorState& state, Eigen::Ref<Eigen::VectorXd> tau) {
  clock_.start();
  if (tick_++ > 0) advance();
  feedForward();
  clock_.mark(kPartFeedForward);
  refitAtLanding(state);
  markPlanner();

  // balance: estimate the COM from encoders and IMU, feed its DCM error back into the ZMP
  // (ankle torques) and the torso tilt into the pelvis target of the leg IK
  const lag::GaitSample& plan = sample_[1];
  const Eigen::Matrix3d R_W_torso = state.imu_quat.normalized().toRotationMatrix();
  const lag::BaseEstimate& est = estimator_->update(
      state.q, R_W_torso, plan.left.pose, plan.right.pose, plan.support, plan.right_share);
  clock_.mark(kPartEstimator);
  const lag::Configuration& c = config_[1];
  const double heading = std::atan2(c.X_WB.rotation()(1, 0), c.X_WB.rotation()(0, 0));
  // An ankle's torque moves the centre of pressure only under a foot that bears: each foot's
  // share of the shift acts through the load it carries now, at most the planned one. With the
  // planned load alone, a foot the stepping sent further than planned, still in the air while
  // its planned load rose to 485 N, was rolled to its torque cap and landed on its edge (the
  // 10 N·s forward push: 2.2 x nominal ankle roll at the landing). Where a foot bears less
  // than planned, the ZMP moves by less than the shift asked: what it cannot carry is not
  // forced through it (the stepping answers a DCM error the ankles cannot).
  auto bears = [&](int f, double planned) {
    return std::clamp(-state.foot_force[f].z(), 0.0, std::max(planned, 0.0));
  };
  const double bears_left = bears(0, ff_.F_left[5]), bears_right = bears(1, ff_.F_right[5]);
  const lag::StabilizerOutput stab =
      lag::stabilize(stabilizer_gains_, omega_, est.p_W_com, est.v_W_com, plan.p_W_com,
                     plan.v_W_com, plan.zmp_ref_W, plan.left.pose, plan.right.pose, plan.support,
                     bears_left, bears_right, R_W_torso, heading, plan.pelvis_pitch_rad);
  clock_.mark(kPartStabilizer);
  dcm_ = dcmOf(est.p_W_com, est.v_W_com, omega_);
  adjustLanding(est, heading);
  holdLiftOff();
  markPlanner();
  const double dz = splitWeight(state, stab, heading);
  clock_.mark(kPartStabilizer);
  solveLegs(stab, est, heading, dz);
  clock_.mark(kPartReference);
  jointTorques(state, stab, tau);
  publishReference(est, dz);
  clock_.mark(kPartStabilizer);
}

// the reference's rates by central differences of ticks k-1, k, k+1, and the support legs'
// inverse dynamics on them
void WalkController::feedForward() {
  lag::centralRates(config_[0], config_[1], config_[2], dt_, v_, vd_);
  lag::feedForwardTorques(lag_.tree, sites_, config_[1], v_, vd_, sample_[1].support, ws_, ff_,
                          sample_[1].right_share);
}

void WalkController::refitAtLanding(const SensorState& state) {
  const lag::GaitSample& plan = sample_[1];
  // a landing: the stance foot of the single support just ended tells how far the feet have
  // drifted from the plan, and the steps not yet started are fitted to the ground there
  if (plan.phase.kind == lag::PhaseKind::kDouble &&
      sample_[0].phase.kind == lag::PhaseKind::kSingle) {
    const bool left = sample_[0].support == lag::SupportPhase::kLeft;
    const Eigen::Vector3d& planned = (left ? plan.left : plan.right).pose.p_W;
    const Eigen::Vector2d drift = (state.sole_position_W[left ? 0 : 1] - planned).head<2>();
    changes_->landed(drift, *planner_);
  }
}

void WalkController::adjustLanding(const lag::BaseEstimate& est, double heading) {
  const lag::GaitSample& plan = sample_[1];
  // stepping: a DCM error that the ankles cannot absorb before touchdown moves the landing;
  // on followed terrain onto the ground at the moved spot, if the sole rests there as planned
  if (plan.phase.kind == lag::PhaseKind::kSingle) {
    if (adjusted_step_ != plan.phase.step) {
      adjusted_step_ = plan.phase.step;
      landing_shift_.setZero();
    }
    const Eigen::Vector2d dcm_error =
        (est.p_W_com + est.v_W_com / omega_ - plan.p_W_com - plan.v_W_com / omega_).head<2>();
    const bool left_flies = plan.support == lag::SupportPhase::kRight;
    // Ahead and back alike. Pushed backwards, the body tips back and, from the plan's pelvis,
    // brings the flying foot down toe up: 10 N·s from the front, it landed on its heel and the
    // ZMP met that edge (0 mm at 4.64 s). Placed in the world it lands flat. (Before the
    // landing moved back was kept, below, world placement backwards had the 5 N·s backward push
    // on the 5° ramp land a toe against the plateau's edge; with it, that walk passes, 8.8 mm.)
    const Eigen::Vector2d forward(std::cos(heading), std::sin(heading));
    if (std::abs(dcm_error.dot(forward)) > step_gains_.trigger_m)
      pushed_along_step_ = plan.phase.step;
    // Outwards, towards the flying foot's own side, only in the step a push comes (the first
    // step off the plan after one on it): in the steps after, the other foot flies and a body
    // still off its plan rolls towards it, and that foot coming down early is what catches it
    // (world-placed in every such step, the 10 N·s push from the right met 1.23 x r_knee_pitch;
    // lag/control/swing_leg_base.hpp).
    if (dcm_error.norm() > step_gains_.trigger_m) {
      if (off_plan_step_ < plan.phase.step - 1) push_step_ = plan.phase.step;
      off_plan_step_ = plan.phase.step;
    }
    const Eigen::Vector2d outwards =
        (left_flies ? 1.0 : -1.0) * Eigen::Vector2d(-forward.y(), forward.x());
    if (push_step_ == plan.phase.step && dcm_error.dot(outwards) > step_gains_.trigger_m)
      pushed_out_step_ = plan.phase.step;
    // in the step a push comes, a landing moved back stays back (lag::landingAdjustment)
    const auto change =
        lag::landingAdjustment(step_gains_, omega_, dcm_error, planner_->timeToLanding(), heading,
                               landing_shift_, left_flies, push_step_ == plan.phase.step);
    if (!change) return;
    if (!setup_.follow_terrain) {
      planner_->shiftSwingLanding(Eigen::Vector3d(change->x(), change->y(), 0.0));
      landing_shift_ += *change;
      // (on followed terrain the moved landing's ground is fitted again instead; not tried)
      if (raised_step_ != plan.phase.step && landing_shift_.norm() > kRaiseAfterShift_m &&
          planner_->timeToLanding() > kRaiseBeforeLanding_s) {
        raised_step_ = plan.phase.step;
        const double descent_s = 0.5 * planner_->timeToLanding();
        planner_->raiseSwing(std::min(
            kRaiseSwing_m, raiseDescentSpeed(plan.phase.step) * descent_s / kQuinticPeakOverMean));
      }
    } else if (const auto moved = changes_->moveLanding(plan.phase.step, *change, *planner_)) {
      landing_shift_ += *moved;
    }
  }
}

// [m/s] how fast a swing raised in `step` may come down: kRaiseDescentSpeed_mps, or less where
// the plan leaves that swing's knee less headroom (kKneeRatePerFootDescent)
double WalkController::raiseDescentSpeed(int step) const {
  const std::vector<double>& ratio = setup_.swing_knee_speed_ratio;
  if (step < 0 || static_cast<size_t>(step) >= ratio.size()) return kRaiseDescentSpeed_mps;
  const int knee = robot_.jointIndex("l_knee_pitch");  // both knees have the same limit
  if (knee < 0) return kRaiseDescentSpeed_mps;
  const double limit = robot_.joints[static_cast<size_t>(knee)].max_speed;
  const double headroom = std::max(0.0, 1.0 - ratio[static_cast<size_t>(step)]);
  return std::min(kRaiseDescentSpeed_mps, headroom * limit / kKneeRatePerFootDescent);
}

// Step timing: at the end of a double support, for a body pushed off its plan, the trailing foot
// lifts only once the measured DCM is kLiftOffHoldMargin_m inside the sole that will stand alone;
// until then the schedule stops (GaitPlanner::holdLiftOff: slowed over 40 ms, held in
// kLiftOffHold_s increments, at most kMaxLiftOffHold_s a step) and the support goes on on both
// feet. Pushed towards the stance
// foot, the body leans out over it; the other foot lands, and the stance foot lifting on time
// leaves the body over the landed sole's far edge (10 N·s from the right on push_lateral's
// walk: the divergent component still 12 cm across from the landed sole's centre at 4.78 s).
void WalkController::holdLiftOff() {
  const double to_lift = planner_->timeToLiftOff();
  if (to_lift < 0) return;
  const int step = sample_[2].phase.step;
  if (held_step_ != step) {
    held_step_ = step;
    held_s_ = 0;
    hold_end_s_ = -1;
  }
  const double next_t = planner_->time();
  // first when the schedule would begin slowing for this lift-off, then when the hold ends
  const bool decide = hold_end_s_ < 0 ? to_lift <= 0.5 * lag::kHoldRamp_s + dt_
                                      : next_t + 1.5 * dt_ >= hold_end_s_ && next_t < hold_end_s_;
  if (!decide || held_s_ >= kMaxLiftOffHold_s) return;
  const lag::GaitSample& plan = sample_[1];
  // Only a body off its plan waits, by more than the stepping's trigger: the plan's own
  // lift-offs are the plan check's business. Ungated, a lift-off up a 7.5 cm stair, where the
  // plan's DCM is not 1 cm inside the next sole, waited and the climb fell (3 x hip pitch).
  if ((dcm_ - dcmOf(plan.p_W_com, plan.v_W_com, omega_)).norm() < step_gains_.trigger_m) return;
  const lag::FootPose& stand = planner_->footsteps().at(static_cast<size_t>(step) + 1).pose;
  const Eigen::Vector2d d = inSoleFrame(stand, dcm_);
  if (std::abs(d.x()) <= stabilizer_gains_.sole_half_length - kLiftOffHoldMargin_m &&
      std::abs(d.y()) <= stabilizer_gains_.sole_half_width - kLiftOffHoldMargin_m)
    return;
  planner_->holdLiftOff(kLiftOffHold_s);
  hold_end_s_ = hold_end_s_ < 0 ? next_t + lag::kHoldRamp_s + kLiftOffHold_s
                                : hold_end_s_ + kLiftOffHold_s;
  held_s_ += kLiftOffHold_s;
}

double WalkController::splitWeight(const SensorState& state, const lag::StabilizerOutput& stab,
                                   double heading) {
  const lag::GaitSample& plan = sample_[1];
  // the split of the weight with both feet down: the plan's, moved by the stabilizer's
  // sideways ZMP shift beyond kSplitDeadband_m (a push the ankles answer by loading one foot
  // more must not be undone; ordinary walking corrections leave the plan's split). The force
  // sensors read the legs' push on the feet (negative z, foot frame); the feet's equal
  // weights cancel in the difference. A swing foot that lands early engages the loop too.
  const Eigen::Vector2d sideways(-std::sin(heading), std::cos(heading));
  const double side_shift = sideways.dot(stab.zmp_desired - plan.zmp_ref_W);
  const double beyond =
      std::copysign(std::max(0.0, std::abs(side_shift) - kSplitDeadband_m), side_shift);
  const std::pair<double, double> loads =
      desiredLoads(plan, beyond * sideways, ff_.F_left[5] + ff_.F_right[5]);
  const double measured_left = -state.foot_force[0].z(), measured_right = -state.foot_force[1].z();
  const double swing_load = plan.support == lag::SupportPhase::kRight  ? measured_left
                            : plan.support == lag::SupportPhase::kLeft ? measured_right
                                                                       : 0.0;
  const bool both_down = plan.support == lag::SupportPhase::kDouble;
  const bool engaged = force_split_.engaged(both_down, swing_load, loads.first + loads.second);
  const double dz = force_split_.update(loads.first, loads.second, measured_left, measured_right,
                                        engaged, both_down, dt_);
  return dz;
}

// the leg IK from the stabilizer's pelvis to the planned soles, raised and lowered by the
// weight split's height offset; a flying leg pushed along the heading from its world-placed pelvis
void WalkController::solveLegs(const lag::StabilizerOutput& stab, const lag::BaseEstimate& est,
                               double heading, double dz) {
  const lag::GaitSample& plan = sample_[1];
  const lag::Configuration& c = config_[1];
  Eigen::Isometry3d X_W_left = plan.left.pose.X_W(), X_W_right = plan.right.pose.X_W();
  X_W_left.translation().z() += 0.5 * dz;
  X_W_right.translation().z() -= 0.5 * dz;
  Eigen::VectorXd& q_ref = reference_.q;
  q_ref = c.q;
  Eigen::Isometry3d X_WB = c.X_WB;
  X_WB.linear() = stab.R_correction * X_WB.linear();
  const lag::WholeBodyLayout& layout = solver_->layout();
  const bool out = pushed_out_step_ == plan.phase.step;
  const bool pushed = pushed_along_step_ == plan.phase.step || out;
  const bool flies[2] = {pushed && plan.support == lag::SupportPhase::kRight,
                         pushed && plan.support == lag::SupportPhase::kLeft};
  auto base = [&](int f) {
    const double rate = flies[f] ? dt_ / kWorldBaseTake_s : -dt_ / kWorldBaseRelease_s;
    world_share_[f] = std::clamp(world_share_[f] + rate, 0.0, 1.0);
    const Eigen::Isometry3d X =
        lag::sagittalSwingBase(X_WB, est.config.X_WB, heading, world_share_[f]);
    return out ? lag::lateralSwingBase(X, X_WB, est.config.X_WB, heading, world_share_[f]) : X;
  };
  lag::setLegAngles(layout.left, lag::solveLegIk(lag_.tree, layout.left, base(0), X_W_left), q_ref);
  lag::setLegAngles(layout.right, lag::solveLegIk(lag_.tree, layout.right, base(1), X_W_right),
                    q_ref);
}

void WalkController::jointTorques(const SensorState& state, const lag::StabilizerOutput& stab,
                                  Eigen::Ref<Eigen::VectorXd> tau) {
  const long n = static_cast<long>(robot_.joints.size());
  const auto qd_ref = v_.tail(n);
  const Eigen::VectorXd& q_ref = reference_.q;
  tau =
      ff_.tau + gains_.kp.cwiseProduct(q_ref - state.q) + gains_.kd.cwiseProduct(qd_ref - state.qd);
  // the ankle strategy gets only the headroom the ankles have under their rated torque; a
  // larger balance demand is the stepping strategy's (above)
  const Eigen::Vector2d* ankle[2] = {&stab.ankle_left, &stab.ankle_right};
  auto addWithin = [&](int j, double extra) {
    const double cap = kAnkleTorqueShare * robot_.joints[static_cast<size_t>(j)].nominal_torque;
    tau[j] += std::clamp(extra, std::min(0.0, -cap - tau[j]), std::max(0.0, cap - tau[j]));
  };
  for (int f = 0; f < 2; ++f) {
    addWithin(ankle_pitch_[f], (*ankle[f])[0]);
    addWithin(ankle_roll_[f], (*ankle[f])[1]);
  }
  bearOnSoles(state, tau);
  holdAnklesToTheirRating(tau);
}

// Not only the stabilizer's share: the ankle's whole command stays within kAnkleTorqueShare of
// its rating. A body shoved sideways tilts the stance leg off the plan's geometry, and the
// ankle roll's joint feedback, pulling it back, went to 2.42-2.47 x the 17.6 N·m rating (10 N·s
// from either side on push_lateral's walk; 1.13 x at 5 N·s from the left and 1.24 x at 5.625
// from the right, where push_lateral's envelope stopped at 4.375 and 5 N·s). Held there, the ankle gives way as a torque-limited joint does, and
// the failures that remain are the walk's own (the ZMP on the sole's edge, a fall): that
// envelope then reaches 7.5 N·s from the left and 9.375 from the right, and the 5° ramp's 6.25
// and 7.5 (5 and 5 before); with both soles' bearing in a double support (bearOnSoles) 9.375
// and 10. Pushed from the right at 10 N·s the body then leans out further over the stance foot,
// and it fell unless the next lift-off waits for it (holdLiftOff). No walk without a push
// reached the cap.
void WalkController::holdAnklesToTheirRating(Eigen::Ref<Eigen::VectorXd> tau) const {
  for (int f = 0; f < 2; ++f) {
    for (const int j : {ankle_pitch_[f], ankle_roll_[f]}) {
      const double cap = kAnkleTorqueShare * robot_.joints[static_cast<size_t>(j)].nominal_torque;
      tau[j] = std::clamp(tau[j], -cap, cap);
    }
  }
}

// In single support the stance ankle's torque is kept to what its sole bears with its centre of
// pressure kSoleBearingMargin_m inside the edges (lag/control/sole_bearing): a larger torque
// rolls the foot onto an edge, and the ZMP criterion counts that as no margin. The ankle's
// joint feedback, not the stabiliser (which aims 15 mm inside), is what pushes past it: on a
// slope the ground's shear moves the centre of pressure back for the same torque. When the
// estimated DCM lies past the sole's edge along an axis, the ankle cannot catch it anyway,
// and that axis keeps its full torque: the foot's edge is the last resort until the stepping
// lands (limited there too, a 10 N·s push fell). While the DCM is over the sole the ankle can
// catch it with its centre of pressure inside: the wanted ZMP, p_ref + 2 (ξ − ξ_ref), passes
// the edge long before (pushed backwards 10 N·s, −16 cm from the sole's centre with the DCM
// at −8.4 cm and the heel at −11: held to the limit, the ZMP stayed 8–11 mm inside instead of
// on the heel), and pushed from the left the walk then passes.
void WalkController::bearOnSoles(const SensorState& state, Eigen::Ref<Eigen::VectorXd> tau) const {
  const lag::GaitSample& plan = sample_[1];
  auto bounds = [&](int f, const lag::FootPose& foot) {
    return lag::soleBearingBounds(
        sole_, state.foot_force[f],
        foot.R_W().transpose() * Eigen::Vector3d(0, 0, -planner_->params().gravity_mps2),
        kSoleBearingMargin_m);
  };
  if (plan.support == lag::SupportPhase::kDouble) {
    // With both feet down, each foot that bears a share of the weight keeps its own centre of
    // pressure inside its sole: the other foot can take the rest. Left to its feedback, the
    // ankle of a foot landed after a 10 N·s push from the right pushed its sole's front edge
    // down while the lift-off waited (48 N·m toe-down, 0 mm of ZMP margin for 3 ms); held, that
    // walk passes. A foot bearing less is landing or lifting, and keeps its torque.
    const double weight = robot_.mass * planner_->params().gravity_mps2;
    for (int f = 0; f < 2; ++f) {
      if (-state.foot_force[f].z() < kDoubleSupportBearingShare * weight) continue;
      const lag::AnkleTorqueBounds b = bounds(f, (f == 0 ? plan.left : plan.right).pose);
      tau[ankle_pitch_[f]] = std::clamp(tau[ankle_pitch_[f]], b.pitch_lo, b.pitch_hi);
      tau[ankle_roll_[f]] = std::clamp(tau[ankle_roll_[f]], b.roll_lo, b.roll_hi);
    }
    return;
  }
  const int f = plan.support == lag::SupportPhase::kLeft ? 0 : 1;
  const lag::FootPose& stance = (f == 0 ? plan.left : plan.right).pose;
  const lag::AnkleTorqueBounds b = bounds(f, stance);
  // the estimated DCM in the sole's heading frame, from its centre
  const Eigen::Vector2d d = inSoleFrame(stance, dcm_);
  const double along = d.x(), across = d.y();
  if (std::abs(along) <= stabilizer_gains_.sole_half_length)
    tau[ankle_pitch_[f]] = std::clamp(tau[ankle_pitch_[f]], b.pitch_lo, b.pitch_hi);
  if (std::abs(across) <= stabilizer_gains_.sole_half_width)
    tau[ankle_roll_[f]] = std::clamp(tau[ankle_roll_[f]], b.roll_lo, b.roll_hi);
}

// what the judges, the telemetry and the video read of this tick
void WalkController::publishReference(const lag::BaseEstimate& est, double dz) {
  const lag::GaitSample& plan = sample_[1];
  const lag::Configuration& c = config_[1];
  const lag::GaitSchedule& schedule = planner_->schedule();
  reference_.walk_begin_s = schedule.startDuration();
  // in walk time: the schedule's end, later by the lift-offs held so far
  reference_.walk_end_s =
      schedule.endBegin() - planner_->params().double_support_s + planner_->heldTime();
  reference_.stride_s = 2 * schedule.stepTime();
  reference_.zmp = sample_[1].zmp_ref_W;
  reference_.load_ref_left = ff_.F_left[5];
  reference_.load_ref_right = ff_.F_right[5];
  reference_.foot_height_split = dz;
  reference_.com_ref = plan.p_W_com;
  reference_.com_estimate = est.p_W_com;
  reference_.planned_base_xy = c.X_WB.translation().head<2>();
  reference_.upcoming_footsteps.clear();
  const auto& feet = planner_->footsteps();
  for (size_t i = static_cast<size_t>(planner_->numStartedSteps()) + 1; i < feet.size(); ++i) {
    const auto& p = feet[i].pose;
    reference_.upcoming_footsteps.emplace_back(p.p_W.x(), p.p_W.y(), p.p_W.z(), p.yaw());
  }
}

}  // namespace rh1
