// Cost of the bench on top of the physics: runs a scenario closed-loop (controller, planner,
// judges, telemetry off), records the torques it applied, then replays the same torques
// through mj_step alone from the same start, and prints both real-time factors and the ratio.
// Not a test (timings vary with the machine): run it through scripts/bench.
#include <chrono>
#include <cstdio>
#include <vector>

#include "app/world/mujoco_handles.hpp"
#include "app/world/robot_model.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/sim/simulation.hpp"
#include "app/world/world_builder.hpp"

int main(int argc, char** argv) {
  using namespace rh1;
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s SCENARIO [REPEATS]\n", argv[0]);
    return 2;
  }
  installMujocoHandlers();
  const Scenario s = parseScenarioFile(argv[1]);
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;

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
  return 0;
}
