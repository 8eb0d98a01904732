// A file that appears under its name only when complete: written to a temporary file in
// the same directory, renamed on commit(), removed if never committed. An interrupted run
// never leaves a truncated report or telemetry file behind.
#pragma once

#include <fstream>
#include <string>

namespace rh1 {

class AtomicFile {
 public:
  // Throws InputError (exit 2) when the file cannot be created.
  explicit AtomicFile(const std::string& path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes, checks for write errors and renames into place; throws std::runtime_error.
  void commit();

 private:
  std::string path_, temp_path_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `text` to `path` atomically.
void writeFileAtomically(const std::string& path, const std::string& text);

}  // namespace rh1
