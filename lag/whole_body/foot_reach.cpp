#include "lag/whole_body/foot_reach.hpp"

namespace lag {

std::optional<UnreachableFoot> unreachableFoot(const LegIkResult& ik, Side side,
                                               const GaitSample& sample) {
  if (ik.reachable) return std::nullopt;
  return UnreachableFoot{sample.phase.step, sample.t_s, side, ik.hip_to_ankle_m, ik.reach_m};
}

std::optional<UnreachableFoot> unreachableFoot(const WholeBodyReference& ref,
                                               const GaitSample& sample) {
  if (auto left = unreachableFoot(ref.left, Side::kLeft, sample)) return left;
  return unreachableFoot(ref.right, Side::kRight, sample);
}

}  // namespace lag
