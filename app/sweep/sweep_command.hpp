// `rh1bench sweep FILE --param PATH=SPEC... --csv OUT.csv`: runs the grid of variants of one
// scenario (sharded with --shard K/N), each as an isolated child like the suite, and writes
// one CSV row per variant (see app/sweep.hpp for paths, ranges and columns).
#pragma once

#include <string>
#include <vector>

namespace rh1 {

struct SweepArgs {
  std::string file;
  std::vector<std::string> params;  // "PATH=SPEC"
  std::string csv;
  std::string out_dir;  // keep the variants' XML and report JSON here (default: a temp dir)
  std::string shard;    // "K/N", empty: the whole grid
  int jobs = 0;         // 0: one per available core
  double timeout_s = 300;
  std::string executable = "/proc/self/exe";  // not an option: see SuiteArgs
};

// Exit code: 0 every variant judged (failing variants are data, not errors), 2 bad input
// (scenario, --param path or value, output path), 3 a variant crashed, hung or hit an
// internal error (its row says so); 128+signal when interrupted.
int sweepCommand(const SweepArgs& args);

}  // namespace rh1
