// A foot out of reach (lag::UnreachableFoot) in words, for `plan`, `run` and `validate --plan`:
// "r foot out of reach at step 4 (walk.xml:7): 0.5803 m from the hip at t = 3.750 s, the leg
// reaches 0.5800 m (0.3 mm short)".
#pragma once

#include <string>

#include "lag/whole_body/foot_reach.hpp"

namespace rh1 {

// `where`: the FILE:LINE of the foot's step
std::string unreachableText(const lag::UnreachableFoot& foot, const std::string& where);

}  // namespace rh1
