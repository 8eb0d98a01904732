// Where a closed-loop tick's time goes, part by part: the breakdown scripts/bench prints
// (closed_loop_bench --parts). Nothing is timed unless RunOptions::tick_parts is set; then
// each part boundary costs one clock read (about 20 ns), so a timed run is a little slower
// than an untimed one and its ratio is not the one to quote.
#pragma once

#include <array>
#include <chrono>

namespace rh1 {

enum TickPart {
  kPartPlanner,      // first-stage planner tick, step changes, landing adjustment
  kPartLookahead,    // the second stage's look-ahead (its restarts included)
  kPartReference,    // whole-body reference of tick k+1, and the leg IK of the corrected pelvis
  kPartFeedForward,  // central rates and the support-torque inverse dynamics
  kPartEstimator,    // base and COM estimate from encoders and IMU
  kPartStabilizer,   // DCM stabilizer, force split, PD and the reference the judges read
  kPartJudges,       // Judges::sample
  kPartOutputs,      // the run's observers: a telemetry row, a video frame
  kPartPhysics,      // mj_step1 + mj_step2
  kPartOther,        // sensor read, torque clipping, pushes, observers
  kNumTickParts
};

inline const char* tickPartName(int part) {
  static const char* const kNames[kNumTickParts] = {
      "planner",    "look-ahead", "reference", "feed-forward", "estimator",
      "stabilizer", "judges",     "outputs",   "physics",      "other"};
  return kNames[part];
}

struct TickParts {
  std::array<double, kNumTickParts> seconds{};  // [s] summed over the run
  long ticks = 0;
};

// A lap clock: mark(part) charges the time since the previous mark to `part`. Without
// parts it reads no clock.
class PartClock {
 public:
  using Clock = std::chrono::steady_clock;
  void attach(TickParts* parts) { parts_ = parts; }
  bool on() const { return parts_ != nullptr; }
  void start() {
    if (parts_) last_ = Clock::now();
  }
  void mark(TickPart part) {
    if (!parts_) return;
    const Clock::time_point now = Clock::now();
    parts_->seconds[part] += std::chrono::duration<double>(now - last_).count();
    last_ = now;
  }

 private:
  TickParts* parts_ = nullptr;
  Clock::time_point last_{};
};

}  // namespace rh1
