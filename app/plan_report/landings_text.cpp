#include "app/plan_report/landings_text.hpp"

#include <vector>

namespace rh1 {
namespace {

// [rad] a landing pitched toe-down by more than this in its swing's last tick, against the
// same foot at the end of the double support that follows (its heel lowered onto the ground
// by then, on a slope too), lands toe first; a flat landing is level to rounding. How far
// toe-down is the toe-off's heel lead's share: 0.38 deg on flat ground for a 0.05 s lead.
constexpr double kToeDown_rad = 1e-4;

// "2-15, 17"
std::string rangesText(const std::vector<int>& steps) {
  std::string out;
  for (size_t i = 0; i < steps.size();) {
    size_t j = i;
    while (j + 1 < steps.size() && steps[j + 1] == steps[j] + 1) ++j;
    if (!out.empty()) out += ", ";
    out += std::to_string(steps[i]);
    if (j > i) out += "-" + std::to_string(steps[j]);
    i = j + 1;
  }
  return out;
}

}  // namespace

std::string toeFirstLandingsText(const WalkPlan& plan) {
  std::vector<int> toe_first;
  int landings = 0;
  for (size_t k = 1; k < plan.samples.size(); ++k) {
    const lag::GaitSample& last = plan.samples[k - 1];
    if (last.phase.kind != lag::PhaseKind::kSingle ||
        plan.samples[k].phase.kind != lag::PhaseKind::kDouble)
      continue;
    ++landings;
    const bool right_lands = last.support == lag::SupportPhase::kLeft;
    size_t end = k;  // the double support's last tick
    while (end + 1 < plan.samples.size() &&
           plan.samples[end + 1].phase.kind == lag::PhaseKind::kDouble)
      ++end;
    const auto pitch = [&](const lag::GaitSample& s) {
      return (right_lands ? s.right : s.left).pose.rpy.y();
    };
    if (pitch(last) - pitch(plan.samples[end]) > kToeDown_rad)
      toe_first.push_back(last.phase.step);
  }
  if (toe_first.empty()) return "";
  return "toe first at steps " + rangesText(toe_first) + " of the " + std::to_string(landings) +
         " landings, flat at the others";
}

}  // namespace rh1
