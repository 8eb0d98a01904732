#include "app/suite_report/suite_console.hpp"

#include <cstdio>
#include <sstream>

#include "app/suite_report/suite_table.hpp"

namespace rh1 {
namespace {

// The last `count` lines of `text`, each behind `prefix`.
std::string lastLines(const std::string& text, size_t count, const std::string& prefix) {
  std::istringstream in(text);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string out;
  for (size_t i = lines.size() > count ? lines.size() - count : 0; i < lines.size(); ++i)
    out += prefix + lines[i] + '\n';
  return out;
}

}  // namespace

SuiteTally tallyResults(const std::vector<ScenarioResult>& results,
                        const std::vector<std::vector<Regression>>& regressions) {
  SuiteTally tally;
  tally.scenarios = results.size();
  for (size_t i = 0; i < results.size(); ++i) {
    const Outcome o = results[i].outcome;
    tally.ok += o == Outcome::kAsExpected && regressions[i].empty();
    tally.not_expected += o == Outcome::kNotAsExpected;
    tally.errors += o == Outcome::kError || o == Outcome::kBadInput;
    tally.regressed += !regressions[i].empty();
  }
  return tally;
}

std::string problemsText(const std::vector<ScenarioResult>& results,
                         const std::vector<std::vector<Regression>>& regressions) {
  std::ostringstream out;
  for (size_t i = 0; i < results.size(); ++i) {
    const ScenarioResult& r = results[i];
    if (r.outcome == Outcome::kNotAsExpected) {
      out << "NOT AS EXPECTED " << r.job.name << " (" << r.job.file << "):\n";
      for (const auto& p : verdictProblems(r, true)) out << "  " << p << '\n';
    } else if (r.outcome != Outcome::kAsExpected) {
      out << verdictLabel(r) << ' ' << r.job.name << " (" << r.job.file << "): " << r.error
          << '\n'
          << lastLines(r.stderr_tail, 5, "  | ");
    }
    for (const auto& reg : regressions[i])
      out << "REGRESSION " << r.job.name << ": " << reg.message << '\n';
  }
  return out.str();
}

std::string suiteSummaryLine(const SuiteTally& tally, const std::string& shard_label,
                             double wall_time_s, int jobs) {
  char line[256];
  std::snprintf(line, sizeof(line),
                "suite%s: %zu scenarios: %d ok, %zu failed (%d not as expected, %d errors, "
                "%d regressions) in %.1f s with -j %d\n",
                shard_label.c_str(), tally.scenarios, tally.ok,
                tally.scenarios - static_cast<size_t>(tally.ok), tally.not_expected,
                tally.errors, tally.regressed, wall_time_s, jobs);
  return line;
}

}  // namespace rh1
