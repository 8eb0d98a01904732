// Report JSON of one scenario run (DESIGN.md, "Files it writes").
#pragma once

#include <nlohmann/json.hpp>

#include "app/scenario/scenario.hpp"
#include "app/sim/simulation.hpp"

namespace rh1 {

nlohmann::json reportJson(const Scenario& scenario, const RunResult& result);

// One human-readable paragraph: verdict, the key numbers, each failure.
std::string summaryText(const Scenario& scenario, const RunResult& result);

}  // namespace rh1
