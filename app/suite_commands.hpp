// The `suite`, `merge` and `sweep` subcommands of rh1bench.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>

namespace rh1 {

class SuiteCommands {
 public:
  // Registers the subcommands on `app`.
  explicit SuiteCommands(CLI::App& app);
  // After parsing: the exit code when one of these subcommands was chosen.
  std::optional<int> run();
};

}  // namespace rh1
