#include "app/suite/failure_artefacts.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <sstream>
#include <thread>

#include "app/core/shared_files.hpp"
#include "app/suite/suite_process.hpp"
#include "app/suite/suite_runner.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;

const char* const kPlots[] = {"zmp", "torque_ratio", "joint_ranges"};

std::string env(const char* name, const std::string& fallback) {
  const char* v = std::getenv(name);
  return v && *v ? v : fallback;
}

// Where posix_spawnp would find `program` (the video encoder starts ffmpeg that way).
bool onPath(const std::string& program) {
  std::istringstream path(env("PATH", "/usr/bin:/bin"));
  for (std::string dir; std::getline(path, dir, ':');)
    if (!dir.empty() && ::access((fs::path(dir) / program).c_str(), X_OK) == 0) return true;
  return false;
}

std::string lastLine(const std::string& text) {
  const size_t end = text.find_last_not_of("\r\n");
  if (end == std::string::npos) return "";
  const size_t begin = text.rfind('\n', end);
  return text.substr(begin == std::string::npos ? 0 : begin + 1,
                     end - (begin == std::string::npos ? 0 : begin + 1) + 1);
}

// Re-runs each scenario that wants a video with --video out_dir/NAME.mp4, in parallel.
void renderVideos(const std::vector<ArtefactJob>& jobs, const ArtefactOptions& o,
                  std::vector<Artefacts>& out) {
  std::vector<ScenarioJob> runs;
  std::vector<size_t> index;
  const bool ffmpeg = onPath("ffmpeg");
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (!jobs[i].want_video) continue;
    if (!ffmpeg) {
      out[i].warnings.push_back(
          "no video: ffmpeg not found on PATH (install the Debian package 'ffmpeg'); the report, "
          "telemetry and plots are kept");
      continue;
    }
    ScenarioJob run;
    run.key = run.name = jobs[i].name;
    run.file = jobs[i].file;
    // the judged run's report stays as it is; the re-run's goes to scratch
    run.report_path = (fs::path(o.work_dir) / (jobs[i].name + ".video-run.json")).string();
    run.video_path = (fs::path(o.out_dir) / (jobs[i].name + ".mp4")).string();
    runs.push_back(run);
    index.push_back(i);
  }
  if (runs.empty()) return;
  RunnerOptions options = runnerOptions(o.executable, o.jobs, o.timeout_s, o.work_dir);
  options.progress_label = "failure videos";
  const std::vector<ScenarioResult> results = runScenarioJobs(runs, options);
  for (size_t k = 0; k < results.size(); ++k) {
    const ScenarioResult& r = results[k];
    Artefacts& a = out[index[k]];
    const bool judged = r.outcome == Outcome::kAsExpected || r.outcome == Outcome::kNotAsExpected;
    std::error_code ec;
    if (judged && fs::file_size(r.job.video_path, ec) > 0 && !ec) {
      a.video = fs::path(r.job.video_path).filename().string();
    } else {
      const std::string said = lastLine(r.stderr_tail);
      a.warnings.push_back(
          "no video: " + (r.error.empty() ? r.status.describe(o.timeout_s) : r.error) +
          (said.empty() || r.error.find(said) != std::string::npos ? "" : " (" + said + ")"));
    }
  }
}

// Runs plot_run.py for each job that has telemetry, up to `jobs` at a time.
void renderPlots(const std::vector<ArtefactJob>& jobs, const ArtefactOptions& o,
                 std::vector<Artefacts>& out) {
  std::string missing;
  if (::access(o.python.c_str(), X_OK) != 0)
    missing = "no plots: " + o.python +
              " not found (install the Debian packages python3-matplotlib python3-numpy)";
  else if (::access(o.plot_script.c_str(), R_OK) != 0)
    missing = "no plots: the plotting script " + o.plot_script + " is missing";
  if (!missing.empty()) {
    for (auto& a : out) a.warnings.push_back(missing);
    return;
  }
  // nominal torques and ranges for the plots, once for all of them
  const std::string info = (fs::path(o.work_dir) / "info.json").string();
  const ExitStatus info_status =
      runChild(o.executable, {"rh1bench", "info", "--json"}, info, "", 60);
  const bool have_info = info_status.exited && info_status.code == 0;

  std::string only;
  for (const char* p : kPlots) only += (only.empty() ? "" : ",") + std::string(p);
  struct Running {
    size_t index;
    std::unique_ptr<ChildProcess> child;
    std::string stderr_path;
  };
  std::vector<Running> running;
  size_t next = 0;
  const size_t parallel = static_cast<size_t>(std::max(1, o.jobs));
  while (next < jobs.size() || !running.empty()) {
    while (running.size() < parallel && next < jobs.size()) {
      const size_t i = next++;
      const ArtefactJob& j = jobs[i];
      std::error_code ec;
      if (j.telemetry_path.empty() || !fs::exists(j.telemetry_path, ec)) {
        out[i].warnings.push_back("no plots: no telemetry (the run stopped before simulating)");
        continue;
      }
      std::vector<std::string> argv = {o.python,   o.plot_script, j.telemetry_path, "--only", only,
                                       "--prefix", j.name + ".",  "--out",          o.out_dir};
      if (!j.report_path.empty() && fs::exists(j.report_path, ec))
        argv.insert(argv.end(), {"--report", j.report_path});
      if (have_info) argv.insert(argv.end(), {"--info", info});
      Running r{i, nullptr,
                (fs::path(o.work_dir) / ("plot-" + std::to_string(i) + ".stderr")).string()};
      try {
        r.child = std::make_unique<ChildProcess>(o.python, argv, "", r.stderr_path);
      } catch (const std::exception& e) {
        out[i].warnings.push_back(std::string("no plots: ") + e.what());
        continue;
      }
      running.push_back(std::move(r));
    }
    bool changed = false;
    for (auto it = running.begin(); it != running.end();) {
      ChildProcess& child = *it->child;
      if (!child.poll() && child.elapsedSeconds() > o.timeout_s) {
        child.markTimedOut();
        child.killGroup();
        child.wait();
      }
      if (!child.done()) {
        ++it;
        continue;
      }
      Artefacts& a = out[it->index];
      for (const auto& name : failurePlotNames(jobs[it->index].name)) {
        std::error_code ec;
        if (fs::exists(fs::path(o.out_dir) / name, ec)) a.plots.push_back(name);
      }
      if (!(child.status().exited && child.status().code == 0)) {
        // e.g. "ModuleNotFoundError: No module named 'matplotlib'"
        const std::string said = lastLine(fileTail(it->stderr_path));
        a.warnings.push_back("no plots: plot_run.py " + child.status().describe(o.timeout_s) +
                             (said.empty() ? "" : ": " + said));
      }
      it = running.erase(it);
      changed = true;
    }
    if (!changed && !running.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace

ArtefactOptions artefactOptions(const std::string& out_dir, const std::string& executable, int jobs,
                                double timeout_s, const std::string& work_dir) {
  ArtefactOptions o;
  o.out_dir = out_dir;
  o.executable = executable;
  o.jobs = jobs;
  o.timeout_s = timeout_s;
  o.work_dir = work_dir;
  // Debian's interpreter: the one that has python3-matplotlib, whatever is first on PATH
  o.python = env("RH1_PYTHON", "/usr/bin/python3");
  o.plot_script = env("RH1_PLOT_SCRIPT", sharedFile("scripts/plot_run.py"));
  return o;
}

bool wasSimulated(const nlohmann::json& report) {
  // a walk refused by the plan check says so in its estimator (app/simulation.cpp)
  return !(report.is_object() &&
           report.value("estimator", "").rfind("none (not simulated)", 0) == 0);
}

std::vector<std::string> failurePlotNames(const std::string& name) {
  std::vector<std::string> names;
  for (const char* p : kPlots) names.push_back(name + "." + p + ".png");
  return names;
}

std::vector<Artefacts> renderFailureArtefacts(const std::vector<ArtefactJob>& jobs,
                                              const ArtefactOptions& options) {
  std::vector<Artefacts> out(jobs.size());
  if (jobs.empty()) return out;
  renderVideos(jobs, options, out);
  renderPlots(jobs, options, out);
  return out;
}

}  // namespace rh1
