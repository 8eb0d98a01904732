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

class AttributeReader;
// A step's ly (in <step> and <command>) is the side distance between the feet, so never
// negative: a reader who writes ly < 0 to step right is told how a walk steps right.
void explainFootSpacing(AttributeReader& r);

}  // namespace rh1
