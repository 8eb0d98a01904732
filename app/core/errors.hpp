// Error types of the bench, one per exit code class.
#pragma once

#include <stdexcept>
#include <string>

namespace rh1 {

// Bad input (unreadable, malformed or invalid file, bad flag): exit code 2.
// `where` is "FILE:LINE" or "FILE" so the CLI can print `rh1bench: FILE:LINE: message`.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& where, const std::string& message)
      : std::runtime_error(where.empty() ? message : where + ": " + message),
        where_(where),
        message_(message) {}
  const std::string& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  std::string where_;
  std::string message_;
};

inline std::string fileLine(const std::string& file, int line) {
  return line > 0 ? file + ":" + std::to_string(line) : file;
}

}  // namespace rh1
