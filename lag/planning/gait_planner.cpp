#include "lag/planning/gait_planner.hpp"

#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

#include "lag/footsteps/step_down.hpp"

namespace lag {
namespace {

const GaitParams& validated(const GaitParams& p) {
  if (!(p.zmp_transfer_early >= 0.0 && p.zmp_transfer_early <= 1.0))
    throw std::invalid_argument("gait: zmp_transfer_early must be in [0, 1]");
  if (!(p.dt_s > 0.0)) throw std::invalid_argument("gait: dt must be > 0");
  if (!(p.double_support_s > 0.0)) throw std::invalid_argument("gait: double_support must be > 0");
  if (!(p.step_time_s > p.double_support_s + p.dt_s)) {
    throw std::invalid_argument("gait: step_time must exceed double_support by at least a tick");
  }
  if (!(p.com_height_m > 0.0)) throw std::invalid_argument("gait: com_height must be > 0");
  if (!(p.swing_height_m >= 0.0)) throw std::invalid_argument("gait: swing_height must be >= 0");
  if (!(p.swing_vertical_fraction >= 0.0 && p.swing_vertical_fraction < 0.5))
    throw std::invalid_argument("gait: swing_vertical must be in [0, 0.5)");
  if (!(p.preview_s >= p.dt_s)) throw std::invalid_argument("gait: preview must be >= dt");
  if (!(p.gravity_mps2 > 0.0)) throw std::invalid_argument("gait: gravity must be > 0");
  return p;
}

int previewSamples(const GaitParams& p) {
  return static_cast<int>(std::lround(p.preview_s / p.dt_s));
}

PreviewGains gainsFor(const GaitParams& p) {
  const CartTable model{p.dt_s, p.com_height_m, p.gravity_mps2};
  const PreviewWeights weights{p.zmp_error_weight,
                               p.jerk_rate_weight.value_or(defaultJerkRateWeight(p.dt_s))};
  return computePreviewGains(model, weights, previewSamples(p));
}

FootState standing(const FootPose& pose) {
  FootState state;
  state.pose = pose;
  return state;
}

// where p lies from the left foot's load point (0) to the right's (1), clamped
double shareBetween(const Eigen::Vector2d& left, const Eigen::Vector2d& right,
                    const Eigen::Vector2d& p) {
  const Eigen::Vector2d seg = right - left;
  if (seg.squaredNorm() < 1e-12) return 0.5;
  return std::clamp((p - left).dot(seg) / seg.squaredNorm(), 0.0, 1.0);
}

}  // namespace

double defaultJerkRateWeight(double dt_s) {
  constexpr double kKajitaR = 1e-6;    // Kajita 2003, with Qe = 1
  constexpr double kKajitaT_s = 5e-3;  // [s]
  return kKajitaR * (kKajitaT_s / dt_s) * (kKajitaT_s / dt_s);
}

GaitPlanner::GaitPlanner(const GaitParams& params, const WalkRequest& walk)
    : params_(validated(params)),
      p_W_com0_(walk.p_W_com0),
      queue_(walk.left0, walk.right0, walk.first_swing, walk.steps),
      schedule_(params.step_time_s, params.double_support_s, queue_.numSteps()),
      zmp_(queue_.footsteps(), schedule_, p_W_com0_.head<2>()),
      com_z_(queue_.footsteps(), schedule_, p_W_com0_.z(), params.com_height_m,
             params.com_height_lag_s, params.com_dip_m),
      pelvis_pitch_(torsoLeanProfile(queue_.footsteps(), schedule_, params.torso_lean)),
      gains_(gainsFor(params)),
      controller_(CartTable{params.dt_s, params.com_height_m, params.gravity_mps2}, gains_),
      window_(previewSamples(params) + 1) {
  controller_.reset(p_W_com0_.head<2>());
  rebuild();
}

void GaitPlanner::rebuild() {
  // the schedule, references and preview window all follow from the footsteps
  schedule_ = GaitSchedule(params_.step_time_s, params_.double_support_s, queue_.numSteps());
  const std::vector<Footstep>& feet = queue_.footsteps();
  std::vector<Footstep> zmp_points = feet;
  for (size_t i = 0; i < zmp_points.size(); ++i) {
    Footstep& f = zmp_points[i];
    const double x = params_.zmp_offset_x_m +
                     (i + 1 < feet.size() && stepsDownAhead(feet[i].pose, feet[i + 1].pose)
                          ? params_.zmp_shift_step_down_m
                          : 0.0);
    f.pose.p_W += f.pose.R_W() * Eigen::Vector3d(x, 0, 0);
  }
  // a heel rising before lift-off bears nothing the ground can hold at its sole centre: the
  // reference's move onto the other foot ends that share of the rise early
  // (none on one level, where the quantity is 0: the paper's moves)
  std::vector<double> early;
  if (params_.zmp_transfer_early > 0.0) early.assign(static_cast<size_t>(schedule_.numSteps()) + 1, 0.0);
  for (int n = 0; n < schedule_.numSteps() && !early.empty(); ++n) {
    const ToeOff lift = toeOffOf(n + 1);
    if (!lift.reversed || lift.stance_heel_rise)
      early[static_cast<size_t>(n)] =
          std::min(params_.zmp_transfer_early * std::max(lift.lead_s, 0.0),
                   kMaxTransferCut * params_.double_support_s);
  }
  zmp_ = ZmpReference(zmp_points, schedule_, p_W_com0_.head<2>(), std::move(early));
  const double now = scheduleTime(time());
  const QuinticState before = comHeightAt(now);
  com_z_ = ComHeightProfile(queue_.footsteps(), schedule_, p_W_com0_.z(), params_.com_height_m,
                            params_.com_height_lag_s, params_.com_dip_m);
  const QuinticState after = com_z_.at(now);
  const QuinticState jump{before.pos - after.pos, before.vel - after.vel, before.acc - after.acc};
  if (jump.pos != 0.0 || jump.vel != 0.0 || jump.acc != 0.0)
    com_z_blend_ = HeightBlend{now, Quintic(params_.step_time_s, jump, {0.0, 0.0, 0.0})};
  pelvis_pitch_ = torsoLeanProfile(queue_.footsteps(), schedule_, params_.torso_lean);
  for (int j = 0; j < window_.size(); ++j) {
    const Phase phase = schedule_.at(scheduleTime(static_cast<double>(tick_ + j) * params_.dt_s));
    const Eigen::Vector2d p = zmp_.at(phase);
    const std::optional<Eigen::Vector2d> rate =
        j > 0 ? zmp_.rampRateBetween(far_phase_, phase) : std::nullopt;
    if (rate) {
      window_.set(j, p, *rate * params_.dt_s);
    } else {
      window_.set(j, p);
    }
    far_phase_ = phase;
  }
}

QuinticState GaitPlanner::comHeightAt(double t_s) const {
  QuinticState z = com_z_.at(t_s);
  if (com_z_blend_ && t_s >= com_z_blend_->from_s) {
    const QuinticState b = com_z_blend_->share.evaluate(t_s - com_z_blend_->from_s);
    z.pos += b.pos;
    z.vel += b.vel;
    z.acc += b.acc;
  }
  return z;
}

void GaitPlanner::pushFarSample() {
  // inside a double support's move the change is its rate times dt, so the window holds the
  // move as one run of equal change (PreviewWindow) instead of one per sample
  const Phase phase = schedule_.at(
      scheduleTime(static_cast<double>(tick_ + window_.size() - 1) * params_.dt_s));
  const Eigen::Vector2d p = zmp_.at(phase);
  if (const std::optional<Eigen::Vector2d> rate = zmp_.rampRateBetween(far_phase_, phase)) {
    window_.push(p, *rate * params_.dt_s);
  } else {
    window_.push(p);
  }
  far_phase_ = phase;
}

void GaitPlanner::replaceFutureSteps(const StepCommand& command) {
  queue_.apply(command);
  rebuild();
}

void GaitPlanner::replaceFutureSteps(std::vector<StepParams> steps) {
  // once the final double support has begun the ZMP is heading for the final midpoint
  const bool closing =
      (last_phase_.kind == PhaseKind::kEnd ||
       (last_phase_.kind == PhaseKind::kDouble && last_phase_.step == schedule_.numSteps()));
  if (closing && !steps.empty()) {
    throw std::logic_error("replaceFutureSteps: the walk is already closing, cannot add steps");
  }
  queue_.replaceFuture(std::move(steps));
  rebuild();
}

FootState GaitPlanner::swingFoot(int step, double t_s) {
  // one trajectory per step, built when it lifts; a shifted landing is blended in on top
  if (!swing_ || swing_step_ != step) {
    const std::vector<Footstep>& feet = queue_.footsteps();
    swing_.emplace(feet[step - 1].pose, feet[step + 1].pose, schedule_.singleSupportTime(),
                   params_.swing_height_m, params_.swing_vertical_fraction);
    swing_step_ = step;
    blends_.clear();
  }
  FootState flat = swing_->evaluate(t_s);
  const double T = schedule_.singleSupportTime();
  for (const LandingBlend& b : blends_) {
    const QuinticState s = b.share.evaluate(t_s - b.from_s);
    flat.pose.p_W += s.pos * b.shift;
    flat.v_W += s.vel * b.shift;
  }
  return applyToeOff(flat, t_s, T, toeOffOf(step));
}

ToeOff GaitPlanner::toeOffOf(int step) const {
  ToeOff toe = params_.toe_off;
  if (!toe.reversed || !(toe.reversed_only_down || toe.reversed_only_backward)) return toe;
  // A started step keeps the choice made while it flew: a landing moved mid-swing (a push
  // caught, shiftSwingLanding) must not switch its profile, and the foot's pitch with it.
  // Steps not started follow their footsteps, commands included.
  const bool started = step >= 1 && step <= queue_.numStarted();
  if (started) {
    const auto kept = toe_off_of_started_.find(step);
    if (kept != toe_off_of_started_.end()) return kept->second;
  }
  const std::vector<Footstep>& feet = queue_.footsteps();
  if (step < 0 || static_cast<size_t>(step) + 1 >= feet.size()) {
    toe.reversed = false;  // no such landing
    return toe;
  }
  const FootPose& stance = feet[static_cast<size_t>(step)].pose;
  const FootPose& landing = feet[static_cast<size_t>(step) + 1].pose;
  const bool back = toe.reversed_only_backward && stepsBehind(stance, landing);
  toe.reversed = back || (toe.reversed_only_down && stepsDown(stance, landing));
  // a step back whose foot lifts from behind the stance foot (the first after steps
  // forwards) lifts with its heel rising too, as a step forwards does
  if (back && step >= 1 && stepsBehind(stance, feet[static_cast<size_t>(step) - 1].pose))
    toe.stance_heel_rise = true;
  if (started) toe_off_of_started_.emplace(step, toe);
  return toe;
}

int GaitPlanner::flyingStep(const char* caller) {
  if (last_phase_.kind != PhaseKind::kSingle || timeToLanding() <= 0)
    throw std::logic_error(std::string(caller) + ": no foot is flying");
  swingFoot(last_phase_.step, last_phase_.t_s);  // the trajectory exists before it is blended
  return last_phase_.step;
}

void GaitPlanner::shiftSwingLanding(const Eigen::Vector3d& shift) {
  const int step = flyingStep("shiftSwingLanding");
  // 0 -> 1 from now to landing, at rest at both ends
  blends_.push_back(
      {last_phase_.t_s, shift,
       Quintic(schedule_.singleSupportTime() - last_phase_.t_s, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0})});
  queue_.shiftLanding(step, shift);
  rebuild();
}

void GaitPlanner::raiseSwing(double height_m) {
  flyingStep("raiseSwing");
  const double t0 = last_phase_.t_s, T = schedule_.singleSupportTime();
  const double mid = 0.5 * (t0 + T);
  const Eigen::Vector3d up(0.0, 0.0, height_m);
  blends_.push_back({t0, up, Quintic(mid - t0, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0})});
  blends_.push_back({mid, -up, Quintic(T - mid, {0.0, 0.0, 0.0}, {1.0, 0.0, 0.0})});
  rebuild();
}

double GaitPlanner::timeToLanding() const {
  if (last_phase_.kind != PhaseKind::kSingle) return 0.0;
  return last_phase_.duration_s - last_phase_.t_s;
}

// the schedule's rate 1 − b(t), b rising 0 → 1 over kHoldRamp_s as 3x² − 2x³, 1 while stopped,
// falling back; the delay is b's integral (of the rise r·(x³ − x⁴/2), r/2 in all)
double GaitPlanner::Hold::delay(double t_s) const {
  const double r = kHoldRamp_s;
  const auto rise = [](double x) { return x * x * x - 0.5 * x * x * x * x; };
  double x = (t_s - from_s) / r;
  if (x <= 0) return 0.0;
  if (x < 1) return r * rise(x);
  double d = 0.5 * r;
  const double stopped = t_s - from_s - r;
  if (stopped < stop_s) return d + stopped;
  d += stop_s;
  x = (stopped - stop_s) / r;
  if (x < 1) return d + r * (x - rise(x));
  return d + 0.5 * r;
}

double GaitPlanner::scheduleTime(double t_s) const {
  double delay = 0.0;
  for (const Hold& h : holds_) delay += h.delay(t_s);
  return t_s - delay;
}

double GaitPlanner::heldTime() const { return time() - scheduleTime(time()); }

double GaitPlanner::timeToLiftOff(const Phase& phase, double t_s) const {
  if (phase.kind != PhaseKind::kDouble || phase.step >= schedule_.numSteps()) return -1.0;
  return schedule_.singleSupportBegin(phase.step + 1) - scheduleTime(t_s);
}

void GaitPlanner::holdLiftOff(double duration_s) {
  if (!holds_.empty()) {
    Hold& h = holds_.back();
    const double t = time();
    const double stopped_from = h.from_s + kHoldRamp_s;
    if (t >= stopped_from && t <= stopped_from + h.stop_s + 0.5 * params_.dt_s) {
      h.stop_s += duration_s;
      rebuild();
      return;
    }
  }
  const double to_lift = timeToLiftOff();
  if (to_lift < 0 || to_lift > 0.5 * kHoldRamp_s + 1.5 * params_.dt_s)
    throw std::logic_error("holdLiftOff: no lift-off within the hold's slowing");
  holds_.push_back({time(), duration_s});
  rebuild();
}

GaitSample GaitPlanner::step() {
  const double t = scheduleTime(time());
  const Phase phase = schedule_.at(t);
  const std::vector<Footstep>& feet = queue_.footsteps();

  // a step is fixed from the tick its swing foot lifts
  if (phase.kind != PhaseKind::kStart) queue_.markStarted(phase.step);
  last_phase_ = phase;

  GaitSample sample;
  sample.t_s = time();
  sample.phase = phase;

  // the feet: which one stands where, and the swing foot's state
  const int n = phase.step;
  const int older = phase.kind == PhaseKind::kStart ? 0 : n;  // feet[older], feet[older + 1]
  const FootState stance = standing(feet[older].pose);
  FootState other = standing(feet[older + 1].pose);
  const bool stance_is_left = feet[older].side == Side::kLeft;
  if (phase.kind == PhaseKind::kSingle) {
    other = swingFoot(n, phase.t_s);
    sample.support = stance_is_left ? SupportPhase::kLeft : SupportPhase::kRight;
  }
  // the foot that lifts next raises its heel in the last toe_off.lead_s before lift-off
  FootState standing_foot = stance;
  const bool before_lift = phase.kind == PhaseKind::kStart || phase.kind == PhaseKind::kDouble;
  const double to_lift_s = phase.duration_s - phase.t_s;
  // (its step is older + 1; reversed, only with stance_heel_rise: a foot that lands on its toe
  // lifts flat otherwise)
  const ToeOff lifting = toeOffOf(older + 1);
  const bool heel_rises = !lifting.reversed || lifting.stance_heel_rise;
  if (heel_rises && before_lift && older + 1 <= schedule_.numSteps() && lifting.lead_s > 0 &&
      to_lift_s < lifting.lead_s) {
    standing_foot = applyToeOff(stance, -to_lift_s, schedule_.singleSupportTime(), lifting);
  }
  // reversed: the foot that has just landed on its toe (in step n) lowers its heel
  const ToeOff landed = toeOffOf(n);
  if (landed.reversed && phase.kind == PhaseKind::kDouble && n >= 1 &&
      phase.t_s < landed.lead_s) {
    other = applyToeOff(other, schedule_.singleSupportTime() + phase.t_s,
                        schedule_.singleSupportTime(), landed);
  }
  sample.left = stance_is_left ? standing_foot : other;
  sample.right = stance_is_left ? other : standing_foot;

  if (sample.support == SupportPhase::kDouble) {
    // measured between the feet's ZMP points on the ground (a rising heel's pose has moved)
    const Eigen::Vector2d p_stance = zmp_.footPoint(older), p_other = zmp_.footPoint(older + 1);
    sample.right_share = stance_is_left ? shareBetween(p_stance, p_other, window_.front())
                                        : shareBetween(p_other, p_stance, window_.front());
  } else {
    sample.right_share = sample.support == SupportPhase::kRight ? 1.0 : 0.0;
  }

  // the COM: x, y from the preview controller, z following the support
  const QuinticState z = comHeightAt(t);
  sample.zmp_ref_W = window_.front();
  sample.p_W_com << controller_.position(), z.pos;
  sample.v_W_com << controller_.velocity(), z.vel;
  sample.a_W_com << controller_.acceleration(), z.acc;
  sample.pelvis_pitch_rad = pelvis_pitch_.at(t).pos;

  // advance the controller and slide the window one tick on
  controller_.update(window_);
  ++tick_;
  pushFarSample();
  return sample;
}

// TwoStagePlanner::finished() repeats these tests on a sample: keep the two in step
bool GaitPlanner::finished() const {
  const double t = scheduleTime(time());
  if (schedule_.at(t).kind != PhaseKind::kEnd) return false;
  return (controller_.position() - zmp_.finalPoint()).norm() < kRestPosition_m &&
         controller_.velocity().norm() < kRestVelocity_mps &&
         controller_.acceleration().norm() < kRestAcceleration_mps2 &&
         std::abs(comHeightAt(t).vel) < kRestVelocity_mps;
}

std::vector<GaitSample> planWalk(const GaitParams& params, const WalkRequest& walk,
                                 double max_settle_s) {
  GaitPlanner planner(params, walk);
  std::vector<GaitSample> samples;
  const double give_up_s = planner.schedule().endBegin() + max_settle_s;
  constexpr double kTypicalSettle_s = 3.0;
  samples.reserve(
      static_cast<std::size_t>((give_up_s - max_settle_s + kTypicalSettle_s) / params.dt_s));
  while (!planner.finished()) {
    if (planner.time() > give_up_s) {
      throw std::runtime_error("planWalk: the COM did not settle after the last step");
    }
    samples.push_back(planner.step());
  }
  samples.push_back(planner.step());
  return samples;
}

}  // namespace lag
