#include "app/core/available_cpus.hpp"

#include <sched.h>
#include <unistd.h>

#include <algorithm>

namespace rh1 {

int availableCpus() {
  cpu_set_t set;
  if (sched_getaffinity(0, sizeof(set), &set) == 0) return std::max(1, CPU_COUNT(&set));
  const long n = ::sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

}  // namespace rh1
