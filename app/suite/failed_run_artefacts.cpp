#include "app/suite/failed_run_artefacts.hpp"

#include <filesystem>
#include <iostream>
#include <system_error>

#include "app/core/errors.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;

// What is rendered, and which result each render belongs to.
struct Wanted {
  std::vector<ArtefactJob> jobs;
  std::vector<size_t> result_index;
};

}  // namespace

std::vector<Artefacts> failedRunArtefacts(const std::vector<ScenarioResult>& results,
                                          const std::vector<bool>& failed, ArtefactOptions options,
                                          const ArtefactMessages& messages) {
  // the videos that exist, and what is missing for each failed run that moved
  std::vector<Artefacts> artefacts(results.size());
  Wanted wanted;
  for (size_t i = 0; i < results.size(); ++i) {
    const ScenarioResult& r = results[i];
    std::error_code ec;
    const bool have_video = !r.job.video_path.empty() && fs::exists(r.job.video_path, ec);
    if (have_video) artefacts[i].video = fs::path(r.job.video_path).filename().string();
    if (!failed[i] || !r.report.is_object() || !wasSimulated(r.report)) continue;
    wanted.jobs.push_back(
        {r.job.name, r.job.file, r.job.report_path, r.job.telemetry_path, !have_video});
    wanted.result_index.push_back(i);
  }
  if (wanted.jobs.empty()) return artefacts;

  // render
  const std::string& dir = options.out_dir;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir, "cannot create the artefact directory: " + ec.message());
  TempDir work("rh1bench-artefacts-");
  options.work_dir = work.path();
  const std::vector<Artefacts> made = renderFailureArtefacts(wanted.jobs, options);

  // keep and tell
  for (size_t k = 0; k < made.size(); ++k) {
    Artefacts& to = artefacts[wanted.result_index[k]];
    const std::string& name = wanted.jobs[k].name;
    if (!made[k].video.empty()) to.video = made[k].video;
    to.plots = made[k].plots;
    to.warnings = made[k].warnings;
    std::cout << messages.line_start << name << ": "
              << (to.video.empty() ? "no video" : (fs::path(dir) / to.video).string()) << ", "
              << to.plots.size() << " plots in " << dir << '\n';
    for (const auto& w : to.warnings) messages.warn(name, w);
  }
  std::cout << std::flush;
  return artefacts;
}

}  // namespace rh1
