// The CPUs this process may run on: what -j defaults to and how many threads a plan check takes.
#pragma once

namespace rh1 {

// Usable CPUs of this process (its affinity mask, which a Slurm job's --cpus-per-task and
// taskset narrow; hardware_concurrency() counts the machine's), at least 1.
int availableCpus();

}  // namespace rh1
