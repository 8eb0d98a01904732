// A planned foot its leg cannot reach. The leg IK then straightens (or folds) the knee and
// points the leg at the foot, which it misses: every angle, rate, torque and ZMP computed from
// that tick on describes a robot that is not standing where the plan says. The plan check
// stops at the first such tick and reports it in the leg's own terms, as data; the app words it.
#pragma once

#include <optional>

#include "lag/footsteps/foot_pose.hpp"
#include "lag/model/leg_ik.hpp"
#include "lag/planning/gait_planner.hpp"
#include "lag/whole_body/whole_body_reference.hpp"

namespace lag {

struct UnreachableFoot {
  int step = 0;      // the walk's step (Phase::step)
  double t_s = 0.0;  // [s]
  Side side = Side::kLeft;
  double distance_m = 0.0;  // [m] hip centre to the planned ankle centre
  // [m] the bound it crosses: thigh + shank, or |thigh − shank| for a foot too near the hip
  double reach_m = 0.0;
  bool tooNear() const { return distance_m < reach_m; }
};

// The foot of one leg IK out of reach, at the sample's step and time; nothing when reachable.
std::optional<UnreachableFoot> unreachableFoot(const LegIkResult& ik, Side side,
                                               const GaitSample& sample);

// The first foot of a whole-body reference (left, then right) out of its leg's reach.
std::optional<UnreachableFoot> unreachableFoot(const WholeBodyReference& ref,
                                               const GaitSample& sample);

}  // namespace lag
