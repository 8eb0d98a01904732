// The envelope's probes (envelope.hpp has the quantities and the bisection): each round writes
// the next probe of every quantity as a variant of the base scenario, runs them in parallel,
// each an isolated child as in suite and sweep, and records what each child found.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "app/scenario/scenario.hpp"
#include "app/suite/suite_runner.hpp"
#include "app/sweep/envelope.hpp"

namespace rh1 {

class ProgressBar;

struct ProbeRounds {
  const std::string& base_file;  // the base scenario's file, as given
  const Scenario& base;
  const std::vector<EnvelopeQuantity>& quantities;  // bisections[i] measures quantities[i]
  int rounds = 0;                                   // probes per quantity
  VariantOptions variant_options;
  std::filesystem::path dir;   // every probe's XML and report
  RunnerOptions runner;        // with the bar below as its shared bar
  ProgressBar* bar = nullptr;  // one bar over every round; null: none
};

// Runs every round; returns the number of probes that were the bench's own error (each said
// on stderr). A value the format refuses, or one the world cannot be built with, is an
// invalid probe: a failure of that quantity, not an error.
int runProbeRounds(const ProbeRounds& rounds, std::vector<Bisection>& bisections);

}  // namespace rh1
