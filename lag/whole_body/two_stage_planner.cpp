#include "lag/whole_body/two_stage_planner.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "lag/model/motion_rates.hpp"
#include "lag/whole_body/ring_queue.hpp"

namespace lag {
namespace {

// adds the time from its construction to its end to *seconds (nothing when null)
class ScopedSeconds {
 public:
  explicit ScopedSeconds(double* seconds) : seconds_(seconds) {
    if (seconds_) start_ = std::chrono::steady_clock::now();
  }
  ~ScopedSeconds() {
    if (seconds_)
      *seconds_ +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  double* seconds_;
  std::chrono::steady_clock::time_point start_{};
};

}  // namespace

// The first stage one horizon ahead, its whole-body motion, and the second preview stage.
// The whole-body motion is solved only every kEvery ticks: the multibody ZMP error changes
// over tens of milliseconds (a swing's acceleration and braking), so it is sampled 10 ms
// apart, with central differences over those samples, and interpolated linearly between
// them; that is a tenth of the whole-body solves and inverse dynamics of every tick.
struct TwoStagePlanner::Lookahead {
  static constexpr int kEvery = 10;  // [ticks]

  Lookahead(const GaitPlanner& first, const WholeBodyModel& m)
      : model(m),
        ahead(first),
        solver(*m.tree, m.layout, m.params),
        second(first.cartTable(), first.gains()),
        errors(static_cast<int>(first.gains().Gp.size()) + 1) {
    second.reset(Eigen::Vector2d::Zero());
  }

  Eigen::Vector2d errorOf(const GaitSample& s, const Configuration& c) {
    feedForwardTorques(*model.tree, model.feet, c, v, vd, s.support, ws, dyn, s.right_share);
    return s.zmp_ref_W - dyn.cop_W;
  }

  // the multibody ZMP error at the middle of the three solved samples, kEvery ticks apart
  Eigen::Vector2d middleError() {
    const double h = kEvery * ahead.params().dt_s;
    const int middle = (newest + 2) % 3, oldest = (newest + 1) % 3;
    centralRates(config[oldest], config[middle], config[newest], h, v, vd);
    return errorOf(sample[middle], config[middle]);
  }

  // the whole-body configuration of one first-stage sample, noting a foot out of reach
  Configuration solve(const GaitSample& s) {
    const WholeBodyReference ref = solver.solve(s);
    if (!unreachable) unreachable = unreachableFoot(ref, s);
    return ref.config;
  }

  // starts the solved samples at `anchor` (whose error is `anchor_error`); errors then
  // come out for the ticks after it
  void anchorAt(const GaitSample& anchor, const Eigen::Vector2d& anchor_error) {
    pending.clear();
    newest = 0;
    solved = 1;
    since = 0;
    sample[0] = anchor;
    config[0] = solve(anchor);
    last_error = anchor_error;
  }

  // one first-stage tick further ahead; every kEvery ticks one more whole-body solve, and
  // the errors of the kEvery ticks up to the middle solved sample
  void tick() {
    upcoming.push_back(ahead.step());
    const GaitSample& s = upcoming.back();
    if (++since < kEvery) return;
    since = 0;
    newest = (newest + 1) % 3;
    sample[newest] = s;
    config[newest] = solve(s);
    if (++solved < 3) return;
    const Eigen::Vector2d e = middleError();
    const Eigen::Vector2d slope = (e - last_error) / kEvery;  // per tick
    for (int j = 1; j <= kEvery; ++j)
      pending.push_back({last_error + (e - last_error) * (static_cast<double>(j) / kEvery), slope});
    last_error = e;
  }

  // the next tick's error, and its change from the tick before (the stretch's slope)
  struct Error {
    Eigen::Vector2d e, change;
  };
  Error next() {
    while (pending.empty()) tick();
    const Error e = pending.front();
    pending.pop_front();
    return e;
  }

  WholeBodyModel model;
  GaitPlanner ahead;
  WholeBodyReferenceSolver solver;
  PreviewController second;
  PreviewWindow errors;                 // e(k), ..., e(k + N)
  RingQueue<Error> pending;  // errors of the ticks after the window, in order
  // the first stage's samples from the planner's time() on, as `ahead` computed them: what
  // TwoStagePlanner::now_ would compute next (see there)
  RingQueue<GaitSample> upcoming;
  Eigen::Vector2d last_error = Eigen::Vector2d::Zero();
  GaitSample sample[3];  // the last three solved samples, kEvery ticks apart
  Configuration config[3];
  int newest = 0, solved = 0, since = 0;
  std::optional<UnreachableFoot> unreachable;  // the first met since the last restart
  SupportWorkspace ws;
  SupportDynamics dyn;
  Eigen::VectorXd v, vd;
};

TwoStagePlanner::TwoStagePlanner(const GaitParams& params, const WalkRequest& walk,
                                 std::optional<WholeBodyModel> model)
    : now_(params, walk) {
  if (!model) return;
  if (model->tree == nullptr || !model->tree->floating())
    throw std::invalid_argument("TwoStagePlanner: the whole-body model needs a floating tree");
  lookahead_ = std::make_unique<Lookahead>(now_, *model);
  restartLookahead();
}

TwoStagePlanner::~TwoStagePlanner() = default;

void TwoStagePlanner::catchUp() const {
  for (; behind_ > 0; --behind_) now_.step();
  behind_started_ = 0;
}

void TwoStagePlanner::restartLookahead() {
  const ScopedSeconds timed(lookahead_seconds_);
  Lookahead& la = *lookahead_;
  catchUp();
  la.ahead = now_;
  la.unreachable.reset();  // the steps ahead may have changed: look again
  la.upcoming.clear();
  const int size = la.errors.size();
  if (!have_last_) {
    // the walk's start, at rest: sample 0's error is the static one, e(0)
    la.upcoming.push_back(la.ahead.step());
    const GaitSample first = la.upcoming.back();
    const Configuration c = la.solve(first);
    la.v = Eigen::VectorXd::Zero(c.q.size() + 6);
    la.vd = la.v;
    const Eigen::Vector2d e0 = la.errorOf(first, c);
    la.anchorAt(first, e0);
    la.errors.set(0, e0);
    for (int i = 1; i < size; ++i) {
      const Lookahead::Error next = la.next();
      la.errors.set(i, next.e, next.change);
    }
    return;
  }
  // from the last sample given out (tick k − 1), its error taken as the window's front
  la.anchorAt(last_, la.errors.front());
  for (int i = 0; i < size; ++i) {
    const Lookahead::Error next = la.next();
    la.errors.set(i, next.e, next.change);
  }
}

GaitSample TwoStagePlanner::step() {
  GaitSample s;
  if (lookahead_ && !lookahead_->upcoming.empty()) {
    // the look-ahead computed this sample already (now_ falls one more tick behind); the
    // markStarted that now_.step() would make is kept aside until now_ catches up
    s = lookahead_->upcoming.front();
    lookahead_->upcoming.pop_front();
    ++behind_;
    if (s.phase.kind != PhaseKind::kStart) behind_started_ = std::max(behind_started_, s.phase.step);
  } else {
    catchUp();
    s = now_.step();
  }
  last_ = s;
  have_last_ = true;
  if (!lookahead_) return s;
  const ScopedSeconds timed(lookahead_seconds_);
  Lookahead& la = *lookahead_;
  s.p_W_com.head<2>() += la.second.position();
  s.v_W_com.head<2>() += la.second.velocity();
  s.a_W_com.head<2>() += la.second.acceleration();
  la.second.update(la.errors);
  const Lookahead::Error next = la.next();
  la.errors.push(next.e, next.change);
  return s;
}

void TwoStagePlanner::replaceFutureSteps(std::vector<StepParams> steps) {
  catchUp();
  now_.replaceFutureSteps(std::move(steps));
  if (lookahead_) restartLookahead();
}

void TwoStagePlanner::shiftSwingLanding(const Eigen::Vector3d& shift) {
  catchUp();
  now_.shiftSwingLanding(shift);
  if (lookahead_) restartLookahead();
}

void TwoStagePlanner::raiseSwing(double height_m) {
  catchUp();
  now_.raiseSwing(height_m);
  if (lookahead_) restartLookahead();
}

void TwoStagePlanner::holdLiftOff(double duration_s) {
  catchUp();
  now_.holdLiftOff(duration_s);
  if (lookahead_) restartLookahead();
}

double TwoStagePlanner::timeToLiftOff() const {
  if (behind_ == 0) return now_.timeToLiftOff();
  // of the last sample's phase, which now_ would have, without catching up: the controller
  // asks every tick, and catching up would step the first stage each tick (the one saving of
  // handing out the look-ahead's samples)
  return now_.timeToLiftOff(last_.phase, time());
}

double TwoStagePlanner::timeToLanding() const {
  if (behind_ == 0) return now_.timeToLanding();
  // GaitPlanner::timeToLanding() of the last sample's phase, which now_ would have
  const Phase& phase = last_.phase;
  if (phase.kind != PhaseKind::kSingle) return 0.0;
  return phase.duration_s - phase.t_s;
}

bool TwoStagePlanner::finished() const {
  if (behind_ > 0 && lookahead_ && !lookahead_->upcoming.empty()) {
    // GaitPlanner::finished() of now_ caught up, without catching up: its cart state is what
    // the next sample reports (p, v, a of x, y, and the COM height's rate at that time), so
    // the same tests on the same numbers (keep in step with GaitPlanner::finished)
    if (now_.schedule().at(now_.scheduleTime(time())).kind != PhaseKind::kEnd) return false;
    const GaitSample& next = lookahead_->upcoming.front();
    const Eigen::Vector2d position = next.p_W_com.head<2>(), velocity = next.v_W_com.head<2>(),
                          acceleration = next.a_W_com.head<2>();
    if (!((position - now_.zmpReference().finalPoint()).norm() < kRestPosition_m &&
          velocity.norm() < kRestVelocity_mps && acceleration.norm() < kRestAcceleration_mps2 &&
          std::abs(next.v_W_com.z()) < kRestVelocity_mps))
      return false;
  } else if (!now_.finished()) {
    return false;
  }
  if (!lookahead_) return true;
  const PreviewController& c = lookahead_->second;
  return c.position().norm() < kRestPosition_m && c.velocity().norm() < kRestVelocity_mps &&
         c.acceleration().norm() < kRestAcceleration_mps2;
}

Eigen::Vector2d TwoStagePlanner::zmpError() const {
  return lookahead_ ? lookahead_->errors.front() : Eigen::Vector2d::Zero();
}

const std::optional<UnreachableFoot>& TwoStagePlanner::unreachableAhead() const {
  static const std::optional<UnreachableFoot> kNone;
  return lookahead_ ? lookahead_->unreachable : kNone;
}

}  // namespace lag
