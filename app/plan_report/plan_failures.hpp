// A refused plan in the judges' terms, so that `run` reports it as it reports a failed walk.
#pragma once

#include <vector>

#include "app/judge/metrics.hpp"
#include "app/plan/walk_plan.hpp"

namespace rh1 {

// The plan's failures as judges' failures, one per kind it breaks: joint_limits (a foot out
// of reach, first: the cause the others near it follow from; range, speed), torque,
// self_collision (the swing foot too near the support foot) or fall (a swing sole into the
// terrain).
std::vector<Failure> planFailures(const WalkPlan& plan);

}  // namespace rh1
