// Telemetry CSV (DESIGN.md): one row per control tick, header first.
#pragma once

#include <memory>
#include <string>

#include "app/core/atomic_file.hpp"
#include "app/control/controller.hpp"
#include "app/judge/judges.hpp"
#include "app/scenario/robot_model.hpp"

namespace rh1 {

class TelemetryWriter {
 public:
  TelemetryWriter(const std::string& path, const RobotModel& robot);
  void row(const mjModel* m, const mjData* d, const TickSample& sample,
           const ControlReference& reference);
  void commit() { file_.commit(); }

 private:
  const RobotModel& robot_;
  AtomicFile file_;
  std::string line_;  // one row, built here and written at once (its storage reused)
};

}  // namespace rh1
