// ZMP reference of the walk (paper §III, eq. 15 as fixed in DESIGN.md).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "lag/footsteps.hpp"
#include "lag/gait_schedule.hpp"

namespace lag {

// The reference, on the ground plane (x, y in W), phase by phase:
//   kStart:  holds p_start (where the standing COM is, normally the midpoint between the feet:
//            a standing robot's ZMP is under its COM, so the reference starts without a jump),
//            then moves linearly to the first support foot in the start's last double_support;
//   kSingle: at the support foot's sole centre;
//   kDouble: moves linearly from the old support P^{n-1} to the new one P^n, so it passes the
//            median point ZMP̄ (eq. 15) at mid double support; the last step's double support
//            ends halfway between the final feet instead;
//   kEnd:    stays halfway between the final feet.
// Linear moves keep the reference continuous with a bounded rate; the preview controller
// smooths the corners.
//
// With a toe roll (ToeRoll::roll_s > 0) a foot whose heel rises before lift-off (toe-off lead)
// carries the ZMP onto its toe first: a foot standing on its toe can only bear load there, so a
// reference still at the ZMP point, behind the toe, between the feet, asks for a centre of
// pressure no contact can give (on a stair, where the lead foot is 0.22 m ahead and 6 cm up,
// that pushed the measured ZMP onto the lead foot's heel edge and the COM fell behind it).
// Over roll_s, ending when the heel starts to rise, the reference moves from the foot's ZMP
// point to its toe point (still inside the flat foot); then, while the heel rises, on to the
// next support. The roll starts in the single support when roll_s exceeds what is left of the
// double support before the rise.
struct ToeRoll {
  double roll_s = 0.0;     // [s] 0: no roll, the reference moves straight between ZMP points
  double lead_s = 0.0;     // [s] the heel rises this long before lift-off (ToeOff::lead_s)
  double forward_m = 0.0;  // [m] ZMP point to toe point, along the foot's x axis
};
// (The toe point is never further along the foot than the next support's ZMP point.)

class ZmpReference {
 public:
  // feet as planFootsteps() lays them out, for schedule.numSteps() steps
  ZmpReference(const std::vector<Footstep>& feet, const GaitSchedule& schedule,
               const Eigen::Vector2d& p_start_W, const ToeRoll& roll = {});

  Eigen::Vector2d at(double t_s) const { return at(schedule_.at(t_s)); }
  Eigen::Vector2d at(const Phase& phase) const;

  // ZMP̄ of step n = P^{n-1} + Rz(θz^n)·(L^n / 2), which eq. 14 makes the midpoint of P^{n-1}, P^n
  Eigen::Vector2d medianPoint(int step) const;
  Eigen::Vector2d finalPoint() const { return p_final_W_; }

  // Where foot i bears the load in the double support before it lifts: its toe point when it
  // rolls, else its ZMP point (the load share between the feet is measured from here).
  Eigen::Vector2d liftingPoint(int i) const;
  Eigen::Vector2d footPoint(int i) const { return p_W_feet_.at(i); }
  bool rolls() const { return roll_.roll_s > 0.0 && roll_.lead_s > 0.0; }

 private:
  // ZMP on support foot n at `to_rise_s` before its heel rises
  Eigen::Vector2d rolling(int n, double to_rise_s) const;

  GaitSchedule schedule_;
  std::vector<Eigen::Vector2d> p_W_feet_;  // feet[i] sole centres, projected
  std::vector<Eigen::Vector2d> p_W_toes_;  // feet[i] toe points, projected (rolls() only)
  Eigen::Vector2d p_start_W_;
  Eigen::Vector2d p_final_W_;
  ToeRoll roll_;
};

}  // namespace lag
