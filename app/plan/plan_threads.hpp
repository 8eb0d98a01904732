// How many threads a plan check may use. 2: each tick's inverse dynamics runs on a second thread
// while the plan makes the next ticks (StreamedTorques), a quarter less time to wait for gait
// shaping; 1: all on the caller's. The figures are the same bits either way.
//
// Two threads pay for the quarter with about a quarter more processor time (measured with
// `perf stat` on the shaping of a 13 s walk: 2.04 s of CPU on one thread, 2.58 s on two), so
// they help only where a core would otherwise stand idle: the default is 2 where this process
// may run on two CPUs or more (availableCpus()), and the suite's children, when two threads
// each would outnumber the CPUs, plan on one (`run --plan-threads 1`).
#pragma once

namespace rh1 {

int planThreads();
// n: 1 or 2 (throws std::invalid_argument otherwise); set at start, before any plan
void setPlanThreads(int n);

}  // namespace rh1
