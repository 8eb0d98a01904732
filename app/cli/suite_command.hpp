// `rh1bench suite DIR`: the regression suite (discovery, sharding, isolated runs, table,
// JUnit, per-scenario outputs, baselines).
#pragma once

#include <string>

namespace rh1 {

struct SuiteArgs {
  std::string dir;
  int jobs = 0;  // 0: one per available core
  std::string junit;
  std::string out_dir;
  std::string html;    // the static results page; artefacts beside it without --out
  bool video = false;  // --video/--videos: NAME.mp4 for every scenario, not only failures
  std::string shard;   // "K/N", empty: all
  std::string baseline;
  bool update_baseline = false;
  double timeout_s = 300;  // [s] per scenario
  // The program run for each scenario. Not a command-line option: tests put a
  // fault-injecting helper here; the CLI always re-executes itself.
  std::string executable = "/proc/self/exe";
};

// Exit code: 0 every scenario as expected and no regression, 1 a scenario not as expected
// or a regression, 2 bad input (bad flag, directory, baseline, unwritable output, or a
// scenario file the bench rejects), 3 a scenario that crashed, hung or hit an internal
// error; 128+signal when interrupted.
int suiteCommand(const SuiteArgs& args);

}  // namespace rh1
