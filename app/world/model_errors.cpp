#include "app/world/model_errors.hpp"

#include <filesystem>

namespace rh1 {

std::string modelAsNamed(const Scenario& s) {
  const std::string resolved =
      std::filesystem::absolute(s.robot_model).lexically_normal().string();
  if (s.robot_line == 0) return "'" + resolved + "'";
  return "'" + s.robot_model_written + "' (resolved to " + resolved + ")";
}

InputError robotModelError(const Scenario& s, const std::string& what) {
  if (s.robot_line == 0) return InputError(s.file, "the robot model: " + what);
  return InputError(fileLine(s.file, s.robot_line), "<robot> attribute 'model': " + what);
}

}  // namespace rh1
