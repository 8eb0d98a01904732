// The pass/fail criteria, named once: files (expect_reason), failures, reports and the
// video's HUD all use these names.
#pragma once

#include <optional>
#include <string>

namespace rh1 {

enum class Criterion {
  kFall,
  kZmpMargin,
  kJointLimits,  // a range or a speed (the failure's detail says which)
  kTorque,
  kSelfCollision,
  kFinalError,
  kMujoco,  // the simulation itself: warnings, a diverged state
};

// "fall", "zmp_margin", "joint_limits", "torque", "self_collision", "final_error", "mujoco"
const char* criterionName(Criterion c);
std::optional<Criterion> criterionNamed(const std::string& name);

// What a scenario expects of its verdict.
enum class Expect { kPass, kFail };
const char* expectName(Expect e);

}  // namespace rh1
