// A suite run against its baseline (baseline.hpp has the file and the per-scenario rules):
// the regressions and notes of a comparison, and the baseline refreshed from a run.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/suite_report/baseline.hpp"
#include "app/suite/suite_runner.hpp"

namespace rh1 {

struct BaselineComparison {
  std::vector<std::vector<Regression>> regressions;  // [i]: result i's; empty: none
  std::vector<std::string> notes;  // scenarios only one side knows: reported, not failed
};

// Every result that has a report, against its entry. `whole_suite` holds the names of every
// scenario of the suite when it ran whole, and is nullopt for a shard: only a whole run can
// tell that a baseline entry's scenario has gone. `baseline_path` names the file in notes.
BaselineComparison compareWithBaseline(const Baseline& baseline, const std::string& baseline_path,
                                       const std::vector<ScenarioResult>& results,
                                       const std::optional<std::set<std::string>>& whole_suite);

// The entries of every result with a report replace their old ones; a scenario without a
// report keeps its old entry. A whole run (`whole_suite`, as above) also drops the entries
// of scenarios no longer in the suite; a shard only refreshes its own.
void refreshBaseline(Baseline& baseline, const std::vector<ScenarioResult>& results,
                     const std::optional<std::set<std::string>>& whole_suite);

}  // namespace rh1
