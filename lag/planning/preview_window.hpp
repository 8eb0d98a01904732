// The ZMP reference over the preview horizon, as a sliding window of samples.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace lag {

// Holds p_ref(k), ..., p_ref(k+N) for the two axes. Sliding by one sample costs O(1): every
// value is stored twice, at i and i + size, so the window is always one contiguous span the
// preview controller can take a dot product over.
class PreviewWindow {
 public:
  explicit PreviewWindow(int size);

  int size() const { return size_; }

  // drops the oldest sample and appends p_W at the far end
  void push(const Eigen::Vector2d& p_W);

  // sets sample i (0 = now .. size − 1 = farthest) for a full refill
  void set(int i, const Eigen::Vector2d& p_W);

  Eigen::Vector2d front() const { return {x_[head_], y_[head_]}; }
  Eigen::Map<const Eigen::VectorXd> xs() const { return {x_.data() + head_, size_}; }
  Eigen::Map<const Eigen::VectorXd> ys() const { return {y_.data() + head_, size_}; }

 private:
  int size_;
  int head_ = 0;  // storage index of sample 0, in [0, size)
  std::vector<double> x_;
  std::vector<double> y_;
};

}  // namespace lag
