#include "lag/whole_body/ring_queue.hpp"

#include <algorithm>
#include <deque>
#include <random>
#include <string>

#include <gtest/gtest.h>

namespace lag {
namespace {

// the same pushes, pops and clears on a RingQueue and a std::deque, through growth and
// wrap-around, leave the same contents
TEST(RingQueueTest, BehavesAsADeque) {
  RingQueue<std::string> ring;
  std::deque<std::string> deque;
  std::mt19937 random(7);
  size_t largest = 0;
  for (int k = 0; k < 20000; ++k) {
    const int roll = static_cast<int>(random() % 100);
    if (roll < 55 || deque.empty()) {
      ring.push_back(std::to_string(k));
      deque.push_back(std::to_string(k));
    } else if (roll < 99) {
      ring.pop_front();
      deque.pop_front();
    } else {
      ring.clear();
      deque.clear();
    }
    ASSERT_EQ(ring.size(), deque.size());
    largest = std::max(largest, deque.size());
    ASSERT_EQ(ring.empty(), deque.empty());
    if (!deque.empty()) {
      ASSERT_EQ(ring.front(), deque.front()) << "k = " << k;
      ASSERT_EQ(ring.back(), deque.back()) << "k = " << k;
    }
  }
  EXPECT_GT(largest, 100u);  // it grew well past its first 16 slots
}

}  // namespace
}  // namespace lag
