#include "lag/planning/preview_window.hpp"

#include <stdexcept>

namespace lag {

PreviewWindow::PreviewWindow(int size) : size_(size), x_(2 * size, 0.0), y_(2 * size, 0.0) {
  if (size < 1) throw std::invalid_argument("PreviewWindow: size must be >= 1");
}

void PreviewWindow::push(const Eigen::Vector2d& p_W) {
  // the oldest slot becomes the newest: the span starting one further on ends there
  x_[head_] = x_[head_ + size_] = p_W.x();
  y_[head_] = y_[head_ + size_] = p_W.y();
  head_ = head_ + 1 == size_ ? 0 : head_ + 1;
}

void PreviewWindow::set(int i, const Eigen::Vector2d& p_W) {
  int slot = head_ + i;
  if (slot >= size_) slot -= size_;
  x_[slot] = x_[slot + size_] = p_W.x();
  y_[slot] = y_[slot + size_] = p_W.y();
}

}  // namespace lag
