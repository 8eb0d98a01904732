#include "app/sweep/sweep_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <set>

#include "app/core/atomic_file.hpp"
#include "app/core/errors.hpp"
#include "app/core/exit_codes.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/suite/command_guard.hpp"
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

// The --param options; a path given twice would make one of them silently win.
std::vector<SweepParam> sweepParams(const std::vector<std::string>& options) {
  std::vector<SweepParam> params;
  std::set<std::string> paths;
  for (const auto& option : options) {
    params.push_back(parseSweepParam(option));
    if (!paths.insert(params.back().path).second)
      throw InputError("", "--param " + params.back().path + " is given twice");
  }
  return params;
}

// The grid, and the part of it this run takes.
struct SweepGrid {
  std::vector<SweepParam> params;
  size_t total = 0;  // points of the whole grid
  std::optional<Shard> shard;
  std::vector<size_t> positions;  // the shard's grid points, ascending
};

SweepGrid sweepGrid(const SweepArgs& a) {
  SweepGrid grid;
  grid.params = sweepParams(a.params);
  grid.total = gridSize(grid.params);
  if (!a.shard.empty()) grid.shard = parseShard(a.shard);
  grid.positions = shardPositions(grid.total, grid.shard.value_or(Shard{}));
  return grid;
}

struct Variants {
  std::vector<ScenarioJob> jobs;
  std::vector<std::vector<std::string>> values;  // [i]: job i's parameter values
};

// Every variant written into `dir` and validated before the first one runs, so that a bad
// grid point fails in seconds, not after hours of the others.
Variants writeVariants(const SweepArgs& a, const Scenario& base, const SweepGrid& grid,
                       const fs::path& dir) {
  const size_t last = grid.total ? grid.total - 1 : 0;
  const int digits = std::max(4, static_cast<int>(std::to_string(last).size()));
  Variants variants;
  for (size_t index : grid.positions) {
    char suffix[32];
    std::snprintf(suffix, sizeof(suffix), "_v%0*zu", digits, index);
    const std::string name = base.name + suffix;
    variants.values.push_back(gridPoint(grid.params, index));
    const std::string xml = variantXml(a.file, grid.params, variants.values.back(), name);
    double duration_s = 0;
    try {
      // messages name the user's file (the variant's lines follow it, reformatted)
      duration_s = parseScenarioText(xml, a.file).duration;
    } catch (const InputError& e) {
      throw InputError("", "variant " + name + " (" + describe(grid.params, variants.values.back()) +
                               ") is invalid: " + e.what());
    }
    ScenarioJob job{name,      (dir / (name + ".xml")).string(),
                    name,      (dir / (name + ".json")).string(),
                    "",        "",
                    duration_s};
    writeFileAtomically(job.file, xml);
    variants.jobs.push_back(job);
  }
  return variants;
}

struct SweepTally {
  int code = kOk;  // bad input or internal error when a variant's child had one
  int passed = 0, failed = 0, errors = 0;
};

// One CSV row per variant, in grid order; each error is also said on stdout.
SweepTally writeCsv(AtomicFile& csv, const std::vector<SweepParam>& params,
                    const Variants& variants, const std::vector<ScenarioResult>& results) {
  SweepTally tally;
  csv.stream() << sweepCsvHeader(params);
  for (size_t i = 0; i < results.size(); ++i) {
    const ScenarioResult& r = results[i];
    csv.stream() << sweepCsvRow(r.job.name, variants.values[i], r);
    if (r.outcome == Outcome::kError || r.outcome == Outcome::kBadInput) {
      ++tally.errors;
      tally.code = std::max(tally.code, r.outcome == Outcome::kBadInput ? kBadInput : kInternal);
      std::cout << "error " << r.job.name << " (" << describe(params, variants.values[i])
                << "): " << r.error << '\n';
    } else if (r.report.value("passed", false)) {
      ++tally.passed;
    } else {
      ++tally.failed;
    }
  }
  csv.commit();
  return tally;
}

void printSummary(const SweepArgs& a, const SweepGrid& grid, size_t variants,
                  const SweepTally& tally, double wall_time_s, int jobs) {
  char line[256];
  std::snprintf(line, sizeof(line),
                "sweep: %zu of %zu variants%s: %d passed, %d failed, %d errors -> %s in %.1f s "
                "with -j %d\n",
                variants, grid.total, shardLabel(grid.shard).c_str(), tally.passed,
                tally.failed, tally.errors, a.csv.c_str(), wall_time_s, jobs);
  std::cout << line << std::flush;
}

}  // namespace

int sweepCommand(const SweepArgs& a) {
  return guardCommand("no CSV written", [&] {
    const auto wall_start = std::chrono::steady_clock::now();
    if (!(a.timeout_s > 0)) throw InputError("", "--timeout must be positive");
    const Scenario base = parseScenarioFile(a.file);
    const SweepGrid grid = sweepGrid(a);

    // outputs must be writable before anything runs
    if (!a.out_dir.empty()) {
      std::error_code ec;
      fs::create_directories(a.out_dir, ec);
      if (ec) throw InputError(a.out_dir, "cannot create the output directory: " + ec.message());
    }
    AtomicFile csv(a.csv);
    TempDir work("rh1bench-sweep-");
    const fs::path dir = a.out_dir.empty() ? fs::path(work.path()) : fs::path(a.out_dir);
    const Variants variants = writeVariants(a, base, grid, dir);

    RunnerOptions options = runnerOptions(a.executable, a.jobs, a.timeout_s, work.path());
    options.progress_label = "sweep";
    const std::vector<ScenarioResult> results = runScenarioJobs(variants.jobs, options);

    const SweepTally tally = writeCsv(csv, grid.params, variants, results);
    const double wall_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    printSummary(a, grid, results.size(), tally, wall_time_s, options.jobs);
    return tally.code;
  });
}

}  // namespace rh1
