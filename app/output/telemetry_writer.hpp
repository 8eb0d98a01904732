// Telemetry CSV (DESIGN.md): one row per control tick, header first.
#pragma once

#include <optional>
#include <string>

#include "app/core/atomic_file.hpp"
#include "app/core/controller.hpp"
#include "app/judge/judges.hpp"
#include "app/sim/simulation.hpp"
#include "app/world/robot_model.hpp"

namespace rh1 {

// Watches a run and writes a row per tick; the file appears only when the run ends.
class TelemetryWriter : public RunObserver {
 public:
  explicit TelemetryWriter(std::string path) : path_(std::move(path)) {}
  // Creates the file and writes the header. Throws InputError when it cannot be created.
  void open(const mjModel* m, const RobotModel& robot, const Scenario& scenario) override;
  void step(const StepView& view) override;
  void close(RunResult& result) override;

 private:
  void row(const mjData* d, const TickSample& sample, const ControlReference& reference);

  std::string path_;
  const RobotModel* robot_ = nullptr;  // the run's, valid from open() to close()
  std::optional<AtomicFile> file_;
  std::string line_;  // one row, built here and written at once (its storage reused)
};

}  // namespace rh1
