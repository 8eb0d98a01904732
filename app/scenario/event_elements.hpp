// <events>: <command> (a real-time change of the steps not yet started) and <push> (a force
// on a body), read in file order.
#pragma once

#include <tinyxml2.h>

#include <string>
#include <vector>

#include "app/scenario/scenario.hpp"

namespace rh1 {

struct ScenarioEvents {
  std::vector<CommandEvent> commands;
  std::vector<PushEvent> pushes;
};

// `duration` [s] is the scenario's: an event's time must fall within it.
ScenarioEvents parseEvents(const tinyxml2::XMLElement* e, const std::string& file, double duration);

}  // namespace rh1
