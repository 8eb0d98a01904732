#include "app/core/shared_files.hpp"

#include <filesystem>
#include <system_error>

namespace rh1 {

std::string sharedFile(const std::string& relative) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return (fs::path("share/rh1bench") / relative).string();
  // PREFIX/bin/rh1bench and build/app/rh1bench are one level below the share/ folder's
  // parent; the test executables in build/tests/DIR/ two
  fs::path prefix = exe.parent_path().parent_path();
  const fs::path first = prefix / "share/rh1bench" / relative;
  for (int level = 0; level < 3 && !prefix.empty(); ++level) {
    const fs::path candidate = prefix / "share/rh1bench" / relative;
    if (fs::exists(candidate, ec)) return candidate.string();
    if (prefix == prefix.parent_path()) break;
    prefix = prefix.parent_path();
  }
  return first.string();
}

}  // namespace rh1
