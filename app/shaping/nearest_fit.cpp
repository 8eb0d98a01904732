#include "app/shaping/nearest_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "app/core/progress_bar.hpp"
#include "app/shaping/gait_shaper.hpp"
#include "app/plan/walk_plan.hpp"
#include "app/world/placed_scenario.hpp"

namespace rh1 {
namespace {

constexpr int kBisections = 5;
// each terrain candidate is a world and a plan of its own: a tenth of the height bisected
// three times, to 1.25 % of it (2 mm of a 14 cm stair)
constexpr int kTerrainBisections = 3;
constexpr int kShapingBudget = 12;  // per candidate: a short search, as for a step changed online

// How long a candidate's shaping searches
enum class Search {
  kShort,             // a short first search (kShapingBudget), then the rescue
  kShortNoRescue,     // the terrain's candidates, each a world of its own: a tenth of the cost
  kAsRun,             // exactly as `run` shapes
};

// the candidate shaped, then the plan check at the model's tick
bool fits(Scenario candidate, const mjModel* m, const RobotModel& robot, const mjData* initial,
          const LagModel& lag_model, Search search = Search::kShort) {
  try {
    ShapingOptions options;
    if (search != Search::kAsRun) {
      options.budget = kShapingBudget;
      options.worst_reach_retry = false;  // a short search: no second try
      options.com_dips.rounds = 0;        // nor COM dips and a shaping again with them
    }
    if (search == Search::kShortNoRescue) options.rescue_budget = 0;
    ShapingReport shaping = shapeScenario(candidate, m, robot, initial, lag_model, options);
    const WalkPlan plan = shapedPlan(shaping, [&] {
      return planScenarioWalk(m, robot, candidate, initial, lag_model);
    });
    return !plan.joints.empty() && !plan.unreachable && plan.violations.empty();
  } catch (const std::exception&) {
    return false;  // a candidate the planner refuses outright does not fit
  }
}

// A step's width is scaled towards the format's standing width, not towards zero: the feet
// side by side at the default distance is the step of no length sideways.
const double kStandingWidth_m = StepSpec{}.ly;

double longestStep(const Scenario& s) {
  double longest = 0.0;
  for (const StepSpec& step : s.walk->steps) longest = std::max(longest, std::abs(step.lx));
  return longest;
}

// the step width farthest from standing (wider or narrower) [m]
double widestStep(const Scenario& s) {
  double widest = kStandingWidth_m;
  for (const StepSpec& step : s.walk->steps)
    if (std::abs(step.ly - kStandingWidth_m) > std::abs(widest - kStandingWidth_m))
      widest = step.ly;
  return widest;
}

double scaledWidth(double ly, double k) {
  return kStandingWidth_m + k * (ly - kStandingWidth_m);
}

Scenario withStepsScaled(const Scenario& s, double k) {
  Scenario c = s;
  for (StepSpec& step : c.walk->steps) {
    step.lx *= k;
    step.ly = scaledWidth(step.ly, k);
    step.yaw_deg *= k;
  }
  for (CommandEvent& command : c.commands) {
    if (command.lx) *command.lx *= k;
    if (command.ly) *command.ly = scaledWidth(*command.ly, k);
    if (command.yaw_deg) *command.yaw_deg *= k;
  }
  return c;
}

// "steps of 0.180 m fit (the longest asked: 0.190 m)", with the width when it was scaled too
std::string shorterStepsText(double k, double longest, double widest, bool lengthwise,
                             bool widthwise) {
  char buf[256];
  if (lengthwise && widthwise)
    std::snprintf(buf, sizeof(buf),
                  "steps of %.3f m, %.3f m apart, fit (the longest asked: %.3f m, the widest: "
                  "%.3f m)",
                  k * longest, scaledWidth(widest, k), longest, widest);
  else if (widthwise)
    std::snprintf(buf, sizeof(buf), "steps %.3f m apart fit (the widest asked: %.3f m)",
                  scaledWidth(widest, k), widest);
  else
    std::snprintf(buf, sizeof(buf), "steps of %.3f m fit (the longest asked: %.3f m)",
                  k * longest, longest);
  return buf;
}

Scenario withStepsSlowed(const Scenario& s, double f) {
  Scenario c = s;
  c.gait.step_time *= f;
  c.gait.double_support *= f;
  c.duration *= f;  // the same walk, taking longer
  return c;
}

// The terrain's heights: its highest stair rise [m] and steepest ramp [deg] (0: none).
struct TerrainHeights {
  double rise_m = 0, slope_deg = 0;
  bool boxes = false;  // raised boxes (platforms, kerbs)
  bool any() const { return rise_m > 0 || slope_deg > 0 || boxes; }
};

TerrainHeights terrainHeights(const TerrainSpec& t) {
  TerrainHeights h;
  for (const StairsSpec& st : t.stairs) h.rise_m = std::max(h.rise_m, std::abs(st.rise));
  for (const RampSpec& r : t.ramps) h.slope_deg = std::max(h.slope_deg, std::abs(r.angle_deg));
  for (const BoxSpec& b : t.boxes) h.boxes = h.boxes || b.pos[2] + b.size[2] > 0.005;
  return h;
}

double scaledAngle(double deg, double k) {
  return std::atan(k * std::tan(deg * M_PI / 180.0)) * 180.0 / M_PI;
}

// The same terrain k x as high: every stair's base and rise, every ramp's start height and the
// tangent of its slope, every box's centre height and half-height (a tilted box's tilt is
// kept), and the heights and slopes the walk gives its landings itself (a step's or a
// command's lz, roll and pitch). The footholds stay where they were written, so the walk meets
// the same edges, lower.
Scenario withTerrainScaled(const Scenario& s, double k) {
  Scenario c = s;
  for (StepSpec& step : c.walk->steps) {
    if (step.lz) *step.lz *= k;
    if (step.roll_deg) *step.roll_deg = scaledAngle(*step.roll_deg, k);
    if (step.pitch_deg) *step.pitch_deg = scaledAngle(*step.pitch_deg, k);
  }
  for (CommandEvent& command : c.commands) {
    if (command.lz) *command.lz *= k;
    if (command.roll_deg) *command.roll_deg = scaledAngle(*command.roll_deg, k);
    if (command.pitch_deg) *command.pitch_deg = scaledAngle(*command.pitch_deg, k);
  }
  for (StairsSpec& st : c.terrain.stairs) st.z *= k, st.rise *= k;
  for (RampSpec& r : c.terrain.ramps) {
    r.z *= k;
    r.angle_deg = scaledAngle(r.angle_deg, k);
  }
  for (BoxSpec& b : c.terrain.boxes) b.pos[2] *= k, b.size[2] *= k;
  return c;
}

// The same walk on flat ground: no terrain pieces, and no heights or slopes of the walk's own
// (its steps' and commands' lz, roll and pitch).
Scenario onFlatGround(const Scenario& s) {
  Scenario c = withTerrainScaled(s, 0.0);
  c.terrain = TerrainSpec{};
  return c;
}

// "stairs of 0.062 m rise fit (the highest asked: 0.080 m)", or for ramps, or for both
std::string lowerTerrainText(double k, const TerrainHeights& h) {
  // rounded down: the figure printed is never above the one that fitted
  const double rise = std::floor(k * h.rise_m * 1000.0) / 1000.0;
  const double slope = std::floor(scaledAngle(h.slope_deg, k) * 10.0) / 10.0;
  char buf[256];
  if (h.rise_m > 0 && h.slope_deg > 0)
    std::snprintf(buf, sizeof(buf),
                  "the terrain %.2f x as high fits: stairs of %.3f m rise, ramps of %.1f deg "
                  "(the highest asked: %.3f m, %.1f deg)",
                  k, rise, slope, h.rise_m, h.slope_deg);
  else if (h.rise_m > 0)
    std::snprintf(buf, sizeof(buf), "stairs of %.3f m rise fit (the highest asked: %.3f m)", rise,
                  h.rise_m);
  else if (h.slope_deg > 0)
    std::snprintf(buf, sizeof(buf), "ramps of %.1f deg fit (the steepest asked: %.1f deg)", slope,
                  h.slope_deg);
  else
    std::snprintf(buf, sizeof(buf), "the terrain %.2f x as high fits", k);
  return buf;
}

// the largest k in (0, 1) (or the smallest f in (1, 2]) at which `fits_at` holds, by
// bisection from `fail` (known not to fit) towards `pass_end`; NaN when even that does not
template <typename FitsAt>
double bisect(double fail, double pass_end, FitsAt fits_at, int bisections = kBisections) {
  if (!fits_at(pass_end)) return std::nan("");
  double bad = fail, good = pass_end;
  for (int i = 0; i < bisections; ++i) {
    const double mid = 0.5 * (bad + good);
    if (fits_at(mid))
      good = mid;
    else
      bad = mid;
  }
  return good;
}

// a k in [far, fail) at which `fits_at` holds, where fitting need not be monotonic in k: the
// first fit going down in tenths from `fail`, then bisected against the tenth above it (a fit
// only between `fail` and the first tenth below it is missed); NaN when none down to `far` fits
template <typename FitsAt>
double scanThenBisect(double fail, double far, FitsAt fits_at) {
  for (double k = fail - 0.1; k > far - 1e-9; k -= 0.1) {
    if (!fits_at(k)) continue;
    // k is known to fit: the bisection's first check of it is not planned again
    return bisect(
        k + 0.1, k, [&](double x) { return x == k || fits_at(x); }, kTerrainBisections);
  }
  return std::nan("");
}

}  // namespace

NearestFit findNearestFit(const Scenario& s, const mjModel* m, const RobotModel& robot,
                          const mjData* initial, const LagModel& lag_model, bool progress) {
  NearestFit out;
  if (!s.walk) return out;
  char buf[256];
  std::string tried;

  const double longest = longestStep(s), widest = widestStep(s);
  const bool lengthwise = longest > 0.02;
  const bool widthwise = std::abs(widest - kStandingWidth_m) > 0.02;
  const TerrainHeights heights = terrainHeights(s.terrain);
  // followed terrain with nothing on it is flat ground too: scaled footholds meet no edge
  const bool try_steps = (s.walk->terrain == TerrainMode::kFlat || !heights.any()) &&
                         (lengthwise || widthwise);
  const bool try_terrain = s.walk->terrain == TerrainMode::kFollow && heights.any();
  // up to 18 s of plans on stairs: a bar for a person watching, candidate by candidate (the
  // most each direction can take; a scan that fits early ends sooner)
  std::optional<ProgressBar> bar;
  if (progress)
    bar.emplace("nearest fit", (try_steps ? 1 + kBisections : 0) +
                                   (try_terrain ? 10 + 2 * kTerrainBisections + 2 : 0) +
                                   1 + kBisections);
  const auto tried_one = [&](const char* what, double x, bool fit) {
    char item[64];
    std::snprintf(item, sizeof(item), "%s %.2f: %s", what, x, fit ? "fits" : "no");
    if (bar) bar->advance(item);
    return fit;
  };
  const auto fitsAsPlaced = [&](const Scenario& candidate) {
    return fits(candidate, m, robot, initial, lag_model);
  };
  // the largest share of the steps' lengths that fits on flat ground: 1 when all of them do,
  // NaN when not even a fifth does (each candidate planned in the one flat world, with the
  // terrain candidates' short search, which names shorter steps than a flat walk's search
  // would: for the 6 cm stairs' 0.30 m steps 0.180 m in 3.9 s of refusal, where the flat
  // walk's search names 0.210 m in 10.5 s; a refusal's finding is not worth the difference)
  const auto flatSteps = [&]() {
    const Scenario flat = onFlatGround(s);
    try {
      const PlacedScenario world = placeScenario(flat);
      const auto fitsFlat = [&](double x) {
        return tried_one("steps on flat ground", x,
                         fits(withStepsScaled(flat, x), world.m(), world.robot,
                              world.data.get(), world.lag_model, Search::kShortNoRescue));
      };
      if (fitsFlat(1.0)) return 1.0;
      return bisect(1.0, 0.2, fitsFlat, kTerrainBisections);
    } catch (const std::exception&) {
      return std::nan("");  // a flat world the bench cannot build tells nothing
    }
  };
  const auto onFlatGroundText = [&](double k) -> std::string {
    if (std::isnan(k)) return "nor on flat ground do steps down to a fifth of their length";
    if (k >= 1.0) return "on flat ground the same steps fit";
    return "on flat ground " + shorterStepsText(k, longest, widest, lengthwise, widthwise);
  };
  if (try_steps) {
    // the shortest steps that still walk: a fifth of what was asked
    const double k = bisect(1.0, 0.2, [&](double x) {
      return tried_one("steps", x, fitsAsPlaced(withStepsScaled(s, x)));
    });
    if (!std::isnan(k)) {
      out.found = true;
      out.text = shorterStepsText(k, longest, widest, lengthwise, widthwise);
    } else {
      tried += "no steps down to a fifth of their length fit";
    }
  }
  if (try_terrain) {
    // the highest terrain that still walks, down to a tenth: each candidate is its own world
    // (the terrain the plan's footholds are fitted to), the robot placed on it as at a start.
    // Scanned down before the bisection: lower is not always easier (stairs_up_10cm's walk
    // fits its 10 cm stairs, and on 1.4 cm ones puts the lead foot out of reach at step 7)
    const auto fitsLower = [&](double x, Search search) {
      const Scenario lower = withTerrainScaled(s, x);
      bool fit = false;
      try {
        const PlacedScenario world = placeScenario(lower);
        fit = fits(lower, world.m(), world.robot, world.data.get(), world.lag_model, search);
      } catch (const std::exception&) {
        // a lower world the bench cannot build does not fit
      }
      return tried_one(search == Search::kAsRun ? "terrain as run" : "terrain", x, fit);
    };
    double k = scanThenBisect(1.0, 0.1, [&](double x) { return fitsLower(x, Search::kShortNoRescue); });
    // None fits with the short search: the lowest shaped exactly as `run` shapes it, and up
    // from there in tenths while that fits (a walk down 2 cm stairs in 0.20 m steps fitted
    // nowhere with the short search, and at a tenth as `run` shapes it). Only then is "no
    // terrain fits" what `run` would find.
    if (std::isnan(k) && fitsLower(0.1, Search::kAsRun)) {
      k = 0.1;
      while (k < 0.85 && fitsLower(k + 0.1, Search::kAsRun)) k += 0.1;
    }
    if (!std::isnan(k)) {
      out.found = true;
      out.text = lowerTerrainText(k, heights);
    } else {
      tried += "no terrain down to a tenth of its height fits";
      // Then the same steps on flat ground, which tells the terrain from the steps: 6 cm
      // stairs a tread per foot on 0.30 m treads fit at no height, and on flat ground the
      // same steps do not fit either. Not a fit of this walk (shorter steps would land
      // elsewhere on the terrain), so it is said as a finding.
      if (lengthwise || widthwise) tried += "; " + onFlatGroundText(flatSteps());
    }
  }
  const double f = bisect(1.0, 2.0, [&](double x) {
    return tried_one("step time", x, fitsAsPlaced(withStepsSlowed(s, x)));
  });
  if (bar) bar->finish();
  if (!std::isnan(f)) {
    std::snprintf(buf, sizeof(buf), "%s%.2f s steps (%.2f s double support) fit (asked: %.2f s)",
                  out.found ? "; or " : "", f * s.gait.step_time, f * s.gait.double_support,
                  s.gait.step_time);
    out.found = true;
    out.text += buf;
  } else {
    tried += std::string(tried.empty() ? "" : "; ") + "no step time up to twice the asked fits";
  }
  if (!out.found) out.text = tried.empty() ? "no nearby change fits" : tried;
  return out;
}

}  // namespace rh1
