// ZMP reference of the walk (paper §III, eq. 15 as fixed in DESIGN.md).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "lag/footsteps/footsteps.hpp"
#include "lag/gait/gait_schedule.hpp"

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
// A double support's move (and the start's shift) can end early_end_s[n] before its double
// support does (GaitParams::zmp_transfer_early: while the lifting foot's heel rises), holding
// at the new support foot after.
// Linear moves keep the reference continuous with a bounded rate; the preview controller
// smooths the corners.
class ZmpReference {
 public:
  // feet as planFootsteps() lays them out, for schedule.numSteps() steps; early_end_s: per
  // double support n (0 the start's shift), empty or numSteps + 1 of them, each shorter than
  // its double support
  ZmpReference(const std::vector<Footstep>& feet, const GaitSchedule& schedule,
               const Eigen::Vector2d& p_start_W, std::vector<double> early_end_s = {});

  Eigen::Vector2d at(double t_s) const { return at(schedule_.at(t_s)); }
  Eigen::Vector2d at(const Phase& phase) const;

  // [m/s] the reference's rate at `phase` when it is strictly inside one of the linear moves
  // (the start's shift or a double support), else nothing: at a move's ends and where the
  // reference holds, a change between two samples is not one rate times the sample time
  std::optional<Eigen::Vector2d> rampRate(const Phase& phase) const;
  // the same for two consecutive samples: the rate when both lie inside the same move
  std::optional<Eigen::Vector2d> rampRateBetween(const Phase& before, const Phase& after) const;

  // ZMP̄ of step n = P^{n-1} + Rz(θz^n)·(L^n / 2), which eq. 14 makes the midpoint of P^{n-1}, P^n
  Eigen::Vector2d medianPoint(int step) const;
  Eigen::Vector2d finalPoint() const { return p_final_W_; }

  // foot i's ZMP point, projected
  Eigen::Vector2d footPoint(int i) const { return p_W_feet_.at(i); }

 private:
  // a linear move of the reference: from `from` to `to` over duration_s, s of the way along
  // (not clamped: before or past the move's ends outside [0, 1])
  struct Move {
    const Eigen::Vector2d* from;
    const Eigen::Vector2d* to;
    double s;
    double duration_s;
  };
  // the start's shift (its hold included, at s ≤ 0) or a double support's move; none in
  // single support and at the end
  std::optional<Move> moveAt(const Phase& phase) const;
  // [s] how early double support n's move (0: the start's shift) ends: 0 without early ends
  double earlyEnd(int n) const;

  GaitSchedule schedule_;
  std::vector<Eigen::Vector2d> p_W_feet_;  // feet[i] sole centres, projected
  Eigen::Vector2d p_start_W_;
  Eigen::Vector2d p_final_W_;
  std::vector<double> early_end_s_;  // [s] per double support, or empty
};

}  // namespace lag
