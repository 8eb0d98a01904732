#include "app/walk/step_changes.hpp"

#include <cmath>

#include "lag/planning/foothold.hpp"

#include "app/core/errors.hpp"

namespace rh1 {

StepChanges::StepChanges(const WalkSetup& setup, const Scenario& s)
    : setup_(setup), commands_(s.commands) {
  std::stable_sort(commands_.begin(), commands_.end(),
                   [](const CommandEvent& a, const CommandEvent& b) { return a.at < b.at; });
}

void StepChanges::applyDue(double t, lag::TwoStagePlanner& planner) {
  while (next_ < commands_.size() && commands_[next_].at <= t + 1e-9) {
    const lag::StepCommand command = stepCommand(commands_[next_]);
    const size_t started = static_cast<size_t>(planner.numStartedSteps());
    // the command changes what the file asked for; terrain following then fits it again
    std::vector<PlannedStep>& steps = setup_.follow_terrain ? setup_.requested_steps : setup_.steps;
    for (size_t i = started; i < steps.size(); ++i) {
      if (isClosingStep(steps, i)) continue;
      steps[i].params = lag::applyCommand(steps[i].params, command);
      steps[i].line = commands_[next_].line;  // a finding at this step names the command
      if (command.lz) steps[i].lz_given = true;
      if (command.roll) steps[i].roll_given = true;
      if (command.pitch) steps[i].pitch_given = true;
    }
    if (setup_.follow_terrain) {
      refit(planner);
    } else {
      std::vector<lag::StepParams> future;
      for (size_t i = started; i < steps.size(); ++i) future.push_back(steps[i].params);
      planner.replaceFutureSteps(future);
    }
    ++next_;
  }
}

void StepChanges::landed(const Eigen::Vector2d& drift, lag::TwoStagePlanner& planner) {
  if (!setup_.follow_terrain) return;  // flat ground: a drift changes nothing
  drift_ = drift;
  refit(planner);
}

std::optional<Eigen::Vector2d> StepChanges::moveLanding(int step, const Eigen::Vector2d& change,
                                                        lag::TwoStagePlanner& planner) {
  constexpr double kSameSlope = 0.005;  // [rise per metre] about 0.3 deg
  // a copy: moving the landing lays the footsteps out anew
  const lag::Footstep landing = planner.footsteps().at(static_cast<size_t>(step) + 1);
  const lag::FootPose& planned = landing.pose;
  const double rise_fwd = -std::tan(planned.rpy.y()), rise_left = std::tan(planned.rpy.x());
  for (const double share : {1.0, 0.75, 0.5, 0.25}) {
    const Eigen::Vector2d move = share * change;
    const lag::SoleGround ground = lag::groundUnderSole(planned.p_W.head<2>() + move, planned.yaw(),
                                                        setup_.terrain, setup_.sole);
    const lag::RestingPlane& plane = ground.plane;
    // the whole sole on one plane: a sole over a nosing is planned (Foothold::rests), never
    // improvised in the swing that catches a push
    if (plane.unevenness_m > lag::kMaxFootholdUnevenness_m) continue;
    if (std::abs(plane.rise_fwd - rise_fwd) > kSameSlope ||
        std::abs(plane.rise_left - rise_left) > kSameSlope)
      continue;
    if (!lag::clearOfEdges(ground, setup_.sole)) continue;
    const double dz = plane.height_m - planned.p_W.z();
    planner.shiftSwingLanding(Eigen::Vector3d(move.x(), move.y(), dz));

    // the step as re-fits lay it out: its offset, in the landing's heading frame, moved too
    lag::StepParams& p = setup_.steps.at(static_cast<size_t>(step) - 1).params;
    const double c = std::cos(planned.yaw()), s = std::sin(planned.yaw());
    const double lateral_sign = landing.side == lag::Side::kLeft ? 1.0 : -1.0;
    p.lx += c * move.x() + s * move.y();
    p.ly += lateral_sign * (-s * move.x() + c * move.y());
    p.lz += dz;
    refit(planner);
    return move;
  }
  return std::nullopt;
}

void StepChanges::refit(lag::TwoStagePlanner& planner) {
  const size_t started = static_cast<size_t>(planner.numStartedSteps());
  // the started steps as the planner has them (they only lay out the feet), the rest as asked
  std::vector<PlannedStep> steps = setup_.requested_steps;
  for (size_t i = 0; i < started && i < steps.size(); ++i) steps[i] = setup_.steps[i];
  // the walk's start moved by the drift puts every planned foot where it really is
  lag::FootPose left0 = setup_.request.left0, right0 = setup_.request.right0;
  left0.p_W.head<2>() += drift_;
  right0.p_W.head<2>() += drift_;
  try {
    followTerrain(steps, started, left0, right0, setup_.request.first_swing, setup_.terrain,
                  setup_.sole, setup_.file);
  } catch (const InputError&) {
    return;  // no acceptable landing where the feet really are: keep the plan as it is
  }
  bool changed = steps.size() != setup_.steps.size();
  for (size_t i = started; !changed && i < steps.size(); ++i) {
    const lag::StepParams &a = steps[i].params, &b = setup_.steps[i].params;
    changed = std::abs(a.lx - b.lx) > 1e-6 || std::abs(a.ly - b.ly) > 1e-6 ||
              std::abs(a.lz - b.lz) > 1e-6 || std::abs(a.roll - b.roll) > 1e-6 ||
              std::abs(a.pitch - b.pitch) > 1e-6 || std::abs(a.yaw - b.yaw) > 1e-6;
  }
  if (!changed) return;
  std::vector<lag::StepParams> future;
  for (size_t i = started; i < steps.size(); ++i) future.push_back(steps[i].params);
  try {
    planner.replaceFutureSteps(future);
  } catch (const std::logic_error&) {
    return;  // the walk is closing: nothing left to re-fit
  }
  setup_.steps = std::move(steps);
  ++refits_;
}

}  // namespace rh1
