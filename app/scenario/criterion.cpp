#include "app/scenario/criterion.hpp"

#include <array>
#include <utility>

namespace rh1 {
namespace {

constexpr std::array<std::pair<Criterion, const char*>, 7> kNames = {{
    {Criterion::kFall, "fall"},
    {Criterion::kZmpMargin, "zmp_margin"},
    {Criterion::kJointLimits, "joint_limits"},
    {Criterion::kTorque, "torque"},
    {Criterion::kSelfCollision, "self_collision"},
    {Criterion::kFinalError, "final_error"},
    {Criterion::kMujoco, "mujoco"},
}};

}  // namespace

const char* criterionName(Criterion c) {
  for (const auto& [criterion, name] : kNames)
    if (criterion == c) return name;
  return "?";
}

std::optional<Criterion> criterionNamed(const std::string& name) {
  for (const auto& [criterion, n] : kNames)
    if (name == n) return criterion;
  return std::nullopt;
}

const char* expectName(Expect e) { return e == Expect::kPass ? "pass" : "fail"; }

}  // namespace rh1
