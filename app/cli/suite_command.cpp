#include "app/cli/suite_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>
#include <sstream>
#include <vector>

#include "app/core/exit_codes.hpp"
#include "app/core/atomic_file.hpp"
#include "app/suite/baseline.hpp"
#include "app/core/errors.hpp"
#include "app/suite/failure_artefacts.hpp"
#include "app/suite_report/html_report.hpp"
#include "app/suite_report/junit.hpp"
#include "app/suite/shard.hpp"
#include "app/suite/suite_discovery.hpp"
#include "app/suite/suite_runner.hpp"
#include "app/suite_report/suite_table.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;

using namespace exit_code;  // NOLINT: the codes read as words here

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

std::string suiteName(const std::string& dir) {
  const fs::path p = fs::path(dir).lexically_normal();
  std::string name = (p.has_filename() ? p.filename() : p.parent_path().filename()).string();
  if (name.empty() || name == ".") name = fs::absolute(p).lexically_normal().filename().string();
  return name.empty() ? "suite" : name;
}

void checkArgs(const SuiteArgs& a) {
  if (a.video && a.out_dir.empty()) throw InputError("", "--video needs --out DIR");
  if (a.update_baseline && a.baseline.empty())
    throw InputError("", "--update-baseline needs --baseline FILE (the file to rewrite)");
  if (!(a.timeout_s > 0)) throw InputError("", "--timeout must be positive");
  if (a.jobs < 0) throw InputError("", "-j must be at least 1");
}

// A scenario the suite counts as failed: its artefacts are rendered unasked.
bool isProblem(const ScenarioResult& r, const std::vector<Regression>& regressions) {
  return r.outcome != Outcome::kAsExpected || !regressions.empty();
}

// Video and plots of every failed or regressed scenario that was simulated; the existing
// NAME.mp4 of a --videos run is kept. Warnings (no ffmpeg, no matplotlib) go to stderr.
std::vector<Artefacts> failureArtefacts(const SuiteArgs& a, const std::string& dir,
                                        const std::vector<ScenarioResult>& results,
                                        const std::vector<std::vector<Regression>>& regressions,
                                        int jobs, const std::string& work_dir) {
  std::vector<Artefacts> artefacts(results.size());
  std::vector<ArtefactJob> wanted;
  std::vector<size_t> index;
  for (size_t i = 0; i < results.size(); ++i) {
    const ScenarioResult& r = results[i];
    std::error_code ec;
    const bool have_video = !r.job.video_path.empty() && fs::exists(r.job.video_path, ec);
    if (have_video) artefacts[i].video = fs::path(r.job.video_path).filename().string();
    if (!isProblem(r, regressions[i]) || !r.report.is_object() || !wasSimulated(r.report)) continue;
    wanted.push_back(
        {r.job.name, r.job.file, r.job.report_path, r.job.telemetry_path, !have_video});
    index.push_back(i);
  }
  if (wanted.empty()) return artefacts;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, "cannot create the artefact directory: " + ec.message());
  const std::vector<Artefacts> made = renderFailureArtefacts(
      wanted, artefactOptions(dir, a.executable, jobs, a.timeout_s, work_dir));
  for (size_t k = 0; k < made.size(); ++k) {
    Artefacts& to = artefacts[index[k]];
    if (!made[k].video.empty()) to.video = made[k].video;
    to.plots = made[k].plots;
    to.warnings = made[k].warnings;
    std::cout << "artefacts " << wanted[k].name << ": "
              << (to.video.empty() ? "no video" : (fs::path(dir) / to.video).string()) << ", "
              << to.plots.size() << " plots in " << dir << '\n';
    for (const auto& w : to.warnings)
      std::cerr << "rh1bench: warning: " << wanted[k].name << ": " << w << std::endl;
  }
  std::cout << std::flush;
  return artefacts;
}

}  // namespace

int suiteCommand(const SuiteArgs& a) {
  try {
    checkArgs(a);
    const auto wall_start = std::chrono::steady_clock::now();

    // the scenarios of this shard
    const std::vector<SuiteEntry> all = discoverScenarios(a.dir);
    if (all.empty())
      throw InputError(a.dir, "no scenario files (*.xml with a <scenario> root) under it");
    std::optional<Shard> shard;
    if (!a.shard.empty()) shard = parseShard(a.shard);
    std::vector<SuiteEntry> entries;
    for (size_t i : shardPositions(all.size(), shard.value_or(Shard{}))) entries.push_back(all[i]);

    // the baseline to compare with (or to rewrite)
    Baseline baseline;
    const bool compare = !a.baseline.empty() && !a.update_baseline;
    if (compare || (a.update_baseline && fs::exists(a.baseline)))
      baseline = loadBaseline(a.baseline);

    // outputs: every path must be writable before minutes of simulation
    if (!a.out_dir.empty()) {
      std::error_code ec;
      fs::create_directories(a.out_dir, ec);
      if (ec) throw InputError(a.out_dir, "cannot create the output directory: " + ec.message());
    }
    std::optional<AtomicFile> junit_file, baseline_file, html_file;
    if (!a.junit.empty()) junit_file.emplace(a.junit);
    if (!a.html.empty()) {
      std::error_code ec;
      const fs::path parent = fs::path(a.html).parent_path();
      if (!parent.empty()) fs::create_directories(parent, ec);
      html_file.emplace(a.html);
    }
    // where the failures' videos and plots go: --out, else a folder beside the page
    const std::string artefact_dir = !a.out_dir.empty() ? a.out_dir
                                     : !a.html.empty()  ? defaultArtefactDir(a.html)
                                                        : "";
    if (a.update_baseline) baseline_file.emplace(a.baseline);

    // one child per scenario
    TempDir work("rh1bench-suite-");
    std::vector<ScenarioJob> jobs;
    for (const auto& e : entries) {
      ScenarioJob job{e.key, e.file, e.name, "", "", "", e.duration_s};
      const fs::path dir = a.out_dir.empty() ? fs::path(work.path()) : fs::path(a.out_dir);
      job.report_path = (dir / (e.name + ".json")).string();
      // telemetry is kept with --out; for a page without --out it is only needed (in
      // scratch) to plot what fails
      if (!a.out_dir.empty() || !a.html.empty())
        job.telemetry_path = (dir / (e.name + ".csv")).string();
      if (a.video) job.video_path = (dir / (e.name + ".mp4")).string();
      jobs.push_back(job);
    }
    const RunnerOptions options = runnerOptions(a.executable, a.jobs, a.timeout_s, work.path());
    const std::vector<ScenarioResult> results = runScenarioJobs(jobs, options);

    // regressions against the baseline; scenarios it does not know are only reported
    std::vector<std::vector<Regression>> regressions(results.size());
    std::vector<std::string> notes;
    if (compare) {
      for (size_t i = 0; i < results.size(); ++i) {
        const ScenarioResult& r = results[i];
        if (!r.report.is_object()) continue;
        if (!baseline.scenarios.contains(r.job.name)) {
          notes.push_back(r.job.name + " (" + r.job.key + ") is not in the baseline " + a.baseline +
                          " (add it with --update-baseline)");
          continue;
        }
        regressions[i] = compareToBaseline(r.job.name, baseline.scenarios[r.job.name], r.report,
                                           baseline.tolerances);
      }
      if (!shard) {
        std::set<std::string> names;
        for (const auto& e : all) names.insert(e.name);
        for (const auto& [name, entry] : baseline.scenarios.items())
          if (!names.count(name))
            notes.push_back(name + " is in the baseline but not in the suite");
      }
    }

    // the table, then what went wrong, then one final line
    std::ostringstream out;
    out << resultsTable(results, regressions);
    int code = kOk, ok = 0, not_expected = 0, errors = 0, regressed = 0;
    for (size_t i = 0; i < results.size(); ++i) {
      const ScenarioResult& r = results[i];
      code = std::max(code, outcomeCode(r.outcome));
      if (!regressions[i].empty()) code = std::max(code, kFailed);
      ok += r.outcome == Outcome::kAsExpected && regressions[i].empty();
      not_expected += r.outcome == Outcome::kNotAsExpected;
      errors += r.outcome == Outcome::kError || r.outcome == Outcome::kBadInput;
      regressed += !regressions[i].empty();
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
    for (const auto& n : notes) out << "note: " << n << '\n';
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    char line[256];
    std::snprintf(line, sizeof(line),
                  "suite%s: %zu scenarios: %d ok, %zu failed (%d not as expected, %d errors, "
                  "%d regressions) in %.1f s with -j %d\n",
                  shard ? (" (shard " + shard->text() + ")").c_str() : "", results.size(), ok,
                  results.size() - static_cast<size_t>(ok), not_expected, errors, regressed, wall,
                  options.jobs);
    out << line;
    std::cout << out.str() << std::flush;

    // files
    if (junit_file) {
      std::vector<JunitCase> cases;
      const std::string name = suiteName(a.dir);
      for (size_t i = 0; i < results.size(); ++i)
        cases.push_back(
            junitCase(results[i], junitClassName(name, results[i].job.key), regressions[i]));
      junit_file->stream() << junitXml(name, cases);
      junit_file->commit();
    }
    if (baseline_file) {
      // a full run states the suite; a shard only refreshes its own scenarios
      if (!shard) {
        std::set<std::string> names;
        for (const auto& e : all) names.insert(e.name);
        for (auto it = baseline.scenarios.begin(); it != baseline.scenarios.end();)
          it = names.count(it.key()) ? std::next(it) : baseline.scenarios.erase(it);
      }
      for (const auto& r : results)  // a scenario without a report keeps its old entry
        if (r.report.is_object())
          baseline.scenarios[r.job.name] = baselineEntry(r.report, r.job.key);
      baseline_file->stream() << baselineText(baseline);
      baseline_file->commit();
      std::cout << "baseline " << a.baseline << " updated (" << baseline.scenarios.size()
                << " scenarios)\n";
    }

    // last, as they take the longest: the artefacts of what failed, and the page
    std::vector<Artefacts> artefacts(results.size());
    if (!artefact_dir.empty())
      artefacts =
          failureArtefacts(a, artefact_dir, results, regressions, options.jobs, work.path());
    if (html_file) {
      HtmlPage page;
      page.title = "rh1bench suite " + a.dir + (shard ? " (shard " + shard->text() + ")" : "");
      page.summary = line;
      while (!page.summary.empty() && page.summary.back() == '\n') page.summary.pop_back();
      page.notes = notes;
      page.artefact_prefix = artefact_dir.empty() ? "" : relativeUrlPrefix(a.html, artefact_dir);
      for (size_t i = 0; i < results.size(); ++i) {
        const ScenarioResult& r = results[i];
        HtmlScenario h = htmlScenario(r, regressions[i], artefacts[i]);
        h.compared = compare;
        if (compare && baseline.scenarios.contains(r.job.name))
          h.baseline = baseline.scenarios[r.job.name];
        page.scenarios.push_back(std::move(h));
      }
      html_file->stream() << htmlReport(page);
      html_file->commit();
      std::cout << "html " << a.html << '\n' << std::flush;
    }
    return code;
  } catch (const InputError& e) {
    std::cerr << "rh1bench: " << e.what() << std::endl;
    return kBadInput;
  } catch (const Interrupted& i) {
    std::cerr << "rh1bench: interrupted (signal " << i.signal << "); no results written"
              << std::endl;
    return 128 + i.signal;
  } catch (const std::exception& e) {
    std::cerr << "rh1bench: internal error: " << e.what() << std::endl;
    return kInternal;
  }
}

}  // namespace rh1
