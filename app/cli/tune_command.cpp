#include "app/cli/tune_command.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "lag/math/angles.hpp"
#include "app/core/exit_codes.hpp"
#include "app/core/atomic_file.hpp"
#include "app/core/errors.hpp"
#include "app/shaping/gait_shaper.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/core/progress_bar.hpp"
#include "app/plan/reach_text.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/sim/simulation.hpp"
#include "app/world/world_builder.hpp"

namespace rh1 {
namespace {

using namespace exit_code;  // NOLINT: the codes read as words here

// The simulated walk in the shaping score's units (lag::ShapingTargets, so the plan's terms
// and the run's weigh the same): the judged ZMP margin over the score's 10 mm and the torque
// ratio's distance to the criterion over 20 %; a fall or any failed criterion scores below 0.
double closedLoopScore(Scenario trial) {
  trial.gait.shaping_auto = false;  // the values under test, exactly
  RunOptions options;
  const RunResult r = runScenario(trial, options);
  const lag::ShapingTargets targets;
  double zmp = std::isnan(r.metrics.min_zmp_margin)
                   ? -10.0
                   : (r.metrics.min_zmp_margin - trial.criteria.min_zmp_margin) /
                         targets.dynamic_zmp_m;
  double torque =
      (trial.criteria.max_torque_ratio - r.metrics.max_torque_ratio) / targets.torque;
  double score = std::min(zmp, torque);
  if (!r.passed) score = std::min(score, -1.0 - static_cast<double>(r.failures.size()));
  return score;
}

void printFigures(const char* label, const lag::PlanUsage& u) {
  std::printf("  %s: score %.3f (binding %s); range margin %.2f deg, speed %.3f x, torque %.3f "
              "x, dynamic ZMP %.1f mm, toe bearing %.1f mm, leg reach %.1f mm\n",
              label, lag::shapingScore(u), lag::bindingLimit(u).c_str(),
              lag::radToDeg(u.range_margin_rad), u.speed_ratio, u.torque_ratio,
              u.dynamic_zmp_margin_m * 1000.0, u.toe_bearing_margin_m * 1000.0,
              u.leg_reach_margin_m * 1000.0);
}

}  // namespace

int tuneCommand(const TuneArgs& args) {
  try {
    Scenario s = parseScenarioFile(args.file);
    if (!s.walk) throw InputError(args.file, "the scenario has no <walk> to tune");
    {
      AtomicFile probe(args.out);  // an unwritable path fails before the search
    }
    const PlacedScenario world = placeScenario(s);
    const mjModel* m = world.m();
    const RobotModel& robot = world.robot;
    const mjData* d = world.data.get();
    const LagModel& lag_model = world.lag_model;

    // before: the walk as the file writes it, without shaping (shaping="off")
    const lag::PlanUsage before =
        planUsage(planScenarioWalk(m, robot, s, d, lag_model), robot, lag_model);
    s.gait.shaping_auto = true;

    ShapingOptions options;
    options.global = true;
    options.seed = args.seed;
    options.stop_score = 1e9;  // spend the budget: widest margins, not the first fit
    options.budget = args.budget > 0 ? args.budget : (args.closed_loop ? 40 : 150);
    if (args.closed_loop) options.closed_loop = closedLoopScore;
    // the shared bar (done/total, elapsed, ETA), on a terminal only; the fine stage's few
    // plans may run past the budget's count
    ProgressBar bar("tune", options.budget + options.fine_budget);
    options.progress = [&](int, double best) {
      char item[64];
      std::snprintf(item, sizeof(item), "best score %.3f", best);
      bar.advance(item);
    };
    ShapingReport after = shapeScenario(s, m, robot, d, lag_model, options);
    bar.finish();

    // the tuned values, checked at the model's own tick as `run` will plan them (the fine
    // stage's plan of them when it made one)
    const WalkPlan plan =
        shapedPlan(after, [&] { return planScenarioWalk(m, robot, s, d, lag_model); });
    AtomicFile out(args.out);
    out.stream() << writeShapedScenario(s, after);
    out.commit();

    std::printf("%s: tuned %zu shaping quantities in %d %s (%.1f s, seed %u)\n", s.name.c_str(),
                after.values.size(), after.plans(),
                args.closed_loop ? "plans and runs" : "coarse plans", after.wall_s, args.seed);
    printFigures("as written (shaping off)", before);
    printFigures("tuned                   ", planUsage(plan, robot, lag_model));
    std::cout << shapingSummary(after);
    const bool kept = plan.violations.empty() && !plan.unreachable;
    std::printf("  wrote %s; its plan at the model's tick %s\n", args.out.c_str(),
                kept ? "keeps every limit" : "still breaks a limit:");
    if (plan.unreachable)
      std::printf("    %s\n", unreachableText(*plan.unreachable, plan.unreachable_where).c_str());
    for (const lag::PlanViolation& v : plan.violations)
      std::printf("    %s\n", v.message().c_str());
    return kept ? kOk : kFailed;
  } catch (const InputError& e) {
    std::cerr << "rh1bench: " << e.where() << ": " << e.message() << std::endl;
    return kBadInput;
  } catch (const std::exception& e) {
    std::cerr << "rh1bench: " << args.file << ": internal error: " << e.what() << std::endl;
    return kInternal;
  }
}

}  // namespace rh1
