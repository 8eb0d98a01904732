// Footstep placement by the Local Axis Gait recursion (paper eq. 14, as fixed in DESIGN.md).
#pragma once

#include <vector>

#include "lag/footsteps/foot_pose.hpp"

namespace lag {

// One step, written in the local axis of the support foot (the paper's (Lx, Ly, Lz, θx, θy,
// θz)^{n+1}). Lx and Ly are horizontal and measured in the new foot's heading frame, Lz is the
// vertical rise, so on a ramp lx is the horizontal advance and lz = lx·tan(angle).
struct StepParams {
  double lx = 0.0;     // [m] forward distance from the support foot's centre
  double ly = 0.0;     // [m] lateral distance between the two feet's centres (> 0)
  double lz = 0.0;     // [m] rise of the landing over the support foot
  double roll = 0.0;   // [rad] landing surface roll (absolute, not relative to the support)
  double pitch = 0.0;  // [rad] landing surface pitch (absolute)
  double yaw = 0.0;    // [rad] heading change relative to the support foot
};

struct Footstep {
  Side side = Side::kLeft;
  FootPose pose;
};

// Landing pose P^n of a swing foot on side landing_side after the support foot P^{n-1}:
//   heading_n = heading_{n-1} + yaw,
//   P^n = P^{n-1} + Rz(heading_n)·(lx, ±ly, lz),   + when the left foot lands (eq. 14's
//   −(−1)^n Ly with the left foot taking the odd steps), − when the right one does.
FootPose landingPose(const FootPose& support, const StepParams& step, Side landing_side);

// The walk's footsteps. feet[0] is the first swing foot where it stands, feet[1] the first
// support foot, and feet[n + 1] the landing P^n of step n (1-based), so step n swings the foot
// from feet[n - 1] to feet[n + 1] over the support feet[n]. The sides alternate from
// first_swing.
std::vector<Footstep> planFootsteps(const FootPose& left0, const FootPose& right0, Side first_swing,
                                    const std::vector<StepParams>& steps);
// As above, with landing n moved by landing_shifts[n - 1] (world; missing: none) before the
// later landings are placed from it: a landing moved to catch the robot after a push (and, on
// uneven ground, raised or lowered onto the ground at the moved spot).
std::vector<Footstep> planFootsteps(const FootPose& left0, const FootPose& right0, Side first_swing,
                                    const std::vector<StepParams>& steps,
                                    const std::vector<Eigen::Vector3d>& landing_shifts);

}  // namespace lag
