// The rh1bench subcommands that run many scenarios, each in a child process (`suite`,
// `sweep`, `envelope`), and `merge`, which combines their shards: their options registered
// with CLI11, and after parsing the call of the chosen one. Each command's work is in its
// own file (suite_command, suite_merge, sweep/sweep_command, sweep/envelope_command).
#pragma once

#include <CLI/CLI.hpp>
#include <optional>

#include "app/sweep/envelope_command.hpp"
#include "app/cli/suite_command.hpp"
#include "app/cli/suite_merge.hpp"
#include "app/sweep/sweep_command.hpp"

namespace rh1 {

class ManyRunSubcommands {
 public:
  // Registers the subcommands on `app`.
  explicit ManyRunSubcommands(CLI::App& app);
  // After parsing: the exit code when one of these subcommands was chosen.
  std::optional<int> run();

 private:
  CLI::App* suite_ = nullptr;
  CLI::App* merge_ = nullptr;
  CLI::App* sweep_ = nullptr;
  CLI::App* envelope_ = nullptr;
  SuiteArgs suite_args_;
  MergeArgs merge_args_;
  SweepArgs sweep_args_;
  EnvelopeArgs envelope_args_;
};

}  // namespace rh1
