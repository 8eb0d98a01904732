// What the suite prints on stdout once every scenario has run, below the table
// (suite_table.hpp): what went wrong with each scenario, and the final line that counts it.
#pragma once

#include <string>
#include <vector>

#include "app/suite_report/baseline.hpp"
#include "app/suite/suite_runner.hpp"

namespace rh1 {

struct SuiteTally {
  size_t scenarios = 0;
  int ok = 0;            // as expected and no regression
  int not_expected = 0;  // judged, verdict not as expected
  int errors = 0;        // bad input, crash, timeout, internal error
  int regressed = 0;     // at least one regression
};

// `regressions[i]` belongs to result i, here and below.
SuiteTally tallyResults(const std::vector<ScenarioResult>& results,
                        const std::vector<std::vector<Regression>>& regressions);

// Per scenario that is not as expected: why (each failed criterion, or the error with the last
// lines of the child's stderr); then each regression. Empty when all is well.
std::string problemsText(const std::vector<ScenarioResult>& results,
                         const std::vector<std::vector<Regression>>& regressions);

// "suite (shard 2/4): 31 scenarios: 30 ok, 1 failed (...) in 12.3 s with -j 2\n";
// `shard_label` from shardLabel().
std::string suiteSummaryLine(const SuiteTally& tally, const std::string& shard_label,
                             double wall_time_s, int jobs);

}  // namespace rh1
