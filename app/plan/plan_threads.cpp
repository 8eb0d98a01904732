#include "app/plan/plan_threads.hpp"

#include <atomic>
#include <stdexcept>
#include <string>

#include "app/core/available_cpus.hpp"

namespace rh1 {
namespace {

std::atomic<int>& setting() {
  static std::atomic<int> threads{availableCpus() >= 2 ? 2 : 1};
  return threads;
}

}  // namespace

int planThreads() { return setting().load(std::memory_order_relaxed); }

void setPlanThreads(int n) {
  if (n != 1 && n != 2)
    throw std::invalid_argument("plan threads must be 1 or 2, not " + std::to_string(n));
  setting().store(n, std::memory_order_relaxed);
}

}  // namespace rh1
