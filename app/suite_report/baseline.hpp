// Baselines: the metrics of every scenario at a known-good state (scenarios/baseline.json),
// and the rules that call a new result a regression against them.
//
// File format (JSON, keys sorted, 2-space indent, numbers rounded to 6 significant digits):
//   { "format": 1,
//     "tolerances": { "min_zmp_margin_rel": 0.2, "min_zmp_margin_abs_m": 0.005,
//                     "max_torque_ratio_rel": 0.1, "max_torque_ratio_abs": 0.001 },
//     "scenarios": { "<name>": { "file": "<key>", "expected": "pass", "passed": true,
//                                "verdict_ok": true, "metrics": { ... } } } }
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rh1 {

// How far a metric may move before it is a regression. Each allowance is the larger of a
// relative and an absolute one, so that tiny baseline values do not make noise fatal.
struct Tolerances {
  double min_zmp_margin_rel = 0.20;     // shrink allowed: 20 % of the baseline margin...
  double min_zmp_margin_abs_m = 0.005;  // ...or 5 mm [m], whichever is larger
  double max_torque_ratio_rel = 0.10;   // growth allowed: 10 % of the baseline ratio...
  double max_torque_ratio_abs = 0.001;  // ...or 0.001 x nominal, whichever is larger
};

struct Regression {
  std::string scenario;
  std::string metric;   // verdict, min_zmp_margin, max_torque_ratio
  std::string message;  // values, baseline, allowance and the rule that set it
};

struct Baseline {
  Tolerances tolerances;
  nlohmann::json scenarios = nlohmann::json::object();  // name -> entry
};

// Reads a baseline file; throws InputError (exit 2) when unreadable or malformed.
Baseline loadBaseline(const std::string& path);

// The baseline entry for one scenario's report (metrics rounded, no wall-clock values).
nlohmann::json baselineEntry(const nlohmann::json& report, const std::string& key);

// The regressions of `report` against `entry`. Metric rules apply to scenarios expected to
// pass (an expected failure's metrics describe the failure); the verdict rule to all: a
// scenario judged as expected in the baseline that no longer is.
std::vector<Regression> compareToBaseline(const std::string& scenario, const nlohmann::json& entry,
                                          const nlohmann::json& report,
                                          const Tolerances& tolerances);

// The file's text: stable formatting, sorted keys, trailing newline.
std::string baselineText(const Baseline& baseline);

}  // namespace rh1
