// Owning handles for MuJoCo's C objects, and the process-wide MuJoCo message hooks.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>

namespace rh1 {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};
using ModelPtr = std::unique_ptr<mjModel, ModelDeleter>;
using DataPtr = std::unique_ptr<mjData, DataDeleter>;

inline DataPtr makeData(const mjModel* m) {
  return DataPtr(mj_makeData(m));
}

// MuJoCo writes warnings to MUJOCO_LOG.TXT in the working directory and exits the process
// on errors. The bench instead keeps the last warning text (the judges count warnings
// through mjData::warning) and turns an error into exit code 3 with the message.
void installMujocoHandlers();
std::string lastMujocoWarning();

}  // namespace rh1
