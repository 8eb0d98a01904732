// Which of a plan's landings come down toe first (lag::ToeOff reversed for that step: every
// step down stairs backwards, the steps down of a walk that also climbs, the steps backwards
// on one level), in words for `plan`: "toe first at steps 2-15, 17 of the 18 landings, flat at
// the others". The shaping's toe_off_reversed says which rule it chose; this says what the
// plan made of it, step by step, commands included.
#pragma once

#include <string>

#include "app/plan/walk_plan.hpp"

namespace rh1 {

// Empty when every landing comes down flat (or the plan has none).
std::string toeFirstLandingsText(const WalkPlan& plan);

}  // namespace rh1
