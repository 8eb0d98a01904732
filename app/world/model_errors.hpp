// Errors about a scenario's robot model, pointing at the scenario rather than at the model:
// "FILE:LINE: <robot> attribute 'model': cannot read 'X' (resolved to /abs/path): no such file".
// The user wrote 'X' at that line; the model's own path says nothing about where to fix it.
#pragma once

#include <string>

#include "app/core/errors.hpp"
#include "app/scenario/scenario.hpp"

namespace rh1 {

// "'X' (resolved to /abs/path)", or "'/abs/path'" for the default model
std::string modelAsNamed(const Scenario& scenario);

// At the scenario's <robot> line, "<robot> attribute 'model': " + what; without a <robot>
// (the default model), at the scenario file, "the robot model: " + what.
InputError robotModelError(const Scenario& scenario, const std::string& what);

}  // namespace rh1
