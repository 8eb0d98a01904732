// Reads and validates scenario files (format v1). Every error names file, line and
// attribute and is thrown as InputError.
#pragma once

#include <string>

#include "app/scenario/scenario.hpp"

namespace rh1 {

// The model used when a scenario has no <robot model="..."/>.
std::string defaultRobotModelPath();

// Parses `path`. Paths inside the file (robot model) are resolved relative to it.
Scenario parseScenarioFile(const std::string& path);

// Parses XML text; `file` is only used in messages and to resolve relative paths.
Scenario parseScenarioText(const std::string& text, const std::string& file);

}  // namespace rh1
