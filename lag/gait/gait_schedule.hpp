// Which phase of the walk a given time falls in.
#pragma once

namespace lag {

// Phases in time order:
//   kStart   [0, step_time): both feet down; the ZMP moves over to the first support foot.
//   kSingle  step n = 1..N, for step_time − double_support: the swing foot flies.
//   kDouble  step n, for double_support: the ZMP moves from the old to the new support foot.
//   kEnd     from start + N·step_time on: both feet down, everything settles.
// Each step is single support followed by double support, as in the paper's §III ("the ZMP is
// at P^n in single support and between P^n and P^{n+1} in double support").
enum class PhaseKind { kStart, kSingle, kDouble, kEnd };

struct Phase {
  PhaseKind kind = PhaseKind::kStart;
  int step = 0;             // 1..N in kSingle/kDouble; 0 in kStart; N in kEnd
  double t_s = 0.0;         // [s] time since the phase began
  double duration_s = 0.0;  // [s] the phase's length (infinite for kEnd)
};

class GaitSchedule {
 public:
  // step_time_s is the whole step (single + double support); 0 < double_support_s < step_time_s
  GaitSchedule(double step_time_s, double double_support_s, int num_steps);

  Phase at(double t_s) const;

  int numSteps() const { return num_steps_; }
  double stepTime() const { return step_time_s_; }
  double doubleSupportTime() const { return double_support_s_; }
  double singleSupportTime() const { return step_time_s_ - double_support_s_; }
  double startDuration() const { return step_time_s_; }

  double singleSupportBegin(int step) const;  // [s] when step's swing foot lifts
  double doubleSupportBegin(int step) const;  // [s] when it lands
  double endBegin() const;                    // [s] when the last double support ends

 private:
  double step_time_s_;
  double double_support_s_;
  int num_steps_;
};

}  // namespace lag
