// Planning cost against the walk's own time (not a test; scripts/bench runs it): the
// shaping search and the plan check `run` makes before physics, each timed, best of N, as a
// share of the walk's simulated duration. The aim is under 10 %: planning must keep up with
// walking on the real robot.
// Usage: plan_bench SCENARIO.xml [repeats] [threads]   (threads: run --plan-threads, 1 or 2;
// default the machine's, app/plan/plan_threads.hpp)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "app/shaping/plan_check.hpp"
#include "app/plan/plan_threads.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/sim/simulation.hpp"
#include "app/world/world_builder.hpp"

using namespace rh1;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: plan_bench SCENARIO.xml [repeats] [threads]\n");
    return 2;
  }
  const int repeats = argc > 2 ? std::atoi(argv[2]) : 3;
  try {
    if (argc > 3) setPlanThreads(std::atoi(argv[3]));
    const Scenario as_written = parseScenarioFile(argv[1]);
    const PlacedScenario world = placeScenario(as_written);
    const mjModel* m = world.m();
    const RobotModel& robot = world.robot;
    const mjData* d = world.data.get();
    const LagModel& lag_model = world.lag_model;
    double best_shape = 1e300, best_plan = 1e300, walk_s = 0;
    int plans = 0;
    RescueReport rescue;
    for (int r = 0; r < repeats; ++r) {
      Scenario s = as_written;
      // `run`'s own path (checkPlan): the shaping, then the plan it checks (the fine stage's
      // when it made one)
      const auto t0 = std::chrono::steady_clock::now();
      const PlanCheck check = checkPlan(s, as_written, m, robot, d, lag_model, false);
      const auto t1 = std::chrono::steady_clock::now();
      const double total = std::chrono::duration<double>(t1 - t0).count();
      best_shape = std::min(best_shape, check.shaping.wall_s);
      best_plan = std::min(best_plan, total - check.shaping.wall_s);
      walk_s = check.plan.samples.empty() ? 0.0 : check.plan.samples.back().t_s;
      plans = check.shaping.plans();
      rescue = check.shaping.rescue;
    }
    std::printf("%-22s walk %5.1f s: shaping %5.2f s (%2d plans) + plan check %5.3f s = %5.1f %% "
                "of the walk (best of %d, %d thread%s)\n",
                as_written.name.c_str(), walk_s, best_shape, plans, best_plan,
                100.0 * (best_shape + best_plan) / walk_s, repeats, planThreads(),
                planThreads() > 1 ? "s" : "");
    if (rescue.ran)
      std::printf("%-22s rescue from %.3f (%s): %d plans into reach + %d constrained local + %d "
                  "global: %s\n",
                  "", rescue.first_score, rescue.first_binding.c_str(), rescue.reach_plans,
                  rescue.local_plans, rescue.global_plans, rescue.fitted ? "fits" : "no fit");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "plan_bench: %s\n", e.what());
    return 3;
  }
}
