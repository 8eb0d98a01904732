#include "app/sweep/envelope_probes.hpp"

#include <iostream>

#include "app/core/atomic_file.hpp"
#include "app/core/errors.hpp"
#include "app/core/progress_bar.hpp"
#include "app/scenario/scenario_parser.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// A value the bench cannot run: it fails the probe, with the reason as the failed criterion.
Probe invalidProbe(double value, const std::string& variant, const std::string& detail) {
  Probe p;
  p.value = value;
  p.variant = variant;
  p.outcome = "invalid";
  p.error = detail;
  p.failures = json::array({{{"criterion", "invalid"},
                             {"value", value},
                             {"limit", nullptr},
                             {"time", nullptr},
                             {"detail", detail}}});
  return p;
}

// The probe a finished child gives.
Probe probeOf(double value, const ScenarioResult& r) {
  Probe p;
  p.value = value;
  p.variant = r.job.name;
  // a value the world cannot be built with (the child's bad input) is invalid, as one the
  // format refuses; anything else without a report is the bench's own error
  if (r.outcome == Outcome::kBadInput)
    return invalidProbe(value, r.job.name, r.error.empty() ? "bad input" : r.error);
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

// One round's children: job k probes quantity `quantity[k]` at `values[k]`.
struct RoundJobs {
  std::vector<ScenarioJob> jobs;
  std::vector<size_t> quantity;
  std::vector<double> values;
};

// The next probe of every quantity, written as a variant. A value the format does not take
// (e.g. out of an attribute's range) fails its probe here, without a child.
RoundJobs writeRound(int round, const ProbeRounds& probing, std::vector<Bisection>& bisections) {
  RoundJobs round_jobs;
  for (size_t i = 0; i < probing.quantities.size(); ++i) {
    const EnvelopeQuantity& q = probing.quantities[i];
    // the value as the variant writes it, so that the JSON says what was run
    const double value = std::stod(envelopeNumber(bisections[i].next()));
    const std::string name = probing.base.name + "_" + q.name + "_p" + std::to_string(round + 1);
    const std::string xml =
        envelopeVariantXml(probing.base_file, probing.base, q, value, name,
                           probing.variant_options);
    const fs::path file = probing.dir / (name + ".xml");
    writeFileAtomically(file.string(), xml);
    double duration_s = 0;
    try {
      // the variant as the child will read it
      // (a terrain that does not build is the child's bad input: see probeOf)
      duration_s = parseScenarioText(xml, file.string()).duration;
    } catch (const InputError& e) {
      bisections[i].record(invalidProbe(value, name, e.what()));
      if (probing.bar) probing.bar->advance(name);
      continue;
    }
    round_jobs.jobs.push_back({name, file.string(), name,
                               (probing.dir / (name + ".json")).string(), "", "", duration_s});
    round_jobs.quantity.push_back(i);
    round_jobs.values.push_back(value);
  }
  return round_jobs;
}

// Records what each child found; returns the number of probe errors (each said on stderr).
int recordRound(const RoundJobs& round_jobs, const std::vector<ScenarioResult>& results,
                std::vector<Bisection>& bisections) {
  int errors = 0;
  for (size_t k = 0; k < results.size(); ++k) {
    const Probe p = probeOf(round_jobs.values[k], results[k]);
    if (p.outcome == "error") {
      ++errors;
      std::cerr << "rh1bench: " << results[k].job.file << ": probe error: " << p.error
                << std::endl;
    }
    bisections[round_jobs.quantity[k]].record(p);
  }
  return errors;
}

}  // namespace

int runProbeRounds(const ProbeRounds& probing, std::vector<Bisection>& bisections) {
  int errors = 0;
  for (int round = 0; round < probing.rounds; ++round) {
    const RoundJobs round_jobs = writeRound(round, probing, bisections);
    errors += recordRound(round_jobs, runScenarioJobs(round_jobs.jobs, probing.runner), bisections);
  }
  if (probing.bar) probing.bar->finish();
  return errors;
}


}  // namespace rh1
