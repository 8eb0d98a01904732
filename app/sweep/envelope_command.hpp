// `rh1bench envelope BASE.xml [-j N] [--shard K/N] [--out DIR] [--quick] [--only Q,...]`:
// measures the walking envelope of a base scenario by bisection over closed-loop runs (see
// app/envelope.hpp), each probe an isolated `rh1bench run` child as in suite and sweep. One
// round runs the next probe of every quantity in parallel. Writes DIR/envelope.json, a polar
// plot DIR/envelope.png (scripts/plot_envelope.py), and each probe's XML and report in DIR.
#pragma once

#include <string>
#include <vector>

namespace rh1 {

struct EnvelopeArgs {
  std::string file;
  std::string out_dir = "envelope";
  std::string shard;              // "K/N", empty: every quantity
  std::vector<std::string> only;  // quantity names; empty: all
  int jobs = 0;                   // 0: one per available core
  bool quick = false;             // 3 probes per quantity instead of 5
  int iterations = 0;             // probes per quantity; 0: 5 (3 with --quick)
  int walk_steps = 10;            // steps of the speed walks
  double timeout_s = 300;
  bool plot = true;
  std::string executable = "/proc/self/exe";  // not an option: see SuiteArgs
};

// Exit code: 0 measured (failing probes are data), 2 bad input (base scenario, flags,
// output directory), 3 a probe crashed, hung or hit an internal error (the JSON is still
// written and says so); 128+signal when interrupted.
int envelopeCommand(const EnvelopeArgs& args);

// Runs scripts/plot_envelope.py (Debian's /usr/bin/python3, or $RH1_PYTHON; the script from
// $RH1_PLOT_ENVELOPE_SCRIPT or the source tree) on `json_path`, writing `png_path`. Returns
// "" on success, else a warning saying what is missing.
std::string plotEnvelope(const std::string& json_path, const std::string& png_path);

}  // namespace rh1
