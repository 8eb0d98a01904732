// Runs scenarios in isolation: one child process per scenario (this binary re-executed as
// `rh1bench run --quiet --report R.json [--telemetry T.csv] [--video V.mp4] FILE`), up to
// `jobs` at a time. A crash (signal), a hang (per-scenario timeout: the child's process
// group is killed) or a missing report is that scenario's error; the others complete.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/suite/suite_process.hpp"

namespace rh1 {

class ProgressBar;

struct ScenarioJob {
  std::string key;             // stable id (suite: path relative to DIR; sweep: variant)
  std::string file;            // scenario file given to the child
  std::string name;            // scenario name, for messages and output names
  std::string report_path;     // the child's --report (required)
  std::string telemetry_path;  // empty: none
  std::string video_path;      // empty: none
  double duration_s = 0;       // [s] simulated: longer runs start first (shorter wall time)
  // A walk the plan check refuses is not searched for its nearest fit (`run --no-nearest-fit`):
  // for the suite's walks expected to fail, the check that they fail, for their reason, is the
  // point, and the search was most of their time (expected_fail/nc_stairs_down_forward_5cm:
  // 35 s of planning on one thread, 27 of them the search).
  bool no_nearest_fit = false;
};

enum class Outcome {
  kAsExpected,     // judged, verdict as the scenario expects
  kNotAsExpected,  // judged, verdict not as expected
  kBadInput,       // the child rejected the scenario file (exit 2)
  kError,          // crash, timeout, internal error, missing or unreadable report
};

struct ScenarioResult {
  ScenarioJob job;
  Outcome outcome = Outcome::kError;
  ExitStatus status;
  double wall_time_s = 0;   // of the child process
  nlohmann::json report;    // the child's report; null when there is none
  std::string error;        // kBadInput / kError: one line saying what happened
  std::string stderr_tail;  // last lines of the child's stderr
};

struct RunnerOptions {
  std::string executable = "/proc/self/exe";  // tests substitute a fault-injecting helper
  int jobs = 1;
  double timeout_s = 300;  // [s] per scenario
  bool progress = false;   // a progress bar on stderr (ProgressBar)
  std::string progress_label = "suite";
  // when set (and `progress` is false): a bar owned by the caller, advanced once per finished
  // job, for commands that run several batches under one bar (envelope)
  ProgressBar* shared_bar = nullptr;
  std::string work_dir;  // for the children's stderr files (must exist)
};

// The options suite and sweep both use: `jobs` <= 0 means every usable core; progress only on
// a terminal outside CI (ProgressBar::wanted).
RunnerOptions runnerOptions(const std::string& executable, int jobs, double timeout_s,
                            const std::string& work_dir);

// Thrown when SIGINT/SIGTERM/SIGHUP arrived during the run (every child was killed).
struct Interrupted {
  int signal;
};

// Results in the order of `jobs`. Report and telemetry paths are removed before each child
// starts, so a stale report from an earlier run can never stand in for a crashed one.
std::vector<ScenarioResult> runScenarioJobs(const std::vector<ScenarioJob>& jobs,
                                            const RunnerOptions& options);

// The argv of one child (argv[0] = "rh1bench").
// plan_threads > 0: passed on as `run --plan-threads` (see app/plan/plan_threads.hpp)
std::vector<std::string> childArgv(const ScenarioJob& job, int plan_threads = 0);

// The children's `--plan-threads`: 1 when `parallel` children at a time (of `jobs`), two
// threads each, would outnumber `cpus`; else 0, each child's own default.
int childPlanThreads(size_t parallel, size_t jobs, int cpus);

// Reads a finished child's report and classifies its outcome.
ScenarioResult classifyResult(const ScenarioJob& job, const ExitStatus& status, double wall_time_s,
                              const std::string& stderr_tail, double timeout_s);

// A temporary directory removed (recursively) on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& prefix = "rh1bench-");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace rh1
