#include "app/suite_command.hpp"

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

#include "app/atomic_file.hpp"
#include "app/baseline.hpp"
#include "app/errors.hpp"
#include "app/junit.hpp"
#include "app/shard.hpp"
#include "app/suite_discovery.hpp"
#include "app/suite_runner.hpp"
#include "app/suite_table.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;

constexpr int kOk = 0, kFailed = 1, kBadInput = 2, kInternal = 3;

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
    std::optional<AtomicFile> junit_file, baseline_file;
    if (!a.junit.empty()) junit_file.emplace(a.junit);
    if (a.update_baseline) baseline_file.emplace(a.baseline);

    // one child per scenario
    TempDir work("rh1bench-suite-");
    std::vector<ScenarioJob> jobs;
    for (const auto& e : entries) {
      ScenarioJob job{e.key, e.file, e.name, "", "", "", e.duration_s};
      const fs::path dir = a.out_dir.empty() ? fs::path(work.path()) : fs::path(a.out_dir);
      job.report_path = (dir / (e.name + ".json")).string();
      if (!a.out_dir.empty()) job.telemetry_path = (dir / (e.name + ".csv")).string();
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
