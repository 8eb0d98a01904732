#include "lag/footsteps/step_queue.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace lag {

StepParams applyCommand(const StepParams& step, const StepCommand& command) {
  StepParams out = step;
  if (command.lx) out.lx = *command.lx;
  if (command.ly) out.ly = *command.ly;
  if (command.lz) out.lz = *command.lz;
  if (command.roll) out.roll = *command.roll;
  if (command.pitch) out.pitch = *command.pitch;
  if (command.yaw) out.yaw = *command.yaw;
  return out;
}

StepQueue::StepQueue(const FootPose& left0, const FootPose& right0, Side first_swing,
                     std::vector<StepParams> steps)
    : left0_(left0), right0_(right0), first_swing_(first_swing), steps_(std::move(steps)) {
  replan();
}

void StepQueue::markStarted(int count) {
  if (count < 0 || count > numSteps()) {
    throw std::out_of_range("StepQueue::markStarted: step count out of range");
  }
  num_started_ = std::max(num_started_, count);
}

void StepQueue::apply(const StepCommand& command) {
  for (int i = num_started_; i < numSteps(); ++i) steps_[i] = applyCommand(steps_[i], command);
  replan();
}

void StepQueue::replaceFuture(std::vector<StepParams> steps) {
  steps_.resize(num_started_);
  if (landing_shifts_.size() > static_cast<size_t>(num_started_))
    landing_shifts_.resize(static_cast<size_t>(num_started_));
  steps_.insert(steps_.end(), steps.begin(), steps.end());
  replan();
}

void StepQueue::shiftLanding(int step, const Eigen::Vector3d& shift) {
  if (step < 1 || step > numSteps())
    throw std::out_of_range("StepQueue::shiftLanding: no such step");
  if (landing_shifts_.size() < static_cast<size_t>(step))
    landing_shifts_.resize(static_cast<size_t>(step), Eigen::Vector3d::Zero());
  landing_shifts_[static_cast<size_t>(step - 1)] += shift;
  replan();
}

void StepQueue::replan() {
  // the started landings come out the same: the recursion only looks backwards
  feet_ = planFootsteps(left0_, right0_, first_swing_, steps_, landing_shifts_);
}

}  // namespace lag
