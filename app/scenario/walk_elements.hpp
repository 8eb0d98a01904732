// <gait> (how every step goes: timing, heights, toe-off, leans, shaping) and <walk> (where
// the feet go: its <step> list), read into GaitSpec and WalkSpec.
#pragma once

#include <tinyxml2.h>

#include <string>

#include "app/scenario/scenario.hpp"

namespace rh1 {

// Errors as InputError at the element's line, naming the attribute.
GaitSpec parseGait(const tinyxml2::XMLElement* e, const std::string& file);
WalkSpec parseWalk(const tinyxml2::XMLElement* e, const std::string& file);

}  // namespace rh1
