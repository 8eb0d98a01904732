#include "app/cli/suite_command.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <vector>

#include "app/cli/suite_outputs.hpp"
#include "app/core/errors.hpp"
#include "app/core/exit_codes.hpp"
#include "app/suite_report/baseline.hpp"
#include "app/suite/command_guard.hpp"
#include "app/suite/shard.hpp"
#include "app/suite_report/suite_baseline.hpp"
#include "app/suite/suite_discovery.hpp"
#include "app/suite/suite_runner.hpp"
#include "app/suite_report/suite_console.hpp"
#include "app/suite_report/suite_table.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;

using namespace exit_code;  // NOLINT: the codes read as words here

void checkArgs(const SuiteArgs& a) {
  if (a.video && a.out_dir.empty()) throw InputError("", "--video needs --out DIR");
  if (a.update_baseline && a.baseline.empty())
    throw InputError("", "--update-baseline needs --baseline FILE (the file to rewrite)");
  if (!(a.timeout_s > 0)) throw InputError("", "--timeout must be positive");
  if (a.jobs < 0) throw InputError("", "-j must be at least 1");
}

// The suite, and the part of it this run takes.
struct SuiteScenarios {
  std::vector<SuiteEntry> all;
  std::optional<Shard> shard;
  std::vector<SuiteEntry> entries;  // the shard's, in discovery order

  // The name of every scenario when the suite runs whole; nullopt for a shard.
  std::optional<std::set<std::string>> wholeSuite() const {
    if (shard) return std::nullopt;
    std::set<std::string> names;
    for (const auto& e : all) names.insert(e.name);
    return names;
  }
};

SuiteScenarios suiteScenarios(const SuiteArgs& a) {
  SuiteScenarios s;
  s.all = discoverScenarios(a.dir);
  if (s.all.empty())
    throw InputError(a.dir, "no scenario files (*.xml with a <scenario> root) under it");
  if (!a.shard.empty()) s.shard = parseShard(a.shard);
  for (size_t i : shardPositions(s.all.size(), s.shard.value_or(Shard{})))
    s.entries.push_back(s.all[i]);
  return s;
}

bool comparesWithBaseline(const SuiteArgs& a) {
  return !a.baseline.empty() && !a.update_baseline;
}

// The baseline to compare with, or the one to rewrite (empty when the file is new).
Baseline readBaseline(const SuiteArgs& a) {
  if (comparesWithBaseline(a) || (a.update_baseline && fs::exists(a.baseline)))
    return loadBaseline(a.baseline);
  return {};
}

// One child per scenario: its report (and telemetry, video) in --out, else in scratch.
std::vector<ScenarioJob> scenarioJobs(const SuiteArgs& a, const std::vector<SuiteEntry>& entries,
                                      const std::string& scratch) {
  const fs::path dir = a.out_dir.empty() ? fs::path(scratch) : fs::path(a.out_dir);
  std::vector<ScenarioJob> jobs;
  for (const auto& e : entries) {
    ScenarioJob job{e.key, e.file, e.name, "", "", "", e.duration_s};
    job.report_path = (dir / (e.name + ".json")).string();
    // telemetry is kept with --out; for a page without --out it is only needed (in
    // scratch) to plot what fails
    if (!a.out_dir.empty() || !a.html.empty())
      job.telemetry_path = (dir / (e.name + ".csv")).string();
    if (a.video) job.video_path = (dir / (e.name + ".mp4")).string();
    job.no_nearest_fit = e.expect_fail;
    jobs.push_back(job);
  }
  return jobs;
}

// Scenarios the baseline does not know are only noted; without a comparison nothing regresses.
BaselineComparison compareIfAsked(const SuiteArgs& a, const Baseline& baseline,
                                  const std::vector<ScenarioResult>& results,
                                  const SuiteScenarios& scenarios) {
  if (comparesWithBaseline(a))
    return compareWithBaseline(baseline, a.baseline, results, scenarios.wholeSuite());
  BaselineComparison none;
  none.regressions.resize(results.size());
  return none;
}

int outcomeCode(Outcome o) {
  switch (o) {
    case Outcome::kAsExpected:
      return kOk;
    case Outcome::kNotAsExpected:
      return kFailed;
    case Outcome::kBadInput:
      return kBadInput;
    case Outcome::kError:
      break;
  }
  return kInternal;
}

// The worst of every scenario's code; a regression fails the suite as a failed walk does.
int suiteExitCode(const SuiteRun& run) {
  int code = kOk;
  for (size_t i = 0; i < run.results.size(); ++i) {
    code = std::max(code, outcomeCode(run.results[i].outcome));
    if (!run.comparison.regressions[i].empty()) code = std::max(code, kFailed);
  }
  return code;
}

// The table, then what went wrong, then the notes and one final line.
void printResults(const SuiteRun& run) {
  std::cout << resultsTable(run.results, run.comparison.regressions)
            << problemsText(run.results, run.comparison.regressions);
  for (const auto& note : run.comparison.notes) std::cout << "note: " << note << '\n';
  std::cout << run.summary_line << std::flush;
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int suiteCommand(const SuiteArgs& a) {
  return guardCommand("no results written", [&] {
    checkArgs(a);
    const auto wall_start = std::chrono::steady_clock::now();
    const SuiteScenarios scenarios = suiteScenarios(a);
    Baseline baseline = readBaseline(a);
    SuiteOutputs outputs(a);  // every path writable before minutes of simulation

    // one child per scenario
    TempDir work("rh1bench-suite-");
    const RunnerOptions options = runnerOptions(a.executable, a.jobs, a.timeout_s, work.path());
    SuiteRun run;
    run.results = runScenarioJobs(scenarioJobs(a, scenarios.entries, work.path()), options);
    run.comparison = compareIfAsked(a, baseline, run.results, scenarios);
    run.compared_with = comparesWithBaseline(a) ? &baseline : nullptr;
    run.shard_label = shardLabel(scenarios.shard);

    run.summary_line =
        suiteSummaryLine(tallyResults(run.results, run.comparison.regressions), run.shard_label,
                         secondsSince(wall_start), options.jobs);
    printResults(run);

    // files; last, as they take the longest, the artefacts of what failed and the page
    if (outputs.junit) writeJunit(*outputs.junit, a.dir, run);
    if (outputs.baseline)
      writeRefreshedBaseline(*outputs.baseline, a.baseline, baseline, run, scenarios.wholeSuite());
    const std::vector<Artefacts> artefacts =
        writeFailureArtefacts(a, outputs.artefact_dir, run, options.jobs);
    if (outputs.html) writeHtmlPage(*outputs.html, a, run, artefacts, outputs.artefact_dir);
    return suiteExitCode(run);
  });
}

}  // namespace rh1
