// Cost of the LAG planner: one control tick, and a whole 20-step plan.
#include <vector>

#include <benchmark/benchmark.h>

#include "lag/planning/gait_planner.hpp"

namespace {

lag::WalkRequest walk(int num_steps) {
  lag::WalkRequest w;
  w.left0.p_W = {0.0, 0.09, 0.0};
  w.right0.p_W = {0.0, -0.09, 0.0};
  w.p_W_com0 = {0.0, 0.0, 0.72};
  w.steps.assign(num_steps, {0.12, 0.18, 0.0, 0.0, 0.0, 0.05});
  return w;
}

// one step() at the default 1 ms tick and 1.6 s preview (1601-sample window)
void BM_PlannerTick(benchmark::State& state) {
  const lag::GaitParams params;
  lag::GaitPlanner planner(params, walk(2000));
  for (auto _ : state) {
    lag::GaitSample s = planner.step();
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_PlannerTick);

// a real-time command: rebuild of the footsteps and of the preview window
void BM_ReplaceFutureSteps(benchmark::State& state) {
  const lag::GaitParams params;
  lag::GaitPlanner planner(params, walk(20));
  for (int k = 0; k < 3000; ++k) planner.step();
  lag::StepCommand command;
  double lx = 0.10;
  for (auto _ : state) {
    lx = lx > 0.14 ? 0.10 : lx + 0.01;
    command.lx = lx;
    planner.replaceFutureSteps(command);
  }
}
BENCHMARK(BM_ReplaceFutureSteps);

// the `plan` command's work: gains, then every tick of a 20-step walk until the COM settles
void BM_PlanWalk20Steps(benchmark::State& state) {
  const lag::GaitParams params;
  const lag::WalkRequest w = walk(20);
  for (auto _ : state) {
    std::vector<lag::GaitSample> samples = lag::planWalk(params, w);
    benchmark::DoNotOptimize(samples.data());
  }
}
BENCHMARK(BM_PlanWalk20Steps)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
