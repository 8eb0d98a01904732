// <terrain> and its pieces (<ramp>, <stairs>, <box>), read into TerrainSpec.
#pragma once

#include <tinyxml2.h>

#include <string>

#include "app/scenario/scenario.hpp"

namespace rh1 {

// The pieces in file order within each kind; errors as InputError at their line.
TerrainSpec parseTerrain(const tinyxml2::XMLElement* e, const std::string& file);

}  // namespace rh1
