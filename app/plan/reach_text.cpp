#include "app/plan/reach_text.hpp"

#include <cmath>
#include <cstdio>

namespace rh1 {

std::string unreachableText(const lag::UnreachableFoot& foot, const std::string& where) {
  const char* side = foot.side == lag::Side::kLeft ? "l" : "r";
  // to a tenth of a millimetre, with the shortfall: a straight leg misses its foot by less
  // than a millimetre as surely as by five centimetres
  char buf[200];
  std::snprintf(buf, sizeof(buf), ": %.4f m from the hip at t = %.3f s, the leg %s %.4f m (%.1f mm %s)",
                foot.distance_m, foot.t_s, foot.tooNear() ? "folds to" : "reaches", foot.reach_m,
                std::abs(foot.distance_m - foot.reach_m) * 1000,
                foot.tooNear() ? "too near" : "short");
  return std::string(side) + (foot.tooNear() ? " foot too near the hip" : " foot out of reach") +
         " at step " + std::to_string(foot.step) + " (" + where + ")" + buf;
}

}  // namespace rh1
