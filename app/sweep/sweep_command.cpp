#include "app/sweep/sweep_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>

#include "app/core/exit_codes.hpp"
#include "app/core/atomic_file.hpp"
#include "app/core/errors.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/suite/shard.hpp"
#include "app/suite/suite_runner.hpp"
#include "app/sweep/sweep.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;

using namespace exit_code;  // NOLINT: the codes read as words here

std::string describe(const std::vector<SweepParam>& params, const std::vector<std::string>& v) {
  std::string text;
  for (size_t i = 0; i < params.size(); ++i) text += (i ? ", " : "") + params[i].path + "=" + v[i];
  return text;
}

}  // namespace

int sweepCommand(const SweepArgs& a) {
  try {
    const auto wall_start = std::chrono::steady_clock::now();
    if (!(a.timeout_s > 0)) throw InputError("", "--timeout must be positive");
    const Scenario base = parseScenarioFile(a.file);

    // the grid, and this shard's part of it
    std::vector<SweepParam> params;
    std::set<std::string> paths;
    for (const auto& option : a.params) {
      params.push_back(parseSweepParam(option));
      if (!paths.insert(params.back().path).second)
        throw InputError("", "--param " + params.back().path + " is given twice");
    }
    const size_t total = gridSize(params);
    std::optional<Shard> shard;
    if (!a.shard.empty()) shard = parseShard(a.shard);
    const std::vector<size_t> positions = shardPositions(total, shard.value_or(Shard{}));

    // outputs must be writable before anything runs
    if (!a.out_dir.empty()) {
      std::error_code ec;
      fs::create_directories(a.out_dir, ec);
      if (ec) throw InputError(a.out_dir, "cannot create the output directory: " + ec.message());
    }
    AtomicFile csv(a.csv);
    TempDir work("rh1bench-sweep-");
    const fs::path dir = a.out_dir.empty() ? fs::path(work.path()) : fs::path(a.out_dir);

    // every variant written and validated before the first one runs
    const int digits = std::max(4, static_cast<int>(std::to_string(total ? total - 1 : 0).size()));
    std::vector<ScenarioJob> jobs;
    std::vector<std::vector<std::string>> values;
    for (size_t index : positions) {
      char suffix[32];
      std::snprintf(suffix, sizeof(suffix), "_v%0*zu", digits, index);
      const std::string name = base.name + suffix;
      values.push_back(gridPoint(params, index));
      const std::string xml = variantXml(a.file, params, values.back(), name);
      double duration_s = 0;
      try {
        // messages name the user's file (the variant's lines follow it, reformatted)
        duration_s = parseScenarioText(xml, a.file).duration;
      } catch (const InputError& e) {
        throw InputError("", "variant " + name + " (" + describe(params, values.back()) +
                                 ") is invalid: " + e.what());
      }
      ScenarioJob job{name,      (dir / (name + ".xml")).string(),
                      name,      (dir / (name + ".json")).string(),
                      "",        "",
                      duration_s};
      writeFileAtomically(job.file, xml);
      jobs.push_back(job);
    }

    RunnerOptions options = runnerOptions(a.executable, a.jobs, a.timeout_s, work.path());
    options.progress_label = "sweep";
    const std::vector<ScenarioResult> results = runScenarioJobs(jobs, options);

    // one row per variant, in grid order
    csv.stream() << sweepCsvHeader(params);
    int code = kOk, passed = 0, failed = 0, errors = 0;
    for (size_t i = 0; i < results.size(); ++i) {
      const ScenarioResult& r = results[i];
      csv.stream() << sweepCsvRow(r.job.name, values[i], r);
      if (r.outcome == Outcome::kError || r.outcome == Outcome::kBadInput) {
        ++errors;
        code = std::max(code, r.outcome == Outcome::kBadInput ? kBadInput : kInternal);
        std::cout << "error " << r.job.name << " (" << describe(params, values[i])
                  << "): " << r.error << '\n';
      } else if (r.report.value("passed", false)) {
        ++passed;
      } else {
        ++failed;
      }
    }
    csv.commit();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    char line[256];
    std::snprintf(line, sizeof(line),
                  "sweep: %zu of %zu variants%s: %d passed, %d failed, %d errors -> %s in %.1f s "
                  "with -j %d\n",
                  results.size(), total, shard ? (" (shard " + shard->text() + ")").c_str() : "",
                  passed, failed, errors, a.csv.c_str(), wall, options.jobs);
    std::cout << line << std::flush;
    return code;
  } catch (const InputError& e) {
    std::cerr << "rh1bench: " << e.what() << std::endl;
    return kBadInput;
  } catch (const Interrupted& i) {
    std::cerr << "rh1bench: interrupted (signal " << i.signal << "); no CSV written" << std::endl;
    return 128 + i.signal;
  } catch (const std::exception& e) {
    std::cerr << "rh1bench: internal error: " << e.what() << std::endl;
    return kInternal;
  }
}

}  // namespace rh1
