#include "app/world/mujoco_handles.hpp"

#include "app/core/exit_codes.hpp"

#include <unistd.h>

#include <cstdio>
#include <mutex>

namespace rh1 {
namespace {

std::mutex warning_mutex;
std::string last_warning;

void onWarning(const char* message) {
  std::lock_guard<std::mutex> lock(warning_mutex);
  last_warning = message ? message : "";
}

[[noreturn]] void onError(const char* message) {
  // MuJoCo is C: unwinding through it is not safe, so report and leave with the bench's own code.
  std::fprintf(stderr, "rh1bench: internal error: MuJoCo: %s\n", message ? message : "");
  std::fflush(stderr);
  _exit(exit_code::kInternal);
}

}  // namespace

void installMujocoHandlers() {
  mju_user_warning = onWarning;
  mju_user_error = onError;
}

std::string lastMujocoWarning() {
  std::lock_guard<std::mutex> lock(warning_mutex);
  return last_warning;
}

}  // namespace rh1
