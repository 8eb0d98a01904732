// The failure artefacts of a batch of finished runs: which results get them, rendering them
// (failure_artefacts.hpp) and saying what was made. `suite --out` and `run --out` both leave
// them; only what counts as failed and how the lines read differ.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "app/suite/failure_artefacts.hpp"
#include "app/suite/suite_runner.hpp"

namespace rh1 {

// How the caller words what was made: `run` indents its lines under each scenario's summary
// and words warnings like its other messages; the suite prints flush left.
struct ArtefactMessages {
  std::string line_start;  // stdout, before "NAME: VIDEO, N plots in DIR"
  std::function<void(const std::string& name, const std::string& warning)> warn;  // stderr
};

// Entry i is result i's artefacts: the name of a NAME.mp4 it already has (--videos), and,
// when `failed[i]` and it was simulated, the video (if it has none) and plots rendered into
// options.out_dir. The directory is created when something is rendered (InputError if it
// cannot be); options.work_dir is ignored: the renders get a scratch directory of their own.
std::vector<Artefacts> failedRunArtefacts(const std::vector<ScenarioResult>& results,
                                          const std::vector<bool>& failed, ArtefactOptions options,
                                          const ArtefactMessages& messages);

}  // namespace rh1
