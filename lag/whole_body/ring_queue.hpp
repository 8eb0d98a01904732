// A first-in first-out queue in one growing ring of slots, for the look-ahead's samples.
// std::deque gives a 352-byte GaitSample a heap block of its own, so the look-ahead's push
// and pop each tick were an allocation and a free; the ring reuses its slots and grows (by
// doubling) only while the horizon fills.
#pragma once

#include <cstddef>
#include <utility>
#include <vector>

namespace lag {

template <class T>
class RingQueue {
 public:
  bool empty() const { return size_ == 0; }
  size_t size() const { return size_; }
  const T& front() const { return slots_[head_]; }
  const T& back() const { return slots_[index(size_ - 1)]; }

  void push_back(T value) {
    if (size_ == slots_.size()) grow();
    slots_[index(size_)] = std::move(value);
    ++size_;
  }
  void pop_front() {
    head_ = index(1);
    --size_;
  }
  void clear() {
    head_ = 0;
    size_ = 0;
  }

 private:
  size_t index(size_t i) const {
    const size_t k = head_ + i;
    return k >= slots_.size() ? k - slots_.size() : k;
  }
  void grow() {
    std::vector<T> bigger(slots_.empty() ? 16 : 2 * slots_.size());
    for (size_t i = 0; i < size_; ++i) bigger[i] = std::move(slots_[index(i)]);
    slots_ = std::move(bigger);
    head_ = 0;
  }

  std::vector<T> slots_;
  size_t head_ = 0, size_ = 0;
};

}  // namespace lag
