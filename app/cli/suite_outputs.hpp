// The files `rh1bench suite` writes besides stdout: JUnit, the rewritten baseline, the
// failures' videos and plots, the HTML page. They are opened before the run, so that an
// unwritable path fails before minutes of simulation, and written once the results are in.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "app/cli/suite_command.hpp"
#include "app/core/atomic_file.hpp"
#include "app/suite/failure_artefacts.hpp"
#include "app/suite_report/suite_baseline.hpp"
#include "app/suite/suite_runner.hpp"

namespace rh1 {

struct SuiteOutputs {
  // Creates --out and the page's folder, and opens every file asked for; throws InputError.
  explicit SuiteOutputs(const SuiteArgs& args);

  std::optional<AtomicFile> junit, baseline, html;
  std::string artefact_dir;  // the failures' videos and plots: --out, else beside the page
};

// What the writers need to know of a finished run.
struct SuiteRun {
  std::vector<ScenarioResult> results;
  BaselineComparison comparison;         // regressions[i] empty for all i when not compared
  const Baseline* compared_with = nullptr;  // the baseline of the comparison, if any
  std::string shard_label;               // shardLabel()
  std::string summary_line;              // the final line on stdout, '\n' included
};

// One testcase per result, in a testsuite named after the suite's directory.
void writeJunit(AtomicFile& file, const std::string& suite_dir, const SuiteRun& run);

// Refreshes `baseline` from the run (refreshBaseline) and writes it.
void writeRefreshedBaseline(AtomicFile& file, const std::string& path, Baseline& baseline,
                            const SuiteRun& run,
                            const std::optional<std::set<std::string>>& whole_suite);

// The video and plots of every scenario that failed or regressed and was simulated; the
// existing NAME.mp4 of a --videos run is kept. None when `dir` is empty.
std::vector<Artefacts> writeFailureArtefacts(const SuiteArgs& args, const std::string& dir,
                                             const SuiteRun& run, int jobs);

void writeHtmlPage(AtomicFile& file, const SuiteArgs& args, const SuiteRun& run,
                   const std::vector<Artefacts>& artefacts, const std::string& artefact_dir);

}  // namespace rh1
