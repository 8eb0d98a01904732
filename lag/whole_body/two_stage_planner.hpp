// The LAG gait planner with Kajita's second preview stage (Kajita et al., ICRA 2003, §IV):
// the COM the cart-table plans is corrected so that the ZMP of the *whole-body* motion, and
// not only the cart's, follows the reference.
//
// Why: the cart-table ignores the legs' own momentum. At 0.6 s steps the swing leg's
// acceleration after lift-off and its braking before landing move the ZMP the planned
// whole-body motion needs 6–8 cm off the reference (lag's inverse dynamics on the plan), which
// is most of a 0.11 m half-sole.
//
// How, online: a second copy of the first stage runs one preview horizon ahead of the
// output. Each of its samples is turned into the whole-body reference and its inverse
// dynamics, giving the multibody ZMP p_dyn; the error e = p_ref − p_dyn over the horizon
// feeds a second preview controller (same cart-table, same gains) whose COM offset Δx makes
// a cart ZMP ≈ e. The output is the first stage's sample with Δx (and its rates) added to the
// COM's x, y. A step change re-runs the look-ahead from the current tick (one horizon of
// whole-body solves, tens of milliseconds); the correction's state is untouched, so the COM
// stays continuous.
#pragma once

#include <algorithm>
#include <memory>
#include <optional>
#include <vector>

#include "lag/planning/gait_planner.hpp"
#include "lag/planning/preview_window.hpp"
#include "lag/whole_body/foot_reach.hpp"
#include "lag/whole_body/support_torques.hpp"
#include "lag/whole_body/whole_body_reference.hpp"

namespace lag {

// What the second stage needs to compute the multibody ZMP of a planned sample.
struct WholeBodyModel {
  const KinematicTree* tree = nullptr;  // floating base; must outlive the planner
  WholeBodyLayout layout;
  WholeBodyParams params;
  FootSites feet;
};

class TwoStagePlanner {
 public:
  // Without a model it is the first stage alone (the paper's planner).
  // Throws std::invalid_argument on bad parameters, as GaitPlanner does.
  TwoStagePlanner(const GaitParams& params, const WalkRequest& walk,
                  std::optional<WholeBodyModel> model);
  ~TwoStagePlanner();

  // the (corrected) sample at time(), then one tick on
  GaitSample step();
  // GaitPlanner::replaceFutureSteps, then the look-ahead again from now
  void replaceFutureSteps(std::vector<StepParams> steps);
  // GaitPlanner::shiftSwingLanding, then the look-ahead again from now
  void shiftSwingLanding(const Eigen::Vector3d& shift);
  // GaitPlanner::raiseSwing, then the look-ahead again from now
  void raiseSwing(double height_m);
  double timeToLanding() const;
  // GaitPlanner::holdLiftOff, then the look-ahead again from now
  void holdLiftOff(double duration_s);
  // GaitPlanner::timeToLiftOff as now_ caught up would give it, without catching it up
  double timeToLiftOff() const;
  double heldTime() const { return time() - now_.scheduleTime(time()); }
  // the first stage at rest and the correction settled
  bool finished() const;

  bool corrected() const { return lookahead_ != nullptr; }
  // as GaitPlanner::time() of now_ caught up (the same product, so the same bits)
  double time() const { return static_cast<double>(now_.tick() + behind_) * now_.params().dt_s; }
  const GaitParams& params() const { return now_.params(); }
  // stepping changes neither the schedule nor the footsteps: now_'s are current while behind
  const GaitSchedule& schedule() const { return now_.schedule(); }
  const std::vector<Footstep>& footsteps() const { return now_.footsteps(); }
  int numStartedSteps() const { return std::max(now_.numStartedSteps(), behind_started_); }
  // the multibody ZMP error p_ref − p_dyn of the first stage at time() [m]
  Eigen::Vector2d zmpError() const;
  // The first foot out of reach that the look-ahead's whole-body solves met since it last
  // (re)started. From the tick it is met on, the correction carries the ZMP of a leg that
  // misses its foot: the samples given out after it are not to be trusted.
  const std::optional<UnreachableFoot>& unreachableAhead() const;

  // Adds the seconds the look-ahead takes (in step() and its restarts) to *seconds, for the
  // bench's per-part breakdown; null (the default) reads no clock.
  void timeLookaheadInto(double* seconds) { lookahead_seconds_ = seconds; }

 private:
  struct Lookahead;
  void restartLookahead();
  // steps now_ up to the last sample given out
  void catchUp() const;

  // The first stage at time(), or behind_ ticks short of it. The look-ahead's copy of the
  // first stage has already computed every sample of the coming horizon, bit for bit the
  // sample now_ would compute (the same planner state stepped the same way), so step() hands
  // those out and now_ is stepped only when its own state is needed: a restart of the
  // look-ahead, a step change, the walk's end. That saves one first-stage tick (its preview
  // update over the whole horizon) per control tick. Mutable: catching up changes no result.
  mutable GaitPlanner now_;
  mutable long behind_ = 0;
  mutable int behind_started_ = 0;        // StepQueue::markStarted of the ticks behind
  std::unique_ptr<Lookahead> lookahead_;  // null: no second stage
  GaitSample last_;                       // the first stage's last sample given out
  bool have_last_ = false;
  double* lookahead_seconds_ = nullptr;
};

}  // namespace lag
