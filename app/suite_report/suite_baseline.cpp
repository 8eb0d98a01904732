#include "app/suite_report/suite_baseline.hpp"

#include <iterator>

namespace rh1 {

BaselineComparison compareWithBaseline(const Baseline& baseline, const std::string& baseline_path,
                                       const std::vector<ScenarioResult>& results,
                                       const std::optional<std::set<std::string>>& whole_suite) {
  BaselineComparison comparison;
  comparison.regressions.resize(results.size());
  for (size_t i = 0; i < results.size(); ++i) {
    const ScenarioResult& r = results[i];
    if (!r.report.is_object()) continue;
    if (!baseline.scenarios.contains(r.job.name)) {
      comparison.notes.push_back(r.job.name + " (" + r.job.key + ") is not in the baseline " +
                                 baseline_path + " (add it with --update-baseline)");
      continue;
    }
    comparison.regressions[i] = compareToBaseline(r.job.name, baseline.scenarios.at(r.job.name),
                                                  r.report, baseline.tolerances);
  }
  if (whole_suite)
    for (const auto& [name, entry] : baseline.scenarios.items())
      if (!whole_suite->count(name))
        comparison.notes.push_back(name + " is in the baseline but not in the suite");
  return comparison;
}

void refreshBaseline(Baseline& baseline, const std::vector<ScenarioResult>& results,
                     const std::optional<std::set<std::string>>& whole_suite) {
  if (whole_suite)
    for (auto it = baseline.scenarios.begin(); it != baseline.scenarios.end();)
      it = whole_suite->count(it.key()) ? std::next(it) : baseline.scenarios.erase(it);
  for (const auto& r : results)
    if (r.report.is_object()) baseline.scenarios[r.job.name] = baselineEntry(r.report, r.job.key);
}

}  // namespace rh1
