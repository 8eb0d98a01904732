#include "app/shaping/gait_shaper.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <tuple>
#include <utility>
#include <nlopt.hpp>

#include "app/core/errors.hpp"
#include "app/shaping/minimax_search.hpp"
#include "lag/footsteps/footsteps.hpp"

namespace rh1 {
namespace {

// [of com_height's range] where the rescue's bisection into reach stops: 1 mm of the usual 5 cm
constexpr double kComBisectionTolerance = 0.02;
// A first try's best above this (past its limits by at most two target margins in all) is near
// enough to a fit for the worst-reach retry to look again (0.2 m steps of 1.2 s: -0.86, the
// ankle's range, after a start out of reach; the retry fits them)
constexpr double kRetryNear = -2.0;
// The rescue's constrained local search starts again from its best, up to kLocalRestarts
// times, while a run raised the worst normalised margin by kLocalRestartGain or more.
constexpr int kLocalRestarts = 1;
constexpr double kLocalRestartGain = 0.1;

// The shaping attributes of <gait> and <walk>, read and written by name (lag's variables are
// named after them).
bool isWalkAttribute(const std::string& name) { return name == "riser_clearance"; }

double getAttribute(const Scenario& s, const std::string& name) {
  const GaitSpec& g = s.gait;
  if (name == "zmp_offset_x") return g.zmp_offset_x;
  if (name == "zmp_shift_step_down") return g.zmp_shift_step_down;
  if (name == "toe_off_deg") return g.toe_off_deg;
  if (name == "toe_off_lead") return g.toe_off_lead;
  if (name == "toe_off_peak") return g.toe_off_peak;
  if (name == "toe_off_end") return g.toe_off_end;
  if (name == "com_height") return g.com_height.value_or(0.0);
  if (name == "swing_height") return g.swing_height;
  if (name == "swing_vertical") return g.swing_vertical;
  if (name == "com_height_lag") return g.com_height_lag;
  if (name == "zmp_transfer_early") return g.zmp_transfer_early;
  if (name == "torso_lean_stairs_deg") return g.torso_lean_stairs_deg;
  if (name == "torso_lean_up") return g.torso_lean_up;
  if (name == "torso_lean_down") return g.torso_lean_down;
  // 0 off, 1 on, 2 on the steps down only ("descents"), 3 on the steps backwards only
  if (name == "toe_off_reversed")
    return !g.toe_off_reversed                 ? 0.0
           : g.toe_off_reversed_down_only     ? 2.0
           : g.toe_off_reversed_backward_only ? 3.0
                                              : 1.0;
  if (name == "stance_heel_rise") return g.stance_heel_rise ? 1.0 : 0.0;
  if (name == "riser_clearance") return s.walk ? s.walk->riser_clearance : 0.0;
  throw std::logic_error("unknown shaping attribute " + name);
}

void setAttribute(Scenario& s, const std::string& name, double v) {
  GaitSpec& g = s.gait;
  if (name == "zmp_offset_x") g.zmp_offset_x = v;
  else if (name == "zmp_shift_step_down") g.zmp_shift_step_down = v;
  else if (name == "toe_off_deg") g.toe_off_deg = v;
  else if (name == "toe_off_lead") g.toe_off_lead = std::min(v, g.double_support);
  // the peak comes before the level-out, whichever of the two the file sets
  else if (name == "toe_off_peak") g.toe_off_peak = std::min(v, g.toe_off_end - 0.05);
  else if (name == "toe_off_end") g.toe_off_end = std::max(v, g.toe_off_peak + 0.05);
  else if (name == "com_height") g.com_height = v;
  else if (name == "swing_height") g.swing_height = v;
  else if (name == "swing_vertical") g.swing_vertical = v;
  else if (name == "com_height_lag") g.com_height_lag = v;
  else if (name == "zmp_transfer_early") g.zmp_transfer_early = v;
  else if (name == "torso_lean_stairs_deg") g.torso_lean_stairs_deg = v;
  else if (name == "torso_lean_up") g.torso_lean_up = v;
  else if (name == "torso_lean_down") g.torso_lean_down = v;
  else if (name == "toe_off_reversed") {
    g.toe_off_reversed = v > 0.5;
    g.toe_off_reversed_down_only = v > 1.5 && v < 2.5;
    g.toe_off_reversed_backward_only = v > 2.5;
  }
  else if (name == "stance_heel_rise") g.stance_heel_rise = v > 0.5;
  else if (name == "riser_clearance") {
    if (s.walk) s.walk->riser_clearance = v;
  } else
    throw std::logic_error("unknown shaping attribute " + name);
}

// Format v1's own com_height and swing_height are where the shaping starts (the rules take
// them in ShapingInputs), not values to keep: only attributes beyond v1 are kept exactly.
bool givenInFile(const Scenario& s, const std::string& name) {
  if (name == "com_height" || name == "swing_height") return false;
  if (isWalkAttribute(name)) return s.walk && s.walk->given.count(name) > 0;
  return s.gait.given.count(name) > 0;
}

lag::LegGeometry legGeometry(const mjModel* m, const RobotModel& robot, const mjData* d,
                             const WalkSetup& setup) {
  lag::LegGeometry leg;
  const int site = robot.sole_sites[0];
  const int ankle = mj_name2id(m, mjOBJ_JOINT, "l_ankle_pitch");
  if (ankle >= 0) {
    const double* R = d->site_xmat + 9 * site;  // row-major: column 0 is the sole's x axis
    double ahead = 0.0;
    for (int k = 0; k < 3; ++k) ahead += (d->xanchor[3 * ankle + k] - d->site_xpos[3 * site + k]) * R[3 * k];
    leg.ankle_ahead_of_sole_centre_m = ahead;
  }
  leg.sole_half_length_m = setup.sole.half_length_m;
  const double sole_z = 0.5 * (setup.request.left0.p_W.z() + setup.request.right0.p_W.z());
  leg.home_com_height_m = setup.request.p_W_com0.z() - sole_z;
  return leg;
}

}  // namespace

lag::PlanUsage planUsage(const WalkPlan& plan, const RobotModel& robot, const LagModel& lag_model) {
  lag::PlanUsage u;
  // a foot out of reach: the figures are those of the walk before it (the rescue's margins
  // read them; the score reads the shortfall alone)
  if (plan.joints.empty() || plan.unreachable) {
    u.complete = false;
    if (plan.unreachable) {
      u.reach_shortfall_m = plan.unreachable->distance_m - plan.unreachable->reach_m;
      // planned on past it (plan_past_reach): the walk's worst, not the first tick's
      if (std::isfinite(plan.max_reach_shortfall_m))
        u.reach_shortfall_m = std::max(u.reach_shortfall_m, plan.max_reach_shortfall_m);
    }
    if (plan.joints.empty()) return u;
  }
  const lag::PeakUsage peak = lag::peakUsage(plan.joints, lagJointLimits(lag_model, robot));
  u.range_margin_rad = peak.range_margin_rad;
  u.speed_ratio = peak.speed_ratio;
  u.torque_ratio = peak.has_torque ? peak.torque_ratio : 0.0;
  if (!std::isnan(plan.min_dynamic_zmp_margin)) u.dynamic_zmp_margin_m = plan.min_dynamic_zmp_margin;
  if (!std::isnan(plan.min_toe_bearing_margin)) u.toe_bearing_margin_m = plan.min_toe_bearing_margin;
  u.terrain_clearance_m = std::min(plan.terrain_clearance.clearance_m, 1.0);
  if (!std::isnan(plan.min_leg_reach_margin_m)) u.leg_reach_margin_m = plan.min_leg_reach_margin_m;
  for (const lag::PlanViolation& v : plan.violations)
    if (v.kind == lag::PlanViolation::Kind::kFootClearance) u.feet_clear = false;
  return u;
}

ShapingReport shapeScenario(Scenario& s, const mjModel* m, const RobotModel& robot,
                            const mjData* initial, const LagModel& lag_model,
                            const ShapingOptions& options) {
  ShapingReport report;
  if (!s.walk || !s.gait.shaping_auto) return report;
  const Scenario unshaped = s;  // for a retry (below)
  const auto wall_start = std::chrono::steady_clock::now();
  report.applied = true;

  // the walk's geometry, from its footsteps as the file lays them out (terrain followed)
  // one world for every plan's ray casts
  const lag::GroundHeight terrain = terrainOf(m, initial);
  const WalkSetup setup = makeWalkSetup(m, robot, s, initial, options.plan_dt_s, terrain);
  const std::vector<lag::Footstep> feet =
      lag::planFootsteps(setup.request.left0, setup.request.right0, setup.request.first_swing,
                         setup.request.steps);
  lag::WalkGeometry geometry = lag::walkGeometry(feet, setup.request.steps);
  // steps a command turns backwards during the walk are landed as the file's backward ones
  for (const CommandEvent& c : s.commands)
    geometry.steps_backward = geometry.steps_backward || (c.lx && *c.lx < 0.0);
  const lag::LegGeometry leg = legGeometry(m, robot, initial, setup);
  lag::ShapingInputs inputs;
  inputs.step_time_s = s.gait.step_time;
  inputs.double_support_s = s.gait.double_support;
  inputs.com_height_m = s.gait.com_height.value_or(leg.home_com_height_m);
  inputs.swing_height_m = s.gait.swing_height;

  // the rules' values for everything the file leaves open; the file's own are kept
  std::vector<size_t> free;  // indices into report.values
  const std::vector<lag::ShapingVariable> rules = lag::shapingRules(geometry, leg, inputs);
  for (const lag::ShapingVariable& v : rules) {
    ShapedValue sv;
    sv.attribute = v.attribute;
    sv.given = givenInFile(s, v.attribute);
    sv.why = v.why;
    if (sv.given) {
      sv.start = sv.value = getAttribute(s, v.attribute);
      sv.why = "written in the file";
    } else {
      sv.start = sv.value = v.value;
      setAttribute(s, v.attribute, v.value);
      sv.free = v.hi > v.lo;
    }
    report.values.push_back(sv);
    if (sv.free) free.push_back(report.values.size() - 1);
  }
  const Scenario at_rules = s;  // for COM dips (below)
  std::vector<double> lo, hi;
  for (size_t i : free) {
    lo.push_back(rules[i].lo);
    hi.push_back(rules[i].hi);
  }

  // one coarse plan of the walk with the free quantities at x (each in [0, 1] of its range)
  Scenario trial = s;
  auto apply = [&](const std::vector<double>& x, Scenario& target) {
    for (size_t k = 0; k < free.size(); ++k)
      setAttribute(target, report.values[free[k]].attribute, lo[k] + x[k] * (hi[k] - lo[k]));
  };
  lag::PlanUsage best_usage;
  std::optional<WalkPlan> best_plan;  // of best_x, when planned at the model's tick
  double best = -1e300;
  bool best_within = false;  // lag::withinPlanLimits of the best: such a plan beats any other
  std::vector<double> best_x(free.size());
  lag::PlanUsage last_usage;  // of the latest plan
  double dt = options.plan_dt_s;  // the coarse search's tick; 0 at the fine stage
  // Each point's score and usage, by tick: NLopt's Subplex starts by evaluating the point it
  // is given, which the search has just planned, and comes back to points it has seen (a
  // 29 s walk's plan is 45 ms at the coarse 4 ms tick; the fine stage's has four times the
  // ticks).
  // (keyed by tick and by how a plan out of reach is scored: `past_reach`, below)
  const bool past_reach = options.score_worst_reach;
  std::map<std::tuple<double, bool, std::vector<double>>, std::pair<double, lag::PlanUsage>> seen;
  auto evaluate = [&](const std::vector<double>& x) {
    ++report.evaluations;
    const auto known = seen.find({dt, past_reach, x});
    if (known != seen.end()) {
      ++report.repeats;
      last_usage = known->second.second;
      if (options.progress) options.progress(report.evaluations, best);
      return known->second.first;  // never better than the best: it was judged already
    }
    apply(x, trial);
    lag::PlanUsage usage;
    std::optional<WalkPlan> plan;
    try {
      plan = planScenarioWalk(m, robot, trial, initial, lag_model, dt, terrain, past_reach);
      usage = planUsage(*plan, robot, lag_model);
      if (dt != 0.0) plan.reset();  // a coarse plan is only the search's
    } catch (const InputError&) {
      usage.complete = false;  // a gait the planner refuses
    } catch (const std::exception&) {
      usage.complete = false;  // the COM never settles, or an IK that cannot be solved
    }
    last_usage = usage;
    double score = lag::shapingScore(usage);
    if (options.closed_loop && score > 0.0) score = std::min(score, options.closed_loop(trial));
    seen.emplace(std::make_tuple(dt, past_reach, x), std::make_pair(score, usage));
    const bool within = lag::withinPlanLimits(usage);
    if (std::make_pair(within, score) > std::make_pair(best_within, best)) {
      best = score;
      best_within = within;
      best_x = x;
      best_usage = usage;
      best_plan = std::move(plan);
    }
    if (options.progress) options.progress(report.evaluations, best);
    return score;
  };

  std::vector<double> x0(free.size());
  for (size_t k = 0; k < free.size(); ++k)
    x0[k] = hi[k] > lo[k] ? (report.values[free[k]].start - lo[k]) / (hi[k] - lo[k]) : 0.0;
  report.score_start = evaluate(x0);
  report.binding_start = lag::bindingLimit(best_usage);

  // every search below keeps its own best in `evaluate` (best, best_x), whatever NLopt returns
  auto objective = [](const std::vector<double>& x, std::vector<double>&, void* data) {
    return (*static_cast<decltype(evaluate)*>(data))(x);
  };
  auto search = [&](nlopt::algorithm algorithm, const std::vector<double>& from, int maxeval,
                    double stopval, double initial_step, double xtol) {
    const unsigned n = static_cast<unsigned>(free.size());
    nlopt::opt opt(algorithm, n);
    opt.set_lower_bounds(std::vector<double>(n, 0.0));
    opt.set_upper_bounds(std::vector<double>(n, 1.0));
    opt.set_max_objective(objective, &evaluate);
    opt.set_maxeval(maxeval);
    opt.set_stopval(stopval);
    if (initial_step > 0.0) opt.set_initial_step(initial_step);
    if (xtol > 0.0) opt.set_xtol_abs(xtol);
    std::vector<double> x = from;
    double f = 0.0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // NLopt's roundoff or forced stops: the best point seen is kept all the same
    }
  };

  // NLopt's CRS2 over the whole box (seeded) for up to `plans`, stopping at `stop`
  auto globalSearch = [&](const std::vector<double>& from, int plans, double stop) {
    nlopt::srand(options.seed);
    search(nlopt::GN_CRS2_LM, from, plans, stop, 0.0, 0.0);
  };
  // the global search for two thirds of `plans`, stopping at global_stop, then Subplex from
  // the best point seen for the rest
  auto globalThenLocal = [&](const std::vector<double>& from, int plans, double global_stop) {
    const int until = report.evaluations + plans;
    globalSearch(from, plans * 2 / 3, global_stop);
    if (best < options.stop_score && until - report.evaluations > 1)
      search(nlopt::LN_SBPLX, best_x, until - report.evaluations, options.stop_score, 0.15, 0.005);
  };

  // A foot out of reach at x: the highest com_height that reaches, by bisection between its
  // lowest and x's (a lower hip brings every foot below it nearer). The search's margins go on
  // through the reach's bound, but the first instant out of reach moves from step to step as
  // the shortfall shrinks (up the 8 deg ramp the search met 0.005 mm short at one tick, then
  // at another), so a search alone creeps along the bound. False: x is out of reach even at the
  // lowest com_height (or the COM's height is not free).
  auto lowerComIntoReach = [&](std::vector<double> x) {
    size_t k = 0;
    while (k < free.size() && report.values[free[k]].attribute != "com_height") ++k;
    if (k == free.size()) return false;
    double reaches = 0.0, short_of = x[k];
    x[k] = reaches;
    evaluate(x);
    if (last_usage.outOfReach()) return false;  // not a matter of the COM's height
    while (short_of - reaches > kComBisectionTolerance) {
      x[k] = 0.5 * (reaches + short_of);
      evaluate(x);
      (last_usage.outOfReach() ? short_of : reaches) = x[k];
    }
    report.rescue.reach_com_height_m = lo[k] + reaches * (hi[k] - lo[k]);
    return true;
  };

  // No fit, a foot out of reach at the rules' values or the first search's best: all of it
  // again, with each plan out of reach scored by the walk's worst shortfall (planned on past
  // the first tick out of reach, which is barely past the leg, a tick's travel, and leaves a
  // search little to follow). Only then: scored so from the start, 42 of 44 flat walks of
  // 0.14-0.20 m steps fitted instead of 40, but ramp_up_10deg and nc_platform_up_5cm found
  // other fits, which failed in closed loop.
  // A walk that started out of reach and ended past another limit is retried only when near a
  // fit (above kRetryNear): 5 cm stairs down facing forward end 17.9 deg past the ankle's range
  // (-8.95), where the retry found nothing in 222 plans and the refusal, nearest fit included,
  // took 30 s (24 s without it).
  // A plan within every limit is a fit for the plan check, whatever target margin it misses:
  // the retry is for walks refused. (nc_platform_up_3cm's fine stage ended at -0.03, toe
  // bearing, inside every limit, before zmp_transfer_early; its retry found nothing better in
  // 76 plans, 2.4 s.)
  auto retryApplies = [&](double score, bool within, bool out_of_reach_now) {
    if (options.score_worst_reach || !options.worst_reach_retry || report.retry.ran) return false;
    if (score > 0.0 || within || !report.rescue.ran) return false;
    const bool ends_out_of_reach = report.rescue.first_binding == "reach" || out_of_reach_now;
    const bool near_after_out_of_reach = report.binding_start == "reach" && score > kRetryNear;
    return ends_out_of_reach || near_after_out_of_reach;
  };
  std::optional<ShapingReport> retried_report;  // the retry's, when it fits
  auto retry = [&] {
    ShapingOptions again = options;
    again.score_worst_reach = true;
    again.rescue_global = false;  // the first try's comes after it
    Scenario retried = unshaped;
    ShapingReport second = shapeScenario(retried, m, robot, initial, lag_model, again);
    report.retry.ran = true;
    report.retry.plans = second.plans();
    report.retry.score = second.score;
    report.retry.binding = second.binding;
    if (second.score > 0.0) {
      second.evaluations += report.evaluations;
      second.repeats += report.repeats;
      second.score_start = report.score_start;
      second.binding_start = report.binding_start;
      second.wall_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
      second.retry = report.retry;
      s = std::move(retried);
      retried_report = std::move(second);
      return true;
    }
    // the first try goes on or stands; what the retry cost is counted all the same, its COM
    // dips' plans included
    report.evaluations += second.evaluations + second.com_dips.plans;
    report.repeats += second.repeats;
    return false;
  };

  if (!free.empty() && report.score_start < options.stop_score && options.budget > 1) {
    const int left = options.budget - 1;
    if (options.global && left > 2) {
      globalThenLocal(x0, left, options.stop_score);
    } else if (left > 1) {
      search(nlopt::LN_SBPLX, best_x, left, options.stop_score, 0.15, 0.005);
    }
  }

  // The rescue of a walk that does not fit yet (ShapingOptions::rescue_budget), kept only if
  // it fits: a walk that fits nowhere keeps the first search's result and its finding (a foot
  // out of reach stays that, not some other limit the wider search traded it for).
  int fine_budget = options.fine_budget;
  if (!free.empty() && best < 0.0 && options.rescue_budget > 2) {
    const double first = best;
    const std::vector<double> first_x = best_x;
    const lag::PlanUsage first_usage = best_usage;
    const bool first_within = best_within;
    report.rescue.ran = true;
    report.rescue.first_score = best;
    report.rescue.first_binding = lag::bindingLimit(best_usage);
    int plans = report.evaluations;
    // From the rules' values, not from the first search's best: a best still out of reach was
    // chosen by the shortfall alone, and its other quantities went wherever that led (up the
    // 10 deg ramp a 27.5 deg toe-off and the ZMP point 1.5 cm further back than the rules').
    // Lowered from there, the constrained search fitted the 10 deg ramp in 23 plans; from the
    // first search's best it found no fit, and CRS2 took 129 plans more.
    if (best_usage.outOfReach() && !lowerComIntoReach(x0)) lowerComIntoReach(best_x);
    report.rescue.reach_plans = report.evaluations - plans;
    plans = report.evaluations;
    // every limit a constraint of its own, to the first fit and rescue_refine plans past it
    auto constrainedLocal = [&](int max_plans) {
      int fit_at = -1;
      MinimaxSearchOptions minimax;
      minimax.initial_step = options.rescue_step;
      minimax.max_evaluations = max_plans;
      minimax.stop_at = options.stop_score;
      maximiseWorstMargin(
          best_x, lag::shapingMargins(best_usage), minimax,
          [&](const std::vector<double>& x) {
            evaluate(x);
            return lag::shapingMargins(last_usage);
          },
          [&] {
            if (fit_at < 0 && best_within && best > 0.0) fit_at = report.evaluations;
            return fit_at >= 0 && report.evaluations - fit_at >= options.rescue_refine;
          });
    };
    // COBYLA from its own best again while a run still gains, before any global search: its
    // budget, not a dead end, had stopped it. Up the 8 deg ramp the first run went from -10.0
    // to -0.79; CRS2 then found nothing better in 106 plans, and COBYLA from the same best
    // fitted it in 14 more.
    for (int run = 0; run <= kLocalRestarts && !(best > 0.0); ++run) {
      const double before = best;
      constrainedLocal(options.rescue_local_budget);
      if (!(best - before >= kLocalRestartGain)) break;
    }
    report.rescue.local_plans = report.evaluations - plans;
    plans = report.evaluations;
    // No fit near the first search's best: NLopt's CRS2 over the whole box (seeded) from it,
    // for two thirds of rescue_budget, to a first fit, then the constrained local search from
    // CRS2's best. (With n quantities free CRS2 starts from 10 (n + 1) random points, so
    // within that budget it samples the box at random.)
    // A walk the retry (above) is for tries it before the global search: CRS2's 106 plans
    // never fitted what the local search left out of reach, while the retry fitted 0.2 m
    // steps of 1.2 s and the 1.1 cm forward descent. It is the same retry as after the first
    // try, started earlier; what it leaves refused goes on here.
    if (!(best > 0.0) && retryApplies(best, best_within, best_usage.outOfReach())) {
      report.retry.early = true;
      if (retry()) return std::move(*retried_report);
      plans = report.evaluations;  // the retry's plans are its own (ShapingReport::Retry)
    }
    if (!(best > 0.0) && options.rescue_global) {
      const int until = report.evaluations + options.rescue_budget;
      globalSearch(first_x, options.rescue_budget * 2 / 3, 0.0);
      constrainedLocal(until - report.evaluations);
    }
    report.rescue.global_plans = report.evaluations - plans;
    report.rescue.fitted = best > 0.0;
    if (best > 0.0) {
      fine_budget = std::max(fine_budget, options.rescue_fine_budget);
    } else {
      best = first;
      best_within = first_within;
      best_x = first_x;
      best_usage = first_usage;
    }
  }

  // The fine stage: the plan check `run` makes works at the model's tick, where a level
  // change's accelerations come out sharper than at the coarse one (on stairs a coarse fit by
  // 3 mm of dynamic ZMP was 70 mm out at 1 ms). If the coarse best scores below 0 there (a
  // limit broken, or the multibody ZMP or toe bearing outside the support), the local search
  // goes on at that tick for a few more plans. Only for a broken limit instead, the step onto
  // the 5 cm platform kept a 1 ms plan at -0.37 (toe bearing) and its run's ZMP margin fell
  // from 18.1 to 5.1 mm.
  // (a coarse best that keeps every target margin is left alone: 2° of range and 20 % of
  // torque cover the difference)
  // The best at 1 ms is kept even when it scores below 0: what scores below 0 without
  // breaking a limit (the multibody ZMP outside the planned support) still passes the plan
  // check, and it is never worse than the coarse best's own 1 ms plan. (Going back to the
  // coarse best instead put walk_slow's 0.56 km/h walk at 135° out of reach, 0.0 mm.)
  if (!free.empty() && fine_budget > 0 && best > 0.0 && best < options.stop_score) {
    const std::vector<double> coarse_x = best_x;
    dt = 0.0;
    best = -1e300;
    best_within = false;
    if (evaluate(coarse_x) < 0.0) search(nlopt::LN_SBPLX, coarse_x, fine_budget, 0.2, 0.05, 0.0);
  }
  apply(best_x, s);
  for (size_t k = 0; k < free.size(); ++k)
    report.values[free[k]].value = getAttribute(s, report.values[free[k]].attribute);
  report.score = best;
  report.usage = best_usage;
  report.plan = std::move(best_plan);
  report.binding = lag::bindingLimit(best_usage);

  // the retry after the first try, for a walk it is for that the rescue left alone
  if (retryApplies(report.score, lag::withinPlanLimits(report.usage), report.usage.outOfReach()) &&
      retry())
    return std::move(*retried_report);

  // Still refused, and its rules' values put a foot out of reach: COM dips at the steps that
  // stretch its legs (com_dips.hpp), measured at the rules' values, then the whole shaping again
  // with them, kept if its plan keeps every limit. At the end of a shaping, not first: with the
  // dips chosen before the first search every time a start is out of reach, 15 walks of the
  // suite shaped otherwise and 4 of them lost (0.2 m steps of 1.2 s and both descents refused,
  // the 10 deg climb at 1.14 x knee torque), while the walks refused until then gained. The
  // retry is a shaping too: its end tries them before the first try's global search goes on
  // (the 7 cm step-to climb on 0.28 m treads fits so in 300 plans; with the dips only after
  // the first try's global search, in 541). The same dips failed there are shaped again here,
  // scored as the first try scores and with its global search: a 2 cm board walked onto and
  // off in 0.10 m steps fits only so (skipping it lost that walk and one other).
  if (report.score <= 0.0 && !lag::withinPlanLimits(report.usage) &&
      report.binding_start == "reach" && !s.gait.given.count("com_dips") && at_rules.walk) {
    ComDipFit dips = fitComDips(at_rules, m, robot, initial, lag_model, options.plan_dt_s,
                                terrain, options.com_dips);
    // (dips that leave a foot out of reach all the same are not worth a shaping: the 0.6 m
    // steps of walk_step_too_long stayed 0.11 m past at the deepest, 6 cm)
    if (!dips.dips_m.empty() && dips.in_reach) {
      Scenario dipped = unshaped;
      dipped.gait.com_dips = dips.dips_m;
      dipped.gait.given.insert("com_dips");  // the search below keeps them as they are
      ShapingReport second = shapeScenario(dipped, m, robot, initial, lag_model, options);
      dipped.gait.given.erase("com_dips");
      if (lag::withinPlanLimits(second.usage) && !second.usage.outOfReach()) {
        second.evaluations += report.evaluations;
        second.repeats += report.repeats;
        second.score_start = report.score_start;
        second.binding_start = report.binding_start;
        second.com_dips = std::move(dips);
        second.com_dips.kept = true;
        second.wall_s =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
        s = std::move(dipped);
        return second;
      }
      report.evaluations += second.plans();  // what the dips cost, counted all the same
      dips.refused_binding = second.binding;
      dips.refused_score = second.score;
    }
    report.com_dips = std::move(dips);
  }
  report.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return report;
}

WalkPlan shapedPlan(ShapingReport& report, const std::function<WalkPlan()>& plan_now) {
  if (!report.plan) return plan_now();
  WalkPlan plan = std::move(*report.plan);
  report.plan.reset();
  return plan;
}

std::string shapingSummary(const ShapingReport& r) {
  if (!r.applied) return "  shaping:         off (the fixed gait, as written)\n";
  char buf[512];
  std::string out;
  std::snprintf(buf, sizeof(buf),
                "  shaping:         auto, worst normalised margin %.2f -> %.2f (binding %s -> "
                "%s; 1 keeps every target), %d plans in %.2f s\n",
                r.score_start, r.score, r.binding_start.c_str(), r.binding.c_str(), r.plans(),
                r.wall_s);
  out += buf;
  if (r.rescue.ran) {
    std::string parts;
    if (r.rescue.reach_plans > 0)
      parts += std::to_string(r.rescue.reach_plans) + " plans lowering com_height into reach, ";
    parts += std::to_string(r.rescue.local_plans) + " of the search with each limit a constraint";
    if (r.rescue.global_plans > 0)
      parts += ", " + std::to_string(r.rescue.global_plans) + " of the global search";
    std::snprintf(buf, sizeof(buf), "  rescue:          from %.2f (binding %s) after the first search: %s; %s\n",
                  r.rescue.first_score, r.rescue.first_binding.c_str(), parts.c_str(),
                  r.rescue.fitted ? "fits" : "no fit, the first search's values stand");
    out += buf;
  }
  if (r.retry.ran) {
    std::snprintf(buf, sizeof(buf),
                  "  retry:           no fit with a foot out of reach scored by its first tick%s; "
                  "scored by the walk's worst reach shortfall, %d plans: %s (%.2f, binding %s)\n",
                  r.retry.early ? " (before the global search)" : "", r.retry.plans,
                  r.retry.score > 0.0 ? "fits"
                  : r.retry.early     ? "no fit, the first try goes on"
                                      : "no fit, the first try stands",
                  r.retry.score, r.retry.binding.c_str());
    out += buf;
  }
  if (!r.com_dips.dips_m.empty()) {
    int dipped = 0;
    double deepest = 0.0;
    std::string which;  // the steps dipped, 1-based as plan's step numbers
    for (size_t n = 0; n < r.com_dips.dips_m.size(); ++n) {
      const double d = r.com_dips.dips_m[n];
      if (d > 0.0) which += (which.empty() ? "" : ", ") + std::to_string(n + 1);
      dipped += d > 0.0;
      deepest = std::max(deepest, d);
    }
    std::string refused = "; shaped with them the walk is refused all the same";
    if (!r.com_dips.refused_binding.empty()) {
      char why[128];
      std::snprintf(why, sizeof(why), " (%.2f, binding %s)", r.com_dips.refused_score,
                    r.com_dips.refused_binding.c_str());
      refused += why;
    }
    char line[1024];  // the step list can be long
    std::snprintf(line, sizeof(line),
                  "  com dips:        %s %d of %zu steps (%s), the COM up to %.1f mm lower around "
                  "their double support: at the rules' values a leg %.1f mm %s full stretch "
                  "at worst -> %.1f mm %s (%d plans)%s\n",
                  r.com_dips.kept ? "after a first try left a foot out of reach," : "tried at",
                  dipped, r.com_dips.dips_m.size(), which.c_str(), 1000 * deepest,
                  1000 * std::abs(r.com_dips.excess_before_m),
                  r.com_dips.excess_before_m > 0 ? "past" : "short of",
                  1000 * std::abs(r.com_dips.excess_after_m),
                  r.com_dips.excess_after_m > 0 ? "past it" : "short of it", r.com_dips.plans,
                  r.com_dips.kept            ? "; the walk below is shaped with them"
                  : !r.com_dips.in_reach     ? "; still out of reach, not shaped with them"
                                             : refused.c_str());
    out += line;
  }
  for (const ShapedValue& v : r.values) {
    if (!v.given && !v.free && v.value == 0.0) continue;  // not needed by this walk
    if (v.given)
      std::snprintf(buf, sizeof(buf), "    %-22s %8.4g  (written in the file)\n",
                    v.attribute.c_str(), v.value);
    else if (std::abs(v.value - v.start) > 1e-9)
      std::snprintf(buf, sizeof(buf), "    %-22s %8.4g  (rule %.4g: %s; moved by the search)\n",
                    v.attribute.c_str(), v.value, v.start, v.why.c_str());
    else
      std::snprintf(buf, sizeof(buf), "    %-22s %8.4g  (%s)\n", v.attribute.c_str(), v.value,
                    v.why.c_str());
    out += buf;
  }
  return out;
}

std::string writeShapedScenario(const Scenario& s, const ShapingReport& report) {
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(s.file.c_str()) != tinyxml2::XML_SUCCESS)
    throw InputError(s.file, std::string("cannot read the scenario again: ") + doc.ErrorStr());
  tinyxml2::XMLElement* root = doc.RootElement();
  tinyxml2::XMLElement* gait = root->FirstChildElement("gait");
  if (!gait) gait = root->InsertNewChildElement("gait");
  tinyxml2::XMLElement* walk = root->FirstChildElement("walk");
  // the model path as this run resolved it: the tuned file may live in another folder
  if (tinyxml2::XMLElement* robot = root->FirstChildElement("robot"))
    robot->SetAttribute("model", std::filesystem::absolute(s.robot_model).string().c_str());
  // the values as found, used exactly: the shaping that chose them is done
  gait->SetAttribute("shaping", "off");
  for (const ShapedValue& v : report.values) {
    if (v.given) continue;
    char buf[64];
    std::snprintf(buf, sizeof(buf), "%.5g", v.value);
    if (v.attribute == "toe_off_reversed")
      gait->SetAttribute(v.attribute.c_str(), v.value > 2.5   ? "backwards"
                                              : v.value > 1.5 ? "descents"
                                              : v.value > 0.5 ? "on"
                                                              : "off");
    else if (v.attribute == "stance_heel_rise")
      gait->SetAttribute(v.attribute.c_str(), v.value > 0.5 ? "on" : "off");
    else if (isWalkAttribute(v.attribute) && walk)
      walk->SetAttribute(v.attribute.c_str(), buf);
    else if (!isWalkAttribute(v.attribute))
      gait->SetAttribute(v.attribute.c_str(), buf);
  }
  if (report.com_dips.kept) {
    std::string dips;
    for (double d : report.com_dips.dips_m) {
      char buf[32];
      std::snprintf(buf, sizeof(buf), "%s%.9g", dips.empty() ? "" : " ", d);
      dips += buf;
    }
    gait->SetAttribute("com_dips", dips.c_str());
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

}  // namespace rh1
