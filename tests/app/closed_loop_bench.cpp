// Cost of the bench on top of the physics: runs a scenario closed-loop (controller, planner,
// judges, telemetry off), records the torques it applied, then replays the same torques
// through mj_step alone from the same start, and prints both real-time factors and the ratio.
// With --parts it also runs the walk with every part timed (telemetry written to a scratch
// file) and prints µs per tick for each (best of the repeats, part by part).
// Not a test (timings vary with the machine): run it through scripts/bench.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "app/output/telemetry_writer.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/world/robot_model.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/sim/simulation.hpp"
#include "app/world/world_builder.hpp"

int main(int argc, char** argv) {
  using namespace rh1;
  bool parts_wanted = false;
  std::vector<const char*> args;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--parts") == 0)
      parts_wanted = true;
    else
      args.push_back(argv[i]);
  }
  if (args.empty()) {
    std::fprintf(stderr, "usage: %s SCENARIO [REPEATS] [--parts]\n", argv[0]);
    return 2;
  }
  installMujocoHandlers();
  const Scenario s = parseScenarioFile(args[0]);
  const int repeats = args.size() > 1 ? std::atoi(args[1]) : 3;

  double best_closed = 1e9, best_bare = 1e9, sim_time = 0;
  for (int r = 0; r < repeats; ++r) {
    std::vector<double> ctrl;
    RunOptions options;
    options.on_step = [&](const StepView& v) {
      ctrl.insert(ctrl.end(), v.d->ctrl, v.d->ctrl + v.m->nu);
    };
    const RunResult result = runScenario(s, options);
    best_closed = std::min(best_closed, result.metrics.wall_time);
    sim_time = result.metrics.sim_time;

    ModelPtr model = buildWorld(s);
    const mjModel* m = model.get();
    const RobotModel robot = readRobotModel(m, s.robot_model);
    DataPtr d = makeData(m);
    placeRobot(m, d.get(), robot);
    const size_t ticks = ctrl.size() / static_cast<size_t>(m->nu);
    const auto start = std::chrono::steady_clock::now();
    for (size_t k = 0; k < ticks; ++k) {
      mju_copy(d->ctrl, ctrl.data() + k * static_cast<size_t>(m->nu), m->nu);
      mj_step(m, d.get());
    }
    best_bare = std::min(best_bare,
                         std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  std::printf("%s: %.1f s simulated\n", s.name.c_str(), sim_time);
  std::printf("  closed loop (controller + planner + judges + physics): %.3f s wall, real-time x%.1f\n",
              best_closed, sim_time / best_closed);
  std::printf("  bare MuJoCo replay of the same torques (mj_step only):  %.3f s wall, real-time x%.1f\n",
              best_bare, sim_time / best_bare);
  std::printf("  bench cost on top of the physics: %+.1f %% (target <= 15 %%)\n",
              (best_closed / best_bare - 1) * 100);
  if (!parts_wanted) return 0;

  // the breakdown: each part's best over the repeats, so another process's burst in one run
  // does not land on one part
  TickParts best;
  best.seconds.fill(1e9);
  // the system's temporary folder (TMPDIR), not a fixed path
  const std::string telemetry =
      (std::filesystem::temp_directory_path() /
       ("closed_loop_bench_" + std::to_string(getpid()) + ".csv"))
          .string();
  for (int r = 0; r < repeats; ++r) {
    TickParts parts;
    RunOptions options;
    options.tick_parts = &parts;
    TelemetryWriter telemetry_writer(telemetry);
    options.observers.push_back(&telemetry_writer);
    runScenario(s, options);
    best.ticks = parts.ticks;
    for (int p = 0; p < kNumTickParts; ++p)
      best.seconds[p] = std::min(best.seconds[p], parts.seconds[p]);
  }
  std::remove(telemetry.c_str());
  const double per_tick = 1e6 / static_cast<double>(std::max(1L, best.ticks));
  double bench = 0;
  std::printf("  per tick, timed run (us, best of %d per part):", repeats);
  for (int p = 0; p < kNumTickParts; ++p) {
    if (p != kPartPhysics && p != kPartOutputs) bench += best.seconds[p] * per_tick;
    std::printf("%s %s %.2f", p % 5 == 0 ? "\n   " : "", tickPartName(p), best.seconds[p] * per_tick);
  }
  std::printf("\n    bench without telemetry %.2f us against physics %.2f us (%+.1f %%)\n", bench,
              best.seconds[kPartPhysics] * per_tick, 100 * bench / (best.seconds[kPartPhysics] * per_tick));
  return 0;
}
