// What `suite --out` and `run --out` leave behind for a scenario that failed or regressed,
// unasked: its video (NAME.mp4, the first failure marked on the HUD and the strip chart)
// and its plots (NAME.zmp.png: ZMP and support; NAME.torque_ratio.png: |torque| / nominal
// per joint; NAME.joint_ranges.png: joint angles against their ranges).
//
// The video comes from running the scenario again with --video (runs are deterministic, so
// it shows the very run that was judged; the suite only knows about a regression once every
// report is in, and rendering every scenario just in case would cost more than re-running the
// few that fail). The plots come from scripts/plot_run.py under Debian's /usr/bin/python3.
// A missing ffmpeg, python or matplotlib is a warning: every result already written stays.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace rh1 {

struct ArtefactJob {
  std::string name;            // scenario name: the outputs are out_dir/NAME.*
  std::string file;            // scenario file, to run again for the video
  std::string report_path;     // the judged run's report (plot titles, the failure's time)
  std::string telemetry_path;  // the judged run's telemetry (the plots need it)
  bool want_video = true;      // false: NAME.mp4 exists already (--videos) or cannot show
};

struct Artefacts {
  std::string video;                  // file name in out_dir; empty when none was made
  std::vector<std::string> plots;     // file names in out_dir
  std::vector<std::string> warnings;  // why something is missing, one line each
};

struct ArtefactOptions {
  std::string out_dir;
  std::string executable = "/proc/self/exe";  // rh1bench, re-run for videos and `info`
  int jobs = 1;                               // video re-runs in parallel
  double timeout_s = 300;                     // [s] per re-run or plot
  std::string work_dir;                       // scratch (must exist)
  // the plotting interpreter and script; RH1_PYTHON / RH1_PLOT_SCRIPT override them (tests
  // point them at a missing file to check the warning)
  std::string python;
  std::string plot_script;
};

// The defaults above, with python and plot_script from the environment or the source tree.
ArtefactOptions artefactOptions(const std::string& out_dir, const std::string& executable, int jobs,
                                double timeout_s, const std::string& work_dir);

// Whether a report describes a run that was simulated (a walk the plan check refused has no
// motion to show: no video, no plots).
bool wasSimulated(const nlohmann::json& report);

// Renders the artefacts of every job; results in the order of `jobs`. Never throws for a
// missing tool or a failed render: those become warnings.
std::vector<Artefacts> renderFailureArtefacts(const std::vector<ArtefactJob>& jobs,
                                              const ArtefactOptions& options);

// The plot files plot_run.py writes for NAME (whether or not they exist).
std::vector<std::string> failurePlotNames(const std::string& name);

}  // namespace rh1
