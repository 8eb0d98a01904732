#include "app/cli/suite_outputs.hpp"

#include <filesystem>
#include <iostream>
#include <system_error>

#include "app/core/errors.hpp"
#include "app/suite/failed_run_artefacts.hpp"
#include "app/suite/suite_discovery.hpp"
#include "app/suite_report/html_report.hpp"
#include "app/suite_report/junit.hpp"
#include "app/suite_report/suite_table.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;

// The JUnit testsuite's name: the suite directory's own name, whatever way it was written
// ("scenarios", "scenarios/", ".", "../scenarios").
std::string suiteName(const std::string& dir) {
  const fs::path p = fs::path(dir).lexically_normal();
  std::string name = (p.has_filename() ? p.filename() : p.parent_path().filename()).string();
  if (name.empty() || name == ".") name = fs::absolute(p).lexically_normal().filename().string();
  return name.empty() ? "suite" : name;
}

// A scenario the suite counts as failed: its artefacts are rendered unasked.
bool isProblem(const ScenarioResult& r, const std::vector<Regression>& regressions) {
  return r.outcome != Outcome::kAsExpected || !regressions.empty();
}

}  // namespace

SuiteOutputs::SuiteOutputs(const SuiteArgs& a) {
  if (!a.out_dir.empty()) {
    std::error_code ec;
    fs::create_directories(a.out_dir, ec);
    if (ec) throw InputError(a.out_dir, "cannot create the output directory: " + ec.message());
  }
  if (!a.junit.empty()) junit.emplace(a.junit);
  if (!a.html.empty()) {
    std::error_code ec;
    const fs::path parent = fs::path(a.html).parent_path();
    if (!parent.empty()) fs::create_directories(parent, ec);
    html.emplace(a.html);
  }
  artefact_dir = !a.out_dir.empty() ? a.out_dir
                 : !a.html.empty()  ? defaultArtefactDir(a.html)
                                    : "";
  if (a.update_baseline) baseline.emplace(a.baseline);
}

void writeJunit(AtomicFile& file, const std::string& suite_dir, const SuiteRun& run) {
  std::vector<JunitCase> cases;
  const std::string name = suiteName(suite_dir);
  for (size_t i = 0; i < run.results.size(); ++i) {
    const ScenarioResult& r = run.results[i];
    cases.push_back(junitCase(r, junitClassName(name, r.job.key), run.comparison.regressions[i]));
  }
  file.stream() << junitXml(name, cases);
  file.commit();
}

void writeRefreshedBaseline(AtomicFile& file, const std::string& path, Baseline& baseline,
                            const SuiteRun& run,
                            const std::optional<std::set<std::string>>& whole_suite) {
  refreshBaseline(baseline, run.results, whole_suite);
  file.stream() << baselineText(baseline);
  file.commit();
  std::cout << "baseline " << path << " updated (" << baseline.scenarios.size()
            << " scenarios)\n";
}

std::vector<Artefacts> writeFailureArtefacts(const SuiteArgs& a, const std::string& dir,
                                             const SuiteRun& run, int jobs) {
  if (dir.empty()) return std::vector<Artefacts>(run.results.size());
  std::vector<bool> failed;
  for (size_t i = 0; i < run.results.size(); ++i)
    failed.push_back(isProblem(run.results[i], run.comparison.regressions[i]));
  ArtefactMessages messages;
  messages.line_start = "artefacts ";
  // warnings (no ffmpeg, no matplotlib) go to stderr; every result already written stays
  messages.warn = [](const std::string& name, const std::string& warning) {
    std::cerr << "rh1bench: warning: " << name << ": " << warning << std::endl;
  };
  return failedRunArtefacts(run.results, failed,
                            artefactOptions(dir, a.executable, jobs, a.timeout_s, ""), messages);
}

void writeHtmlPage(AtomicFile& file, const SuiteArgs& a, const SuiteRun& run,
                   const std::vector<Artefacts>& artefacts, const std::string& artefact_dir) {
  HtmlPage page;
  page.title = "rh1bench suite " + a.dir + run.shard_label;
  page.summary = run.summary_line;
  while (!page.summary.empty() && page.summary.back() == '\n') page.summary.pop_back();
  page.notes = run.comparison.notes;
  page.artefact_prefix = artefact_dir.empty() ? "" : relativeUrlPrefix(a.html, artefact_dir);
  for (size_t i = 0; i < run.results.size(); ++i) {
    const ScenarioResult& r = run.results[i];
    HtmlScenario h = htmlScenario(r, run.comparison.regressions[i], artefacts[i]);
    h.compared = run.compared_with != nullptr;
    if (h.compared && run.compared_with->scenarios.contains(r.job.name))
      h.baseline = run.compared_with->scenarios.at(r.job.name);
    page.scenarios.push_back(std::move(h));
  }
  file.stream() << htmlReport(page);
  file.commit();
  std::cout << "html " << a.html << '\n' << std::flush;
}

}  // namespace rh1
