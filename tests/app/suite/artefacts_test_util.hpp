// Helpers of the failure-artefact and HTML tests: a small suite in a temporary directory
// (the real stand, a deliberately failing copy of an expected failure, and an expected
// failure as it is), and the environment of a child changed for one call.
#pragma once

#include <stdlib.h>

#include <optional>
#include <regex>

#include "tests/app/suite/suite_test_util.hpp"

namespace rh1::testing {

inline fs::path scratchDir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("rh1bench-" + name + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// DIR/stand.xml (passes), DIR/strict.xml (stand_torque_too_strict expected to pass: it
// fails for torque, not as expected) and, with `with_expected_fail`, DIR/push_over.xml
// (stand_push_over as it is: fails as expected). Copies; scenarios/ is left alone.
inline void writeSmallSuite(const fs::path& dir, bool with_expected_fail) {
  const fs::path src = fs::path(RH1_SOURCE_DIR) / "scenarios";
  writeFile(dir / "stand.xml", readFile(src / "stand.xml"));
  std::string strict = readFile(src / "expected_fail" / "stand_torque_too_strict.xml");
  strict = std::regex_replace(strict, std::regex("expect=\"fail\" expect_reason=\"torque\""),
                              "expect=\"pass\"");
  writeFile(dir / "strict.xml", strict);
  if (with_expected_fail)
    writeFile(dir / "push_over.xml", readFile(src / "expected_fail" / "stand_push_over.xml"));
}

// Sets environment variables for the lifetime of the object (children inherit them).
using EnvVars = std::vector<std::pair<std::string, std::string>>;
class ScopedEnv {
 public:
  explicit ScopedEnv(const EnvVars& values) {
    for (auto& [name, value] : values) {
      const char* old = ::getenv(name.c_str());
      saved_.push_back({name, old ? std::optional<std::string>(old) : std::nullopt});
      ::setenv(name.c_str(), value.c_str(), 1);
    }
  }
  ~ScopedEnv() {
    for (auto& [name, old] : saved_) {
      if (old)
        ::setenv(name.c_str(), old->c_str(), 1);
      else
        ::unsetenv(name.c_str());
    }
  }

 private:
  std::vector<std::pair<std::string, std::optional<std::string>>> saved_;
};

inline bool nonEmptyFile(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec) && fs::file_size(p, ec) > 0;
}

}  // namespace rh1::testing
