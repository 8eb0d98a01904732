#include "render/video_encoder.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <vector>

extern char** environ;

namespace render {
namespace {

constexpr char kFfmpegNotFound[] = "ffmpeg not found: install the Debian package 'ffmpeg'";
constexpr double kCloseGrace_s = 5.0;  // [s] for ffmpeg to flush and close the file
constexpr double kTermGrace_s = 2.0;   // [s] between SIGTERM and SIGKILL
constexpr std::size_t kStderrTailLines = 12;

std::string errnoText(int error) {
  return std::strerror(error);
}

// Blocks SIGPIPE on this thread while it writes to ffmpeg, so that a dead reader shows up
// as EPIPE instead of killing the bench, without changing the process-wide disposition
// the rest of the program may rely on. A SIGPIPE we caused is consumed before unblocking.
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&sigpipe_);
    sigaddset(&sigpipe_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &sigpipe_, &previous_);
    sigset_t pending;
    sigpending(&pending);
    already_pending_ = sigismember(&pending, SIGPIPE) == 1;
  }
  ~SigpipeBlock() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }

  SigpipeBlock(const SigpipeBlock&) = delete;
  SigpipeBlock& operator=(const SigpipeBlock&) = delete;

  // after an EPIPE: drop the SIGPIPE our write raised (one pending before us is not ours)
  void consumeOwnSigpipe() {
    if (already_pending_) {
      return;
    }
    const timespec no_wait = {0, 0};
    while (sigtimedwait(&sigpipe_, nullptr, &no_wait) < 0 && errno == EINTR) {
    }
  }

 private:
  sigset_t sigpipe_;
  sigset_t previous_;
  bool already_pending_ = false;
};

std::string describeWaitStatus(int status) {
  if (WIFEXITED(status)) {
    return "ffmpeg exited with status " + std::to_string(WEXITSTATUS(status));
  }
  if (WIFSIGNALED(status)) {
    const int signal_number = WTERMSIG(status);
    return "ffmpeg was killed by signal " + std::to_string(signal_number) + " (" +
           strsignal(signal_number) + ")";
  }
  return "ffmpeg stopped with wait status " + std::to_string(status);
}

bool succeeded(int status) {
  return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

// An unlinked temporary file: ffmpeg may write as much as it likes to it without ever
// blocking on a full pipe, and nothing is left behind whatever happens to either process.
int makeStderrFile() {
  const char* tmpdir = std::getenv("TMPDIR");
  std::string name = std::string(tmpdir && *tmpdir ? tmpdir : "/tmp") + "/rh1bench-ffmpeg-XXXXXX";
  const int fd = mkostemp(name.data(), O_CLOEXEC);
  if (fd < 0) {
    throw std::runtime_error("video: cannot create a temporary file for ffmpeg's messages in " +
                             name.substr(0, name.rfind('/')) + ": " + errnoText(errno));
  }
  unlink(name.c_str());
  return fd;
}

std::vector<std::string> ffmpegArguments(const std::string& path, int width, int height, int fps) {
  return {"ffmpeg", "-hide_banner", "-nostats", "-loglevel", "error",
          // input: headerless RGB frames on stdin
          "-f", "rawvideo", "-pix_fmt", "rgb24", "-video_size",
          std::to_string(width) + "x" + std::to_string(height), "-framerate", std::to_string(fps),
          "-i", "pipe:0",
          // output: H.264 in yuv420p (what players accept), index at the front for streaming
          "-an", "-c:v", "libx264", "-preset", "veryfast", "-crf", "20", "-pix_fmt", "yuv420p",
          "-movflags", "+faststart", "-y",
          // "file:" so that a name with a colon or a leading dash is never read as a protocol
          // or an option
          "file:" + path};
}

}  // namespace

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, int fps)
    : path_(path), width_(width), height_(height), fps_(fps) {
  if (path.empty()) {
    throw std::invalid_argument("video: the output path is empty");
  }
  if (width <= 0 || height <= 0 || width % 2 != 0 || height % 2 != 0) {
    throw std::invalid_argument("video: " + std::to_string(width) + "x" + std::to_string(height) +
                                " cannot be encoded in yuv420p: both sides must be positive "
                                "and even");
  }
  if (fps <= 0) {
    throw std::invalid_argument("video: fps must be positive, got " + std::to_string(fps));
  }

  // plumbing: stdin from a pipe, stdout discarded, stderr to a temporary file; every fd of
  // ours is close-on-exec so ffmpeg inherits only these three
  stderr_fd_ = makeStderrFile();
  int input[2];
  if (pipe2(input, O_CLOEXEC) != 0) {
    const int error = errno;
    close(stderr_fd_);
    throw std::runtime_error("video: cannot create a pipe to ffmpeg: " + errnoText(error));
  }
#ifdef F_SETPIPE_SZ
  // a bigger pipe holds a whole frame: fewer context switches; the default works too
  fcntl(input[1], F_SETPIPE_SZ, 1 << 20);
#endif
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, input[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, stderr_fd_, STDERR_FILENO);

  // ffmpeg starts with no blocked signals and SIGPIPE at its default, whatever the caller
  // has done with them
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t no_signals;
  sigemptyset(&no_signals);
  sigset_t sigpipe_only;
  sigemptyset(&sigpipe_only);
  sigaddset(&sigpipe_only, SIGPIPE);
  posix_spawnattr_setsigmask(&attributes, &no_signals);
  posix_spawnattr_setsigdefault(&attributes, &sigpipe_only);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

  // start it, searching PATH, with an argument vector: no shell ever sees the path
  std::vector<std::string> arguments = ffmpegArguments(path_, width_, height_, fps_);
  std::vector<char*> argv;
  for (std::string& argument : arguments) {
    argv.push_back(argument.data());
  }
  argv.push_back(nullptr);
  const int spawn_error =
      posix_spawnp(&pid_, "ffmpeg", &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  close(input[0]);
  if (spawn_error != 0) {
    pid_ = 0;
    close(input[1]);
    close(stderr_fd_);
    if (spawn_error == ENOENT) {
      throw std::runtime_error(kFfmpegNotFound);
    }
    throw std::runtime_error("video: cannot start ffmpeg: " + errnoText(spawn_error));
  }
  stdin_fd_ = input[1];
}

VideoEncoder::~VideoEncoder() {
  // unfinished (an exception is unwinding, most likely): let ffmpeg close what it has,
  // but never wait for it indefinitely
  if (pid_ > 0) {
    closeInput();
    int status = 0;
    if (!waitForExitWithin(kCloseGrace_s, status)) {
      kill(pid_, SIGTERM);
      if (!waitForExitWithin(kTermGrace_s, status)) {
        kill(pid_, SIGKILL);
        waitForExit(status);
      }
    }
  }
  closeInput();
  if (stderr_fd_ >= 0) {
    close(stderr_fd_);
  }
}

void VideoEncoder::writeFrame(const std::uint8_t* rgb) {
  if (finished_) {
    throw std::logic_error("video: writeFrame called after finish() or a failure for '" + path_ +
                           "'");
  }
  if (!rgb) {
    throw std::invalid_argument("video: frame is null");
  }

  // a frame is far bigger than a pipe's atomic write: loop over partial writes and signals
  SigpipeBlock sigpipe_block;
  const std::uint8_t* next = rgb;
  std::size_t remaining = static_cast<std::size_t>(width_) * height_ * 3;
  while (remaining > 0) {
    const ssize_t written = write(stdin_fd_, next, remaining);
    if (written >= 0) {
      next += written;
      remaining -= static_cast<std::size_t>(written);
      continue;
    }
    const int error = errno;
    if (error == EINTR) {
      continue;
    }
    if (error == EPIPE) {
      sigpipe_block.consumeOwnSigpipe();
      failWithFfmpegStatus("ffmpeg stopped reading frames after " +
                           std::to_string(frames_written_));
    }
    failWithFfmpegStatus("cannot send a frame to ffmpeg: " + errnoText(error));
  }
  ++frames_written_;
}

void VideoEncoder::finish() {
  if (finished_) {
    return;
  }
  finished_ = true;
  closeInput();
  int status = 0;
  if (!waitForExit(status)) {
    throw std::runtime_error("video: lost ffmpeg's exit status for '" + path_ +
                             "' (is SIGCHLD ignored?)");
  }
  if (!succeeded(status)) {
    throw std::runtime_error("video: " + describeWaitStatus(status) + " while writing '" + path_ +
                             "'" + stderrTail());
  }
  // ffmpeg happily writes a playable-looking file with no frames in it
  if (frames_written_ == 0) {
    throw std::runtime_error("video: no frames were written to '" + path_ + "'");
  }
}

void VideoEncoder::checkOutputWritable(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) {
    throw std::runtime_error("video: the output path is empty");
  }
  const fs::path output(path);
  const fs::path directory = output.has_parent_path() ? output.parent_path() : fs::path(".");

  // the directory: exists, is one
  std::error_code error;
  const fs::file_status directory_status = fs::status(directory, error);
  if (!fs::exists(directory_status)) {
    throw std::runtime_error("video: cannot write '" + path + "': directory '" +
                             directory.string() + "' does not exist");
  }
  if (!fs::is_directory(directory_status)) {
    throw std::runtime_error("video: cannot write '" + path + "': '" + directory.string() +
                             "' is not a directory");
  }

  // writable: creating a file is the only reliable test (access(2) says yes to root on a
  // 0555 directory, and knows nothing of read-only mounts or pseudo file systems)
  std::string probe = (directory / ".rh1bench-write-test-XXXXXX").string();
  const int probe_fd = mkostemp(probe.data(), O_CLOEXEC);
  if (probe_fd < 0) {
    throw std::runtime_error("video: cannot write '" + path + "': directory '" +
                             directory.string() + "' is not writable (" + errnoText(errno) + ")");
  }
  close(probe_fd);
  unlink(probe.c_str());

  // the file itself, if there: not a directory, and open for writing (without truncating)
  const fs::file_status output_status = fs::status(output, error);
  if (fs::is_directory(output_status)) {
    throw std::runtime_error("video: cannot write '" + path + "': it is a directory");
  }
  if (fs::exists(output_status)) {
    const int existing = open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (existing < 0) {
      throw std::runtime_error("video: cannot overwrite '" + path + "': " + errnoText(errno));
    }
    close(existing);
  }
}

void VideoEncoder::failWithFfmpegStatus(const std::string& what) {
  // reap ffmpeg first: its exit status and last messages say why it stopped
  finished_ = true;
  closeInput();
  int status = 0;
  std::string how;
  if (waitForExitWithin(kCloseGrace_s, status)) {
    how = describeWaitStatus(status);
  } else {
    kill(pid_, SIGKILL);
    waitForExit(status);
    how = "ffmpeg did not exit and was killed";
  }
  throw std::runtime_error("video: " + what + " while writing '" + path_ + "' (" + how + ")" +
                           stderrTail());
}

void VideoEncoder::closeInput() {
  if (stdin_fd_ >= 0) {
    close(stdin_fd_);
    stdin_fd_ = -1;
  }
}

bool VideoEncoder::waitForExit(int& status) {
  pid_t reaped;
  while ((reaped = waitpid(pid_, &status, 0)) < 0 && errno == EINTR) {
  }
  // ECHILD: someone else reaped it (SIGCHLD ignored): gone, but its status is lost
  pid_ = 0;
  return reaped > 0;
}

bool VideoEncoder::waitForExitWithin(double seconds, int& status) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                        std::chrono::duration<double>(seconds));
  while (true) {
    const pid_t reaped = waitpid(pid_, &status, WNOHANG);
    if (reaped == pid_ || (reaped < 0 && errno == ECHILD)) {
      pid_ = 0;
      return true;
    }
    if (Clock::now() >= deadline) {
      return false;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

std::string VideoEncoder::stderrTail() const {
  // the last few KiB are plenty for ffmpeg's final complaint
  struct stat info;
  if (stderr_fd_ < 0 || fstat(stderr_fd_, &info) != 0 || info.st_size == 0) {
    return "";
  }
  constexpr off_t kTailBytes = 4096;
  const off_t start = info.st_size > kTailBytes ? info.st_size - kTailBytes : 0;
  std::string text(static_cast<std::size_t>(info.st_size - start), '\0');
  const ssize_t got = pread(stderr_fd_, text.data(), text.size(), start);
  if (got <= 0) {
    return "";
  }
  text.resize(static_cast<std::size_t>(got));

  // keep the last lines, indented under the error
  std::vector<std::string> lines;
  std::size_t line_start = 0;
  while (line_start < text.size()) {
    std::size_t line_end = text.find('\n', line_start);
    if (line_end == std::string::npos) {
      line_end = text.size();
    }
    if (line_end > line_start) {
      lines.push_back(text.substr(line_start, line_end - line_start));
    }
    line_start = line_end + 1;
  }
  const std::size_t first = lines.size() > kStderrTailLines ? lines.size() - kStderrTailLines : 0;
  std::string tail = "; ffmpeg said:";
  for (std::size_t i = first; i < lines.size(); ++i) {
    tail += "\n  " + lines[i];
  }
  return lines.empty() ? "" : tail;
}

}  // namespace render
