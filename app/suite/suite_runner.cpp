#include "app/suite/suite_runner.hpp"

#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <thread>

#include "app/core/available_cpus.hpp"
#include "app/core/exit_codes.hpp"
#include "app/core/progress_bar.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;

volatile sig_atomic_t g_interrupt = 0;

void onInterrupt(int signal) {
  g_interrupt = signal;
}

// Catches SIGINT/SIGTERM/SIGHUP while children run: they live in their own process groups,
// so a Ctrl-C on the terminal does not reach them and the runner must kill them itself.
class InterruptGuard {
 public:
  InterruptGuard() {
    g_interrupt = 0;
    struct sigaction action {};
    action.sa_handler = onInterrupt;
    sigemptyset(&action.sa_mask);
    for (size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &action, &previous_[i]);
  }
  ~InterruptGuard() {
    for (size_t i = 0; i < kSignals.size(); ++i) sigaction(kSignals[i], &previous_[i], nullptr);
  }

 private:
  static constexpr std::array<int, 3> kSignals{SIGINT, SIGTERM, SIGHUP};
  std::array<struct sigaction, 3> previous_{};
};

// The last non-empty line of a text ("rh1bench: FILE:LINE: message" for a child's error).
std::string lastLine(const std::string& text) {
  size_t end = text.find_last_not_of("\r\n");
  if (end == std::string::npos) return "";
  const size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1,
                     end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

}  // namespace

std::vector<std::string> childArgv(const ScenarioJob& job, int plan_threads) {
  std::vector<std::string> argv = {"rh1bench", "run", "--quiet", "--report", job.report_path};
  if (plan_threads > 0) argv.insert(argv.end(), {"--plan-threads", std::to_string(plan_threads)});
  if (!job.telemetry_path.empty()) argv.insert(argv.end(), {"--telemetry", job.telemetry_path});
  if (!job.video_path.empty()) argv.insert(argv.end(), {"--video", job.video_path});
  if (job.no_nearest_fit) argv.push_back("--no-nearest-fit");
  argv.push_back(job.file);
  return argv;
}

// A second thread per child only takes turns with the other children where they fill the
// CPUs (two threads cost a quarter more CPU for a quarter less wait: app/plan/plan_threads.hpp).
int childPlanThreads(size_t parallel, size_t jobs, int cpus) {
  return 2 * std::min(parallel, jobs) > static_cast<size_t>(std::max(cpus, 1)) ? 1 : 0;
}

ScenarioResult classifyResult(const ScenarioJob& job, const ExitStatus& status, double wall_time_s,
                              const std::string& stderr_tail, double timeout_s) {
  ScenarioResult r;
  r.job = job;
  r.status = status;
  r.wall_time_s = wall_time_s;
  r.stderr_tail = stderr_tail;
  const std::string said = lastLine(stderr_tail);

  // killed: whatever it wrote is not a verdict
  if (status.timed_out || !status.exited) {
    r.outcome = Outcome::kError;
    r.error = (status.timed_out ? "" : "crashed: ") + status.describe(timeout_s);
    return r;
  }

  // the report, when there is one
  std::ifstream in(job.report_path);
  if (in) {
    try {
      r.report = nlohmann::json::parse(in);
      if (!r.report.is_object() || !r.report.contains("verdict_ok") ||
          !r.report["verdict_ok"].is_boolean())
        throw std::runtime_error("no boolean 'verdict_ok'");
    } catch (const std::exception& e) {
      r.report = nullptr;
      r.outcome = Outcome::kError;
      r.error =
          status.describe(timeout_s) + ", unreadable report " + job.report_path + ": " + e.what();
      return r;
    }
  }
  if (r.report.is_null()) {
    r.outcome = status.code == exit_code::kBadInput ? Outcome::kBadInput : Outcome::kError;
    r.error = status.describe(timeout_s) + ", no report" + (said.empty() ? "" : ": " + said);
    return r;
  }

  // judged: the exit code must agree with the report
  const bool verdict_ok = r.report["verdict_ok"].get<bool>();
  if (status.code == exit_code::kOk || status.code == exit_code::kFailed) {
    if ((status.code == exit_code::kOk) != verdict_ok) {
      r.outcome = Outcome::kError;
      r.error = status.describe(timeout_s) + " disagrees with the report's verdict_ok";
      return r;
    }
    r.outcome = verdict_ok ? Outcome::kAsExpected : Outcome::kNotAsExpected;
    return r;
  }
  // e.g. exit 3 after the report: the video could not be made; the verdict stands in the
  // report but the run is an error
  r.outcome = status.code == exit_code::kBadInput ? Outcome::kBadInput : Outcome::kError;
  r.error = status.describe(timeout_s) + (said.empty() ? "" : ": " + said);
  return r;
}

std::vector<ScenarioResult> runScenarioJobs(const std::vector<ScenarioJob>& jobs,
                                            const RunnerOptions& options) {
  struct Running {
    size_t index;
    std::unique_ptr<ChildProcess> child;
    std::string stderr_path;
  };
  std::vector<ScenarioResult> results(jobs.size());
  std::vector<Running> running;
  // longest first, so that a long scenario never starts last beside idle cores; the
  // results keep the order of `jobs`
  std::vector<size_t> order(jobs.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return jobs[a].duration_s > jobs[b].duration_s; });
  const size_t parallel = static_cast<size_t>(std::max(1, options.jobs));
  const int plan_threads = childPlanThreads(parallel, jobs.size(), availableCpus());
  size_t next = 0, done = 0;
  InterruptGuard guard;
  std::optional<ProgressBar> bar;
  if (options.progress) bar.emplace(options.progress_label, static_cast<int>(jobs.size()));
  ProgressBar* shared = bar ? nullptr : options.shared_bar;
  while (done < jobs.size()) {
    // start children up to the limit
    while (running.size() < parallel && next < jobs.size() && !g_interrupt) {
      const size_t index = order[next];
      const ScenarioJob& job = jobs[index];
      std::error_code ec;
      for (const auto& p : {job.report_path, job.telemetry_path, job.video_path})
        if (!p.empty()) fs::remove(p, ec);
      Running r{
          index, nullptr,
          (fs::path(options.work_dir) / ("child-" + std::to_string(index) + ".stderr")).string()};
      try {
        r.child =
            std::make_unique<ChildProcess>(options.executable, childArgv(job, plan_threads), "",
                                          r.stderr_path);
      } catch (const std::exception& e) {
        results[index] = classifyResult(job, ExitStatus{}, 0, "", options.timeout_s);
        results[index].error = e.what();
        if (bar) bar->advance(job.name);
        if (shared) shared->advance(job.name);
        ++next;
        ++done;
        continue;
      }
      running.push_back(std::move(r));
      ++next;
    }

    // an interrupt kills every child and abandons the run
    if (g_interrupt) {
      for (auto& r : running) r.child->killGroup();
      for (auto& r : running) r.child->wait();
      if (bar) bar->finish();
      throw Interrupted{g_interrupt};
    }

    // reap the finished ones, kill the ones over time
    bool changed = false;
    for (auto it = running.begin(); it != running.end();) {
      ChildProcess& child = *it->child;
      if (!child.poll() && child.elapsedSeconds() > options.timeout_s) {
        child.markTimedOut();
        child.killGroup();
        child.wait();
      }
      if (child.done()) {
        results[it->index] = classifyResult(jobs[it->index], child.status(), child.elapsedSeconds(),
                                            fileTail(it->stderr_path), options.timeout_s);
        if (bar) bar->advance(jobs[it->index].name);
        if (shared) shared->advance(jobs[it->index].name);
        it = running.erase(it);
        ++done;
        changed = true;
      } else {
        ++it;
      }
    }
    if (!changed) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (bar) bar->finish();
  return results;
}

TempDir::TempDir(const std::string& prefix) {
  const char* tmp = std::getenv("TMPDIR");
  std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/" + prefix + "XXXXXX";
  if (!::mkdtemp(pattern.data()))
    throw std::runtime_error("cannot create a temporary directory under " + pattern);
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ec;
  fs::remove_all(path_, ec);
}

RunnerOptions runnerOptions(const std::string& executable, int jobs, double timeout_s,
                            const std::string& work_dir) {
  RunnerOptions options;
  options.executable = executable;
  options.jobs = jobs > 0 ? jobs : availableCpus();
  options.timeout_s = timeout_s;
  options.progress = ProgressBar::wanted();
  options.work_dir = work_dir;
  return options;
}

}  // namespace rh1
