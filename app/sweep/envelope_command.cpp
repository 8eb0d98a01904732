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
#include "app/core/errors.hpp"
#include "app/core/progress_bar.hpp"
#include "app/scenario/scenario_parser.hpp"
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

// The probe a finished child gives.
Probe probeOf(double value, const ScenarioResult& r) {
  Probe p;
  p.value = value;
  p.variant = r.job.name;
  // a value the world cannot be built with (the child's bad input) is invalid, as one the
  // format refuses; anything else without a report is the bench's own error
  if (r.outcome == Outcome::kBadInput) {
    const std::string detail = r.error.empty() ? "bad input" : r.error;
    p.outcome = "invalid";
    p.error = detail;
    p.failures = json::array({{{"criterion", "invalid"},
                               {"value", value},
                               {"limit", nullptr},
                               {"time", nullptr},
                               {"detail", detail}}});
    return p;
  }
  if (r.outcome == Outcome::kError || !r.report.is_object()) {
    p.outcome = "error";
    p.error = r.error.empty() ? "no report" : r.error;
    return p;
  }
  p.passed = r.report.value("passed", false);
  p.outcome = p.passed ? "passed" : "failed";
  if (r.report.contains("failures") && r.report["failures"].is_array())
    p.failures = r.report["failures"];
  if (r.report.contains("metrics") && r.report["metrics"].is_object()) {
    const json& m = r.report["metrics"];
    for (const char* key : {"fell", "fall_time", "min_zmp_margin", "max_torque_ratio",
                            "worst_torque_joint", "mean_speed_kmh", "final_error", "sim_time"})
      if (m.contains(key)) p.metrics[key] = m[key];
  }
  return p;
}

std::string cell(const json& v, const std::string& unit) {
  if (!v.is_number()) return "-";
  return envelopeNumber(v.get<double>()) + " " + unit;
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
  try {
    const auto wall_start = std::chrono::steady_clock::now();
    if (!(a.timeout_s > 0)) throw InputError("", "--timeout must be positive");
    if (a.iterations < 0 || a.iterations > 30)
      throw InputError("", "--iterations must be within 1..30");
    if (a.walk_steps < 2 || a.walk_steps > 200)
      throw InputError("", "--walk-steps must be within 2..200");
    const int iterations = a.iterations > 0 ? a.iterations : (a.quick ? 3 : 5);
    const Scenario base = parseScenarioFile(a.file);
    const BaseWalk walk = baseWalk(base);
    std::optional<Shard> shard;
    if (!a.shard.empty()) shard = parseShard(a.shard);
    const std::vector<EnvelopeQuantity> quantities =
        selectQuantities(a.only, shard.value_or(Shard{}));

    // outputs must be writable before anything runs
    std::error_code ec;
    fs::create_directories(a.out_dir, ec);
    if (ec) throw InputError(a.out_dir, "cannot create the output directory: " + ec.message());
    const fs::path dir(a.out_dir);
    const std::string json_path = (dir / "envelope.json").string();
    AtomicFile out(json_path);
    TempDir work("rh1bench-envelope-");

    VariantOptions variant_options;
    variant_options.walk_steps = a.walk_steps;
    std::vector<Bisection> bisections;
    for (const auto& q : quantities) bisections.emplace_back(0.0, q.upper, iterations);

    RunnerOptions options = runnerOptions(a.executable, a.jobs, a.timeout_s, work.path());
    options.progress = false;
    std::optional<ProgressBar> bar;
    if (ProgressBar::wanted())
      bar.emplace("envelope", static_cast<int>(quantities.size()) * iterations);
    options.shared_bar = bar ? &*bar : nullptr;

    // one round: the next probe of every quantity, in parallel
    int errors = 0;
    for (int round = 0; round < iterations; ++round) {
      std::vector<ScenarioJob> jobs;
      std::vector<size_t> which;
      std::vector<double> values;
      for (size_t i = 0; i < quantities.size(); ++i) {
        const EnvelopeQuantity& q = quantities[i];
        // the value as the variant writes it, so that the JSON says what was run
        const double value = std::stod(envelopeNumber(bisections[i].next()));
        const std::string name = base.name + "_" + q.name + "_p" + std::to_string(round + 1);
        const std::string xml = envelopeVariantXml(a.file, base, q, value, name, variant_options);
        const fs::path file = dir / (name + ".xml");
        writeFileAtomically(file.string(), xml);
        double duration_s = 0;
        try {
          // the variant as the child will read it
          // (a terrain that does not build is the child's bad input: see probeOf)
          duration_s = parseScenarioText(xml, file.string()).duration;
        } catch (const InputError& e) {
          // a value the format does not take (e.g. out of an attribute's range) fails it
          Probe p;
          p.value = value;
          p.variant = name;
          p.outcome = "invalid";
          p.error = e.what();
          p.failures = json::array({{{"criterion", "invalid"},
                                     {"value", value},
                                     {"limit", nullptr},
                                     {"time", nullptr},
                                     {"detail", e.what()}}});
          bisections[i].record(p);
          if (bar) bar->advance(name);
          continue;
        }
        jobs.push_back(
            {name, file.string(), name, (dir / (name + ".json")).string(), "", "", duration_s});
        which.push_back(i);
        values.push_back(value);
      }
      const std::vector<ScenarioResult> results = runScenarioJobs(jobs, options);
      for (size_t k = 0; k < results.size(); ++k) {
        const Probe p = probeOf(values[k], results[k]);
        if (p.outcome == "error") {
          ++errors;
          std::cerr << "rh1bench: " << results[k].job.file << ": probe error: " << p.error
                    << std::endl;
        }
        bisections[which[k]].record(p);
      }
    }
    if (bar) bar->finish();

    // the JSON
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    json doc;
    doc["base"] = a.file;
    doc["base_name"] = base.name;
    doc["iterations"] = iterations;
    doc["walk_steps"] = a.walk_steps;
    doc["shard"] = shard ? json(shard->text()) : json(nullptr);
    doc["base_walk"] = {{"step_time", walk.step_time},
                        {"double_support", walk.double_support},
                        {"ly", walk.ly},
                        {"cruise_lx", walk.cruise_lx},
                        {"steps", walk.steps},
                        {"push_step", walk.push_step},
                        {"push_at", walk.push_at},
                        {"push_stance", walk.push_stance}};
    doc["jobs"] = options.jobs;
    doc["wall_time_s"] = wall;
    doc["probe_errors"] = errors;
    json list = json::array();
    for (size_t i = 0; i < quantities.size(); ++i)
      list.push_back(quantityJson(quantities[i], bisections[i], walk));
    doc["quantities"] = list;
    out.stream() << doc.dump(2) << '\n';
    out.commit();

    // the table
    std::printf("%-14s %-12s %-12s %s\n", "quantity", "largest pass", "first fail", "binding");
    for (const json& q : list) {
      const std::string unit = q["unit"];
      std::string binding = "-";
      if (q["binding"].is_object()) {
        const json& b = q["binding"];
        binding = b.value("criterion", "?");
        if (b["value"].is_number() && b["limit"].is_number())
          binding += " " + envelopeNumber(b["value"].get<double>()) + " (limit " +
                     envelopeNumber(b["limit"].get<double>()) + ")";
        if (b["time"].is_number())
          binding += " at " + envelopeNumber(b["time"].get<double>()) + " s";
      } else {
        binding = "(every probe passed)";
      }
      std::printf("%-14s %-12s %-12s %s\n", q["name"].get<std::string>().c_str(),
                  cell(q["largest_pass"], unit).c_str(), cell(q["first_fail"], unit).c_str(),
                  binding.c_str());
    }
    const std::string png = (dir / "envelope.png").string();
    std::string plot_note = "";
    if (a.plot) {
      const std::string warning = plotEnvelope(json_path, png);
      if (!warning.empty())
        std::cerr << "rh1bench: " << png << ": warning: " << warning << std::endl;
      else
        plot_note = ", " + png;
    }
    std::printf("envelope: %zu quantities%s x %d probes: %s%s in %.1f s with -j %d\n",
                quantities.size(), shard ? (" (shard " + shard->text() + ")").c_str() : "",
                iterations, json_path.c_str(), plot_note.c_str(), wall, options.jobs);
    std::fflush(stdout);
    return errors ? kInternal : kOk;
  } catch (const InputError& e) {
    std::cerr << "rh1bench: " << e.what() << std::endl;
    return kBadInput;
  } catch (const Interrupted& i) {
    std::cerr << "rh1bench: interrupted (signal " << i.signal << "); no envelope written"
              << std::endl;
    return 128 + i.signal;
  } catch (const std::exception& e) {
    std::cerr << "rh1bench: internal error: " << e.what() << std::endl;
    return kInternal;
  }
}

}  // namespace rh1
