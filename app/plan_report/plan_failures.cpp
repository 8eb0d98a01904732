#include "app/plan_report/plan_failures.hpp"

#include "app/plan/reach_text.hpp"

namespace rh1 {

std::vector<Failure> planFailures(const WalkPlan& plan) {
  std::vector<Failure> out;
  if (plan.unreachable) {
    Failure f;
    f.criterion = Criterion::kJointLimits;  // the leg's length is the knee's straight stop
    f.value = plan.unreachable->distance_m;
    f.limit = plan.unreachable->reach_m;
    f.time = plan.unreachable->t_s;
    f.detail = "the plan puts a foot out of reach before any physics: " +
               unreachableText(*plan.unreachable, plan.unreachable_where);
    out.push_back(f);
  }
  for (size_t i = 0; i < plan.violations.size(); ++i) {
    const lag::PlanViolation& v = plan.violations[i];
    Failure f;
    switch (v.kind) {
      case lag::PlanViolation::Kind::kRange:
      case lag::PlanViolation::Kind::kSpeed:
        f.criterion = Criterion::kJointLimits;
        break;
      case lag::PlanViolation::Kind::kTorque:
        f.criterion = Criterion::kTorque;
        break;
      case lag::PlanViolation::Kind::kFootClearance:
        f.criterion = Criterion::kSelfCollision;
        break;
      case lag::PlanViolation::Kind::kTerrainClearance:
        f.criterion = Criterion::kFall;  // the judges count a sole striking the terrain as a fall
        break;
    }
    f.value = v.value;
    f.limit = v.limit;
    f.time = v.t_s;
    f.detail = "the plan breaks a limit before any physics (" + plan.violations_where[i] +
               "): " + v.message();
    out.push_back(f);
  }
  return out;
}

}  // namespace rh1
