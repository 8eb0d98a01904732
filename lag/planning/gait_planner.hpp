// The LAG planner: footsteps, swing feet, ZMP reference and COG, one control tick at a time.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "lag/planning/com_height.hpp"
#include "lag/footsteps/foot_pose.hpp"
#include "lag/footsteps/footsteps.hpp"
#include "lag/gait/gait_schedule.hpp"
#include "lag/planning/preview_control.hpp"
#include "lag/planning/preview_window.hpp"
#include "lag/math/quintic.hpp"
#include "lag/footsteps/step_queue.hpp"
#include "lag/gait/swing_trajectory.hpp"
#include "lag/gait/toe_off.hpp"
#include "lag/gait/torso_lean.hpp"
#include "lag/planning/zmp_reference.hpp"

namespace lag {

struct GaitParams {
  double step_time_s = 0.8;       // [s] whole step: single support + double support
  double double_support_s = 0.2;  // [s]
  double com_height_m = 0.72;     // [m] Zc, COM height above the support foot
  double swing_height_m = 0.04;   // [m] swing apex above the higher of lift-off and landing
  // of the single support, that a swing between levels moves only vertically: first on a
  // step up, last on a step down (SwingTrajectory); 0 keeps the paper's all-axes swing
  double swing_vertical_fraction = 0.0;
  double preview_s = 1.6;         // [s] preview horizon
  double dt_s = 0.001;            // [s] planner tick, also the preview controller's sample time
  double gravity_mps2 = 9.81;     // [m/s²]
  double zmp_error_weight = 1.0;  // Qe of the preview cost
  // R of the preview cost; unset: defaultJerkRateWeight(dt_s)
  std::optional<double> jerk_rate_weight;
  ToeOff toe_off;  // of the swing foot; the default (0) keeps it flat, as the paper does
  // [m] where in each foot the ZMP reference sits, along the foot's x axis from the sole
  // centre (the paper's P^n is the foot frame's origin; 0 keeps it at the sole centre). A
  // point nearer the ankle keeps the trailing ankle within the legs' reach on long steps.
  double zmp_offset_x_m = 0.0;
  // [m] further along the foot's x axis (positive: towards the toe) for a support foot whose
  // swing lands ahead of it on a lower level, as a stair facing down: the COM then moves
  // over the stance toe, nearer the tread below, so that the lead leg reaches down to it.
  // The other feet keep zmp_offset_x_m: the lead foot, once down, carries the COM back
  // nearer the trailing foot still on the tread above.
  double zmp_shift_step_down_m = 0.0;
  // [s] a rise of the COM height starts this much later, a descent this much earlier, than
  // centred on the double support (ComHeightProfile)
  double com_height_lag_s = 0.0;
  // [m] per step, com_dip_m[n − 1] for step n (missing: 0): the COM lowered that much at the
  // middle of step n's double support, in a smooth dip from the middle of its single support
  // to the middle of the next (ComHeightProfile). For long steps, whose legs stretch at the
  // landing and at the next lift-off: the hip lowered there alone keeps both feet in reach.
  // They follow the step numbers: a replaceFutureSteps that changes how many steps there are
  // leaves each dip on the step of its number.
  std::vector<double> com_dip_m;
  // [0, 1] how much of the heel's rise before each lift-off the ZMP reference's move onto the
  // other foot ends early (ZmpReference): 0 the paper's move over the whole double support, 1
  // the lifting foot unloaded from the moment its heel leaves the ground. A sole turning about
  // its toe bears only there, and the run's trailing foot sheds most of its share in the heel
  // rise's first 25-30 ms (on the flat and up stairs) unless the ankle pushes the toe down.
  double zmp_transfer_early = 0.0;
  TorsoLean torso_lean;  // the pelvis's lean into slopes; the default keeps it upright
};

// Kajita's R = 1e-6 at T = 5 ms, rescaled to dt. The cost sums Qe·e² + R·Δu² per sample with
// Δu ≈ T·u̇, so the same continuous-time trade-off (and the same closed loop) needs R ∝ 1/T².
double defaultJerkRateWeight(double dt_s);

// The walk to plan: the feet and COM where the robot stands, and the steps.
struct WalkRequest {
  FootPose left0;                                          // sole centre of the left foot
  FootPose right0;                                         // sole centre of the right foot
  Eigen::Vector3d p_W_com0 = Eigen::Vector3d(0, 0, 0.72);  // [m] standing COM, at rest
  std::vector<StepParams> steps;
  Side first_swing = Side::kLeft;
};

enum class SupportPhase { kDouble, kLeft, kRight };

// Everything the controller needs at one tick.
struct GaitSample {
  double t_s = 0.0;  // [s]
  Phase phase;       // start / single / double / end, with the step number
  SupportPhase support = SupportPhase::kDouble;
  Eigen::Vector2d zmp_ref_W = Eigen::Vector2d::Zero();  // [m]
  Eigen::Vector3d p_W_com = Eigen::Vector3d::Zero();    // [m]
  Eigen::Vector3d v_W_com = Eigen::Vector3d::Zero();    // [m/s]
  Eigen::Vector3d a_W_com = Eigen::Vector3d::Zero();    // [m/s²]
  FootState left;                                       // sole centre
  FootState right;
  // the share of the weight the plan puts on the right foot: 1 / 0 in right / left single
  // support; with both feet down, where the ZMP reference lies between the feet's ZMP points
  // (so it reaches 0 or 1 exactly when a foot lifts)
  double right_share = 0.5;
  // [rad] the pelvis's pitch, positive leaning forward (GaitParams::torso_lean)
  double pelvis_pitch_rad = 0.0;
};

// "At rest" for finished() (here and in TwoStagePlanner): well inside the bench's 1 mm and
// 1 mm/s final checks.
inline constexpr double kRestPosition_m = 1e-4;
inline constexpr double kRestVelocity_mps = 1e-4;
inline constexpr double kRestAcceleration_mps2 = 1e-3;

// [s] a held lift-off's schedule slows to its stop, and later comes back to speed, over this
// (GaitPlanner::holdLiftOff): stopped in one tick, a foot's speed jumps, and the feed-forward's
// acceleration with it (a 3 x hip pitch spike)
inline constexpr double kHoldRamp_s = 0.04;

// the reference's move keeps at least this share of its double support (GaitParams::
// zmp_transfer_early): a move in a tick or two is a step in the reference
inline constexpr double kMaxTransferCut = 0.75;

// Plans the walk tick by tick. The COM's x and y come from the preview controller running at
// the planner tick dt over a window of preview_s / dt ZMP reference samples, refilled whenever
// the future steps change; its z from ComHeightProfile. The COM starts at rest at p_W_com0; the
// ZMP reference starts under it (see ZmpReference).
class GaitPlanner {
 public:
  // throws std::invalid_argument on bad parameters
  GaitPlanner(const GaitParams& params, const WalkRequest& walk);

  // the sample at time(), then moves one tick on
  GaitSample step();

  // In single support: moves the flying foot's landing by `shift` (world; and the steps after
  // it with it); the swing foot blends onto the new landing from where it is, with its
  // velocity and acceleration continuous. A step that catches a push; shift.z() lets it land
  // on ground of another height at the moved spot. Throws std::logic_error outside single
  // support.
  void shiftSwingLanding(const Eigen::Vector3d& shift);
  // In single support: the flying foot's swing from now on `height_m` higher at the midpoint
  // between now and its landing, the same at the landing, velocity and acceleration
  // continuous (two quintic blends, up and down again). A foot whose landing a push moved
  // has further to go, and a body rolled towards it lowers it onto the ground before it gets
  // there. Throws std::logic_error outside single support.
  void raiseSwing(double height_m);
  // [s] time left until the flying foot lands; 0 outside single support
  double timeToLanding() const;

  // Real-time change of the steps not yet started (a step starts when its swing foot lifts).
  // The ZMP reference over the preview window is rebuilt; the COM state is untouched, so its
  // position, velocity and acceleration stay continuous.
  void replaceFutureSteps(const StepCommand& command);
  // As above with a new list for the steps not yet started, which may change their number.
  // Throws std::logic_error when adding steps once the final double support has begun.
  void replaceFutureSteps(std::vector<StepParams> steps);

  // Step timing: the next swing foot lifts later. From the next sample the schedule slows to
  // a stop over kHoldRamp_s (walk time; it covers half of that), stays stopped `duration_s`
  // and comes back to speed over kHoldRamp_s, so every later phase comes duration_s +
  // kHoldRamp_s later and the references' rates stay continuous. Called while a hold is
  // stopped, it stays stopped `duration_s` longer. Throws std::logic_error unless the
  // schedule stops at or before the next lift-off (timeToLiftOff() <= kHoldRamp_s / 2) or a
  // hold is stopped now.
  void holdLiftOff(double duration_s);
  // [s] schedule time from the next sample to the next lift-off; negative when none is ahead
  // in this double support
  double timeToLiftOff() const { return timeToLiftOff(last_phase_, time()); }
  // the same for a sample of `phase` at walk time t_s (TwoStagePlanner asks for its look-ahead's
  // last sample without stepping this stage up to it)
  double timeToLiftOff(const Phase& phase, double t_s) const;
  // [s] the schedule's time of walk time t_s: t_s less the holds before it
  double scheduleTime(double t_s) const;
  double heldTime() const;  // [s] all holds up to the next sample

  // the walk is over: every step done and the COM at rest over the final ZMP
  bool finished() const;

  double time() const { return static_cast<double>(tick_) * params_.dt_s; }  // [s] next sample
  long tick() const { return tick_; }  // the next sample's number: time() = tick()·dt
  const GaitParams& params() const { return params_; }
  const GaitSchedule& schedule() const { return schedule_; }
  const std::vector<Footstep>& footsteps() const { return queue_.footsteps(); }
  const std::vector<StepParams>& steps() const { return queue_.steps(); }
  // steps whose swing foot has lifted: from then on they can no longer change
  int numStartedSteps() const { return queue_.numStarted(); }
  const ZmpReference& zmpReference() const { return zmp_; }
  const PreviewGains& gains() const { return gains_; }
  const CartTable& cartTable() const { return controller_.model(); }

 private:
  void rebuild();
  void pushFarSample();  // slides the preview window one tick on
  QuinticState comHeightAt(double t_s) const;  // com_z_ with com_z_blend_
  FootState swingFoot(int step, double t_s);
  // the toe-off of `step` (feet[step + 1] landed beside feet[step]): params_.toe_off, reversed
  // or not for that step alone (ToeOff::reversed_only_down, reversed_only_backward)
  ToeOff toeOffOf(int step) const;
  // the flying step, its swing trajectory built, before a blend is added to it; throws
  // std::logic_error naming `caller` outside single support
  int flyingStep(const char* caller);

  GaitParams params_;
  Eigen::Vector3d p_W_com0_;
  StepQueue queue_;
  GaitSchedule schedule_;
  ZmpReference zmp_;
  ComHeightProfile com_z_;
  SupportProfile pelvis_pitch_;
  PreviewGains gains_;
  PreviewController controller_;
  PreviewWindow window_;
  Phase far_phase_;  // the phase of the window's farthest sample
  long tick_ = 0;
  Phase last_phase_;                      // of the last sample given out (kStart before the first)
  std::optional<SwingTrajectory> swing_;  // of step swing_step_
  int swing_step_ = 0;
  struct LandingBlend {
    double from_s;          // [s] local swing time the blend starts at
    Eigen::Vector3d shift;  // [m]
    Quintic share;          // of the shift, 0 -> 1 from from_s over its duration: to the
                            // landing (a raise's two: to halfway, and from there to the landing)
  };
  std::vector<LandingBlend> blends_;  // of swing_step_
  // A landing moved in height while the COM is already changing level towards it would make
  // the rebuilt height profile jump: the jump (height, rate, acceleration at the rebuild) is
  // added back and blended out over a step time.
  struct HeightBlend {
    double from_s;  // [s] walk time of the rebuild
    Quintic share;  // [m] of the COM height added, from the jump to 0
  };
  std::optional<HeightBlend> com_z_blend_;
  struct Hold {
    double from_s;  // [s] walk time the schedule starts slowing
    double stop_s;  // [s] how long it stays stopped
    double delay(double t_s) const;  // [s] schedule time lost by walk time t_s
  };
  std::vector<Hold> holds_;
  // toeOffOf of each started step, as first decided once it started (mutable: a record of
  // what was given out, not of the planner's state)
  mutable std::map<int, ToeOff> toe_off_of_started_;
};

// The whole plan (for `rh1bench plan`): step() until finished(), plus the final resting sample.
// Throws std::runtime_error if the COM has not settled max_settle_s after the last step.
std::vector<GaitSample> planWalk(const GaitParams& params, const WalkRequest& walk,
                                 double max_settle_s = 10.0);

}  // namespace lag
