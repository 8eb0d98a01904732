// A one-line progress bar on stderr for long commands (suite, sweep; later tune, envelope):
// done/total, elapsed time and an ETA. It draws only for a person watching: stderr is a
// terminal and CI is not set, so pipes, log files and CI output stay clean.
#pragma once

#include <chrono>
#include <string>

namespace rh1 {

class ProgressBar {
 public:
  // `total` items to do; `label` leads the line ("suite", "sweep").
  ProgressBar(std::string label, int total);
  // Finishes the line if finish() was not called (e.g. on an exception).
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  // One more item done; `item_done` names it on the line.
  void advance(const std::string& item_done);
  // Clears the line: what follows on stdout/stderr starts on a clean line.
  void finish();

  bool enabled() const { return enabled_; }
  // True when a bar should be drawn: stderr is a TTY and the CI variable is unset or empty.
  static bool wanted();
  // The text of the line, without terminal control codes (tested on its own).
  static std::string line(const std::string& label, int done, int total, double elapsed_s,
                          const std::string& item, int width = 80);

 private:
  void draw(const std::string& item);

  std::string label_;
  int total_;
  int done_ = 0;
  bool enabled_;
  bool finished_ = false;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace rh1
