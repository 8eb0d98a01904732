#include "app/sweep/envelope_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

#include "app/core/exit_codes.hpp"
#include "app/core/shared_files.hpp"
#include "app/core/atomic_file.hpp"
#include "app/sweep/envelope.hpp"
#include "app/sweep/envelope_probes.hpp"
#include "app/core/errors.hpp"
#include "app/core/progress_bar.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/suite/command_guard.hpp"
#include "app/suite/shard.hpp"
#include "app/suite/suite_process.hpp"
#include "app/suite/suite_runner.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

using namespace exit_code;  // NOLINT: the codes read as words here

std::string env(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

std::string cell(const json& v, const std::string& unit) {
  if (!v.is_number()) return "-";
  return envelopeNumber(v.get<double>()) + " " + unit;
}

// What is measured, checked and read before anything runs.
struct EnvelopeSetup {
  int iterations = 0;  // probes per quantity
  Scenario base;
  BaseWalk walk;
  std::optional<Shard> shard;
  std::vector<EnvelopeQuantity> quantities;  // this shard's
};

EnvelopeSetup envelopeSetup(const EnvelopeArgs& a) {
  if (!(a.timeout_s > 0)) throw InputError("", "--timeout must be positive");
  if (a.iterations < 0 || a.iterations > 30)
    throw InputError("", "--iterations must be within 1..30");
  if (a.walk_steps < 2 || a.walk_steps > 200)
    throw InputError("", "--walk-steps must be within 2..200");
  EnvelopeSetup s;
  s.iterations = a.iterations > 0 ? a.iterations : (a.quick ? 3 : 5);
  s.base = parseScenarioFile(a.file);
  s.walk = baseWalk(s.base);
  if (!a.shard.empty()) s.shard = parseShard(a.shard);
  s.quantities = selectQuantities(a.only, s.shard.value_or(Shard{}));
  return s;
}

json envelopeDocument(const EnvelopeArgs& a, const EnvelopeSetup& s,
                      const std::vector<Bisection>& bisections, int jobs, double wall_time_s,
                      int probe_errors) {
  json doc;
  doc["base"] = a.file;
  doc["base_name"] = s.base.name;
  doc["iterations"] = s.iterations;
  doc["walk_steps"] = a.walk_steps;
  doc["shard"] = s.shard ? json(s.shard->text()) : json(nullptr);
  doc["base_walk"] = {{"step_time", s.walk.step_time},
                      {"double_support", s.walk.double_support},
                      {"ly", s.walk.ly},
                      {"cruise_lx", s.walk.cruise_lx},
                      {"steps", s.walk.steps},
                      {"push_step", s.walk.push_step},
                      {"push_at", s.walk.push_at},
                      {"push_stance", s.walk.push_stance}};
  doc["jobs"] = jobs;
  doc["wall_time_s"] = wall_time_s;
  doc["probe_errors"] = probe_errors;
  json list = json::array();
  for (size_t i = 0; i < s.quantities.size(); ++i)
    list.push_back(quantityJson(s.quantities[i], bisections[i], s.walk));
  doc["quantities"] = list;
  return doc;
}

// "zmp_margin 0.0031 (limit 0.005) at 1.23 s": what stopped a quantity from growing.
std::string bindingText(const json& q) {
  if (!q["binding"].is_object()) return "(every probe passed)";
  const json& b = q["binding"];
  std::string binding = b.value("criterion", "?");
  if (b["value"].is_number() && b["limit"].is_number())
    binding += " " + envelopeNumber(b["value"].get<double>()) + " (limit " +
               envelopeNumber(b["limit"].get<double>()) + ")";
  if (b["time"].is_number()) binding += " at " + envelopeNumber(b["time"].get<double>()) + " s";
  return binding;
}

void printTable(const json& quantities) {
  std::printf("%-14s %-12s %-12s %s\n", "quantity", "largest pass", "first fail", "binding");
  for (const json& q : quantities) {
    const std::string unit = q["unit"];
    std::printf("%-14s %-12s %-12s %s\n", q["name"].get<std::string>().c_str(),
                cell(q["largest_pass"], unit).c_str(), cell(q["first_fail"], unit).c_str(),
                bindingText(q).c_str());
  }
}

// ", DIR/envelope.png" for the summary line when the plot was made; a missing plot is a
// warning on stderr, as the JSON stands without it.
std::string plotIfAsked(const EnvelopeArgs& a, const std::string& json_path) {
  if (!a.plot) return "";
  const std::string png = (fs::path(a.out_dir) / "envelope.png").string();
  const std::string warning = plotEnvelope(json_path, png);
  if (warning.empty()) return ", " + png;
  std::cerr << "rh1bench: " << png << ": warning: " << warning << std::endl;
  return "";
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

std::string plotEnvelope(const std::string& json_path, const std::string& png_path) {
  const std::string python = env("RH1_PYTHON", "/usr/bin/python3");
  const std::string script =
      env("RH1_PLOT_ENVELOPE_SCRIPT", sharedFile("scripts/plot_envelope.py"));
  if (::access(python.c_str(), X_OK) != 0)
    return "no plot: " + python +
           " not found (install the Debian packages python3-matplotlib python3-numpy)";
  if (::access(script.c_str(), R_OK) != 0) return "no plot: " + script + " not found";
  TempDir work("rh1bench-envelope-plot-");
  const std::string err = (fs::path(work.path()) / "plot.stderr").string();
  const ExitStatus status =
      runChild(python, {python, script, json_path, "--out", png_path}, "", err, 120);
  if (status.exited && status.code == 0) return "";
  const std::string tail = fileTail(err, 3);
  return "no plot: plot_envelope.py " + status.describe(120) +
         (tail.empty() ? "" : ": " + tail.substr(0, tail.find_last_not_of("\n") + 1));
}

int envelopeCommand(const EnvelopeArgs& a) {
  return guardCommand("no envelope written", [&] {
    const auto wall_start = std::chrono::steady_clock::now();
    const EnvelopeSetup setup = envelopeSetup(a);

    // outputs must be writable before anything runs
    std::error_code ec;
    fs::create_directories(a.out_dir, ec);
    if (ec) throw InputError(a.out_dir, "cannot create the output directory: " + ec.message());
    const std::string json_path = (fs::path(a.out_dir) / "envelope.json").string();
    AtomicFile out(json_path);
    TempDir work("rh1bench-envelope-");

    // the bisections, under one progress bar
    std::optional<ProgressBar> bar;
    if (ProgressBar::wanted())
      bar.emplace("envelope", static_cast<int>(setup.quantities.size()) * setup.iterations);
    ProbeRounds rounds{a.file, setup.base, setup.quantities, setup.iterations, {},
                       fs::path(a.out_dir),
                       runnerOptions(a.executable, a.jobs, a.timeout_s, work.path()),
                       bar ? &*bar : nullptr};
    rounds.variant_options.walk_steps = a.walk_steps;
    rounds.runner.progress = false;
    rounds.runner.shared_bar = rounds.bar;
    std::vector<Bisection> bisections;
    for (const auto& q : setup.quantities) bisections.emplace_back(0.0, q.upper, setup.iterations);
    const int errors = runProbeRounds(rounds, bisections);

    // the JSON, the table, the plot and one final line
    const double wall_time_s = secondsSince(wall_start);
    const json doc =
        envelopeDocument(a, setup, bisections, rounds.runner.jobs, wall_time_s, errors);
    out.stream() << doc.dump(2) << '\n';
    out.commit();
    printTable(doc["quantities"]);
    const std::string plot_note = plotIfAsked(a, json_path);
    std::printf("envelope: %zu quantities%s x %d probes: %s%s in %.1f s with -j %d\n",
                setup.quantities.size(), shardLabel(setup.shard).c_str(), setup.iterations,
                json_path.c_str(), plot_note.c_str(), wall_time_s, rounds.runner.jobs);
    std::fflush(stdout);
    return errors ? kInternal : kOk;
  });
}

}  // namespace rh1
