// Builds the simulated world of a scenario: the robot's MJCF plus a floor, lights and the
// scenario's terrain, composed with tinyxml2 and compiled through an mjVFS (MuJoCo 2.2
// has no model-editing API).
#pragma once

#include <string>

#include "app/world/mujoco_handles.hpp"
#include "app/scenario/scenario.hpp"

namespace rh1 {

// Geom group of the floor and terrain: the only group terrain ray casts look at.
constexpr int kTerrainGroup = 0;

// The composed world as MJCF text. Throws InputError for an unreadable robot file or
// terrain that cannot be built (e.g. a ramp whose top would go below the ground).
std::string composeWorldXml(const Scenario& scenario);

// Compiles composeWorldXml(); MuJoCo's compile errors become InputError at the scenario's
// <robot> line (model_errors.hpp), as do composeWorldXml's about the robot file.
ModelPtr buildWorld(const Scenario& scenario);

// Compiles a standalone MJCF file (no terrain), e.g. for `info`.
ModelPtr loadModelFile(const std::string& path);

}  // namespace rh1
