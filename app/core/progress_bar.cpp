#include "app/core/progress_bar.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace rh1 {
namespace {

// "42 s", "3:07", "1:02:03": short enough to leave room for the bar
std::string duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  char text[32];
  if (t < 60)
    std::snprintf(text, sizeof(text), "%ld s", t);
  else if (t < 3600)
    std::snprintf(text, sizeof(text), "%ld:%02ld", t / 60, t % 60);
  else
    std::snprintf(text, sizeof(text), "%ld:%02ld:%02ld", t / 3600, t / 60 % 60, t % 60);
  return text;
}

}  // namespace

ProgressBar::ProgressBar(std::string label, int total)
    : label_(std::move(label)),
      total_(total),
      enabled_(wanted()),
      start_(std::chrono::steady_clock::now()) {
  if (enabled_) draw("");
}

ProgressBar::~ProgressBar() {
  finish();
}

bool ProgressBar::wanted() {
  const char* ci = std::getenv("CI");
  return ::isatty(STDERR_FILENO) && !(ci && *ci);
}

std::string ProgressBar::line(const std::string& label, int done, int total, double elapsed_s,
                              const std::string& item, int width) {
  constexpr int kBar = 20;
  const double fraction = total > 0 ? std::min(1.0, static_cast<double>(done) / total) : 1.0;
  const int filled = static_cast<int>(fraction * kBar);
  // the ETA assumes the items left take as long as the ones done (unknown before the first)
  const std::string eta = done > 0 ? duration(elapsed_s / done * (total - done)) : "?";
  std::string text = label + " [" + std::string(filled, '#') + std::string(kBar - filled, '.') +
                     "] " + std::to_string(done) + "/" + std::to_string(total) + "  " +
                     duration(elapsed_s) + " elapsed, ETA " + eta;
  if (!item.empty()) text += "  " + item;
  if (width > 3 && static_cast<int>(text.size()) > width) text = text.substr(0, width - 3) + "...";
  return text;
}

void ProgressBar::advance(const std::string& item_done) {
  ++done_;
  if (enabled_ && !finished_) draw(item_done);
}

void ProgressBar::finish() {
  if (enabled_ && !finished_) {
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
  }
  finished_ = true;
}

void ProgressBar::draw(const std::string& item) {
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  // \r and erase-line redraw in place; 79 columns fit any terminal without wrapping
  std::fprintf(stderr, "\r\033[K%s", line(label_, done_, total_, elapsed, item, 79).c_str());
  std::fflush(stderr);
}

}  // namespace rh1
