#include "lag/planning/preview_window.hpp"

#include <algorithm>
#include <stdexcept>

namespace lag {

PreviewWindow::PreviewWindow(int size)
    : size_(size),
      p_(static_cast<size_t>(std::max(size, 1)), Eigen::Vector2d::Zero()),
      change_(p_.size(), Eigen::Vector2d::Zero()) {
  if (size < 1) throw std::invalid_argument("PreviewWindow: size must be >= 1");
}

void PreviewWindow::appendRun(std::deque<Run>& runs, long index, const Eigen::Vector2d& change) {
  if (change.x() == 0.0 && change.y() == 0.0) return;
  if (!runs.empty() && runs.back().end == index && runs.back().change == change) {
    ++runs.back().end;
  } else {
    runs.push_back({index, index + 1, change});
  }
}

void PreviewWindow::push(const Eigen::Vector2d& p_W) { push(p_W, p_W - p_[slot(size_ - 1)]); }

void PreviewWindow::push(const Eigen::Vector2d& p_W, const Eigen::Vector2d& change) {
  // the oldest slot becomes the newest
  p_[static_cast<size_t>(head_)] = p_W;
  change_[static_cast<size_t>(head_)] = change;
  head_ = head_ + 1 == size_ ? 0 : head_ + 1;
  ++front_;
  if (!runs_valid_) return;
  // sample 0's change is not in the sum: runs start at sample 1
  while (!runs_.empty() && runs_.front().end <= front_ + 1) runs_.pop_front();
  if (!runs_.empty()) runs_.front().begin = std::max(runs_.front().begin, front_ + 1);
  appendRun(runs_, front_ + size_ - 1, change);
}

void PreviewWindow::set(int i, const Eigen::Vector2d& p_W) {
  p_[slot(i)] = p_W;
  if (i > 0) change_[slot(i)] = p_W - p_[slot(i - 1)];
  if (i + 1 < size_) change_[slot(i + 1)] = p_[slot(i + 1)] - p_W;
  runs_valid_ = false;
}

void PreviewWindow::set(int i, const Eigen::Vector2d& p_W, const Eigen::Vector2d& change) {
  p_[slot(i)] = p_W;
  change_[slot(i)] = change;
  runs_valid_ = false;
}

void PreviewWindow::rebuildRuns() const {
  runs_.clear();
  for (int j = 1; j < size_; ++j) appendRun(runs_, front_ + j, change_[slot(j)]);
  runs_valid_ = true;
}

Eigen::Vector2d PreviewWindow::changeSum(const std::vector<double>& W) const {
  if (static_cast<int>(W.size()) != size_)
    throw std::invalid_argument("PreviewWindow::changeSum: one prefix sum per sample needed");
  if (!runs_valid_) rebuildRuns();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (const Run& r : runs_) {
    // samples j = begin − front … end − 1 − front take w(j); their sum is W[hi] − W[lo − 1]
    const long lo = r.begin - front_, hi = r.end - 1 - front_;
    sum += r.change * (W[static_cast<size_t>(hi)] - W[static_cast<size_t>(lo - 1)]);
  }
  return sum;
}

}  // namespace lag
