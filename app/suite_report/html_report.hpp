// The static HTML page of `suite --html FILE` and `run --html FILE`: the results table
// (verdict, min ZMP margin, torque ratio, worst joint, speed, real-time factor, difference
// from the baseline), problems first, then one section per scenario with its failures
// (criterion, value, limit, time), regressions, plots and embedded video.
//
// It must open from file:// and from a downloaded CI artefact, so it is one file with inline
// CSS, no script, no server, and only relative links (to the plots and videos beside it).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "app/suite_report/baseline.hpp"
#include "app/suite/failure_artefacts.hpp"
#include "app/suite/suite_runner.hpp"

namespace rh1 {

struct HtmlScenario {
  std::string name;
  std::string key;          // the file, relative to the suite directory (or as given to run)
  std::string verdict;      // verdictLabel(): "pass", "FAIL", "CRASH (SIGSEGV)", ...
  bool problem = false;     // not as expected, an error or a regression: listed first
  nlohmann::json report;    // null when the run left none
  nlohmann::json baseline;  // its baseline entry; null when there is none
  bool compared = false;    // a baseline was given (so "not in the baseline" means something)
  std::vector<std::string> regressions;
  std::string error;        // crash, timeout, bad input: one line
  std::string stderr_tail;  // the child's last lines of stderr, for errors
  Artefacts artefacts;      // file names relative to the artefact directory
};

struct HtmlPage {
  std::string title;    // "rh1bench suite scenarios"
  std::string summary;  // the final line of the text output
  std::vector<std::string> notes;
  std::vector<HtmlScenario> scenarios;
  // the artefact directory as a relative URL from the page's directory ("" or "results/")
  std::string artefact_prefix;
};

std::string htmlReport(const HtmlPage& page);

// One scenario's part of the page from its result (baseline fields left for the caller).
HtmlScenario htmlScenario(const ScenarioResult& r, const std::vector<Regression>& regressions,
                          const Artefacts& artefacts);

// The relative URL prefix from the directory of `html_file` to `dir` ("" when the same,
// else ending in '/'), percent-encoded.
std::string relativeUrlPrefix(const std::string& html_file, const std::string& dir);

// The directory for artefacts when --html is given without --out: FILE's stem + "_files"
// beside it (as a browser's "save page, complete" does).
std::string defaultArtefactDir(const std::string& html_file);

}  // namespace rh1
