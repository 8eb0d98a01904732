// Telemetry CSV (DESIGN.md): one row per control tick, header first.
#pragma once

#include <memory>
#include <string>

#include "app/atomic_file.hpp"
#include "app/controller.hpp"
#include "app/judges.hpp"
#include "app/robot_model.hpp"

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
};

}  // namespace rh1
