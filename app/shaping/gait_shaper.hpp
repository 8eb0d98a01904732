// Gait shaping of a scenario (<gait shaping="auto">, DESIGN.md "Gait shaping"): lag's rules
// give every shaping quantity the file does not write out a starting value; a derivative-free
// search (NLopt) then moves the free ones within their bounds to widen the plan's worst
// normalised margin to every limit (lag::shapingScore), judged by the same plan check `run`
// makes, over the real terrain. The file's own attributes are kept exactly; step timing and
// the footsteps are never touched.
#pragma once

#include <mujoco/mujoco.h>

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "app/world/lag_model_adapter.hpp"
#include "app/world/robot_model.hpp"
#include "app/scenario/scenario.hpp"
#include "app/plan/walk_plan.hpp"
#include "app/shaping/com_dips.hpp"
#include "lag/planning/gait_shaping.hpp"

namespace rh1 {

struct ShapedValue {
  std::string attribute;
  double start = 0.0;  // the rule's value (or the file's)
  double value = 0.0;  // what the walk uses
  bool given = false;  // written in the file: kept exactly
  bool free = false;   // moved by the search
  std::string why;
};

// How the rescue of a walk the first search left refused went (ShapingOptions::rescue_budget).
struct RescueReport {
  bool ran = false;
  double first_score = 0.0;  // the first search's best, which the rescue starts from
  std::string first_binding;
  int reach_plans = 0;   // the bisection of com_height into reach (0: the best was in reach)
  double reach_com_height_m = std::nan("");  // where it stopped: the highest that reaches
  int local_plans = 0;   // COBYLA, every limit a constraint
  int global_plans = 0;  // CRS2, then COBYLA again (0: the local search fitted)
  bool fitted = false;   // kept: the rescue's best fits
};

struct ShapingReport {
  bool applied = false;  // false: shaping="off" or no walk
  std::vector<ShapedValue> values;
  double score_start = 0.0, score = 0.0;  // lag::shapingScore, before and after the search
  std::string binding_start, binding;     // the limit that sets each
  lag::PlanUsage usage;                   // of the chosen shaping (1 ms when the fine stage ran)
  int evaluations = 0;  // points the searches asked for, coarse and fine (what budgets count)
  int repeats = 0;      // of those, points planned before at the same tick: no plan made again
  int plans() const { return evaluations - repeats + com_dips.plans; }
  RescueReport rescue;
  // the COM dips tried at the end of a shaping left refused from a start out of reach, the
  // retry's or the first try's (kept: the report is that of the shaping with them); none
  // tried: empty
  ComDipFit com_dips;
  // the retry scoring the walk's worst reach shortfall (ShapingOptions::worst_reach_retry)
  struct Retry {
    bool ran = false;
    bool early = false;  // run by the rescue before its global search, not after the first try
    int plans = 0;
    double score = 0.0;
    std::string binding;
  } retry;
  double wall_s = 0.0;
  // The chosen shaping's plan at the model's tick, when the fine stage made it: the very plan
  // the plan check would make again (planScenarioWalk of the shaped scenario), which
  // checkPlan takes instead of planning the walk a second time (0.16-0.4 s a walk).
  std::optional<WalkPlan> plan;
};

// The shaped scenario's plan at the model's tick: the fine stage's own, taken out of `report`,
// when it made one, else plan_now() (checkPlan, tune and the nearest fit all need it).
WalkPlan shapedPlan(ShapingReport& report, const std::function<WalkPlan()>& plan_now);

struct ShapingOptions {
  // coarse plans at most (a 4 ms plan of a walk costs about 0.3 % of its duration on this
  // 2-core machine: 40 of them 12 %)
  int budget = 40;
  double plan_dt_s = 0.004;      // [s] tick of the search's coarse plans
  double stop_score = 0.999;     // stop once every target margin is kept (1, to rounding)
  // plans at the model's own tick when the coarse best keeps every limit but not every target:
  // the best planned once at 1 ms, and if that breaks a limit, a local search at 1 ms for the
  // rest (0: none; each costs 4-6 coarse plans, plan_bench). Without them a walk the coarse
  // search fitted could be refused by the plan check at the model's tick: 0.2 m steps at
  // 1.0 s scored 0.31 at 4 ms and ran 0.2 mm out of reach at 1 ms.
  int fine_budget = 10;
  // A search whose best still breaks a limit after `budget` would have the walk refused: a
  // rescue then goes on. A foot out of reach first gets the highest com_height that reaches
  // (a bisection, 6-7 plans). Then NLopt's COBYLA maximises the worst margin with every limit a
  // constraint of its own (minimax_search.hpp), from rescue_step, for up to rescue_local_budget
  // plans, and stops rescue_refine plans after its first fit; once more from its best if
  // that gained 0.1 or more without a fit. If it finds none (and rescue_global), CRS2 searches
  // the whole box for two thirds of rescue_budget, and COBYLA goes on from its best for the
  // rest. A fit found gives the fine stage at least rescue_fine_budget; no fit leaves the first
  // search's result (and its finding). Only walks that do not fit at once pay for it
  // (plan_bench): nc_straight_0.9kmh fits in 67 plans in all (8.8 % of its walk),
  // nc_ramp_6deg_plateau in 62 (9.6 %), the 8 deg ramp in 102 (8.7 %).
  // 0 budgets: refuse after `budget`.
  int rescue_budget = 160;
  bool rescue_global = true;
  double rescue_step = 0.1;
  int rescue_local_budget = 30;
  int rescue_refine = 20;
  int rescue_fine_budget = 10;
  // A walk that neither search fits, a foot out of reach after the first: the whole shaping
  // again with each plan out of reach scored by the walk's worst shortfall instead of the
  // first tick's (score_worst_reach; WalkPlan::max_reach_shortfall_m), kept if it fits. It
  // runs before the first try's global search, and has none of its own.
  bool worst_reach_retry = true;
  // A walk still refused at the end of a shaping (the first try's, or the retry's before the
  // first try's global search), whose rules' values put a foot out of reach, gets COM dips at
  // the steps that stretch its legs (com_dips.hpp) and the whole shaping again with them;
  // rounds 0: none.
  ComDipOptions com_dips;
  bool score_worst_reach = false;
  bool global = false;           // a global search first (tune), then the local one
  unsigned seed = 1;             // of the global search
  // extra objective terms (tune --closed-loop): called with the shaped scenario, returns a
  // score in the same units (>= 1: the targets kept); the objective is the smaller of the two
  std::function<double(const Scenario&)> closed_loop;
  std::function<void(int evaluation, double best)> progress;
};

// The plan check's figures in the shaping score's terms.
lag::PlanUsage planUsage(const WalkPlan& plan, const RobotModel& robot, const LagModel& lag_model);

// Shapes `scenario` in place (its <gait>/<walk> values) and says what it chose and why.
// `initial`: the placed start state.
ShapingReport shapeScenario(Scenario& scenario, const mjModel* m, const RobotModel& robot,
                            const mjData* initial, const LagModel& lag_model,
                            const ShapingOptions& options = {});

// `plan`'s summary of the choice, one line per quantity.
std::string shapingSummary(const ShapingReport& report);

// The scenario file's text with every shaped value written out as an explicit attribute
// (tune --out). Throws InputError when the file cannot be read.
std::string writeShapedScenario(const Scenario& scenario, const ShapingReport& report);

}  // namespace rh1
