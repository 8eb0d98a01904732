#include "app/suite_commands.hpp"

namespace rh1 {

SuiteCommands::SuiteCommands(CLI::App& /*app*/) {}

std::optional<int> SuiteCommands::run() { return std::nullopt; }

}  // namespace rh1
