// The ZMP reference over the preview horizon, as a sliding window of samples and of the
// changes between them.
#pragma once

#include <deque>
#include <vector>

#include <Eigen/Core>

namespace lag {

// Holds p_ref(k), ..., p_ref(k+N) for the two axes in a ring: sliding by one sample costs
// O(1). The window also keeps each sample's change from the one before, Δp(k+j), as runs of
// equal change. The preview feed-forward Σ_j Gp(j)·Δp(k+j) then costs one term per run instead of
// one per sample: a walk's ZMP reference holds still through every single support (no run)
// and ramps only in double support, and the second stage's errors change by one slope per
// 10-sample stretch, so a window of 1601 samples holds a few hundred runs.
class PreviewWindow {
 public:
  explicit PreviewWindow(int size);

  int size() const { return size_; }

  // drops the oldest sample and appends p_W at the far end; its change is p_W less the
  // sample before, or `change` when the caller knows it (a ramp's slope per sample)
  void push(const Eigen::Vector2d& p_W);
  void push(const Eigen::Vector2d& p_W, const Eigen::Vector2d& change);

  // sets sample i (0 = now .. size − 1 = farthest) for a full refill, from 0 up; the change
  // is computed against sample i − 1 (and sample i + 1's against this one), or given
  void set(int i, const Eigen::Vector2d& p_W);
  void set(int i, const Eigen::Vector2d& p_W, const Eigen::Vector2d& change);

  Eigen::Vector2d front() const { return p_[static_cast<size_t>(head_)]; }

  // Σ_{j=1}^{size−1} w(j)·Δp(k+j), given the prefix sums W[j] = w(1) + … + w(j), W[0] = 0
  // (size entries)
  Eigen::Vector2d changeSum(const std::vector<double>& W) const;

 private:
  struct Run {
    long begin, end;  // the samples' absolute indices, [begin, end)
    Eigen::Vector2d change;
  };
  size_t slot(int i) const {
    return static_cast<size_t>(head_ + i >= size_ ? head_ + i - size_ : head_ + i);
  }
  static void appendRun(std::deque<Run>& runs, long index, const Eigen::Vector2d& change);
  void rebuildRuns() const;

  int size_;
  int head_ = 0;     // storage index of sample 0, in [0, size)
  long front_ = 0;   // absolute index of sample 0 (pushes so far)
  std::vector<Eigen::Vector2d> p_;       // the values, by storage index
  std::vector<Eigen::Vector2d> change_;  // each value's change from the one before
  // the runs of equal nonzero change of samples 1 … size − 1, oldest first; rebuilt from the
  // changes after a refill
  mutable std::deque<Run> runs_;
  mutable bool runs_valid_ = true;
};

}  // namespace lag
