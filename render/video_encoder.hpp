// Encodes RGB24 frames into an H.264 MP4 through an `ffmpeg` child process.
//
// ffmpeg is started with posix_spawnp and an argument vector (never a shell, so no path is
// ever interpreted), reads raw frames on its stdin and writes yuv420p H.264, the format
// every player and browser decodes. Its stderr goes to an unlinked temporary file, whose
// last lines are quoted in every error so the user sees why ffmpeg failed.
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <string>

namespace render {

class VideoEncoder {
 public:
  // Starts ffmpeg writing `path` (overwritten if it exists). width and height must be
  // positive and even, fps positive. Throws std::invalid_argument on bad arguments and
  // std::runtime_error if ffmpeg cannot be started ("ffmpeg not found: ..." when it is not
  // on PATH).
  VideoEncoder(const std::string& path, int width, int height, int fps);

  // Without finish(), closes ffmpeg's input so it can close the file, waits a few seconds,
  // then kills it: never hangs, never leaves a zombie.
  ~VideoEncoder();

  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Sends one frame of width*height*3 bytes, RGB, top row first. Throws std::runtime_error
  // with ffmpeg's last stderr lines if ffmpeg has died; std::logic_error after finish().
  // A dead ffmpeg never raises SIGPIPE in the caller.
  void writeFrame(const std::uint8_t* rgb);

  // Closes ffmpeg's input, waits for it to write the file and checks its exit status.
  // Throws std::runtime_error with ffmpeg's last stderr lines if it failed, or if no frame
  // was written (ffmpeg would leave an empty video). Idempotent: a second call does nothing.
  void finish();

  // Throws std::runtime_error if `path` could not be written: its directory is missing, is
  // not a directory or is not writable, or `path` is a directory or a read-only file.
  // Lets the bench reject --video before simulating.
  static void checkOutputWritable(const std::string& path);

  int width() const { return width_; }
  int height() const { return height_; }
  int fps() const { return fps_; }
  std::int64_t framesWritten() const { return frames_written_; }
  pid_t ffmpegPid() const { return pid_; }  // for diagnostics; 0 once reaped

 private:
  [[noreturn]] void failWithFfmpegStatus(const std::string& what);
  void closeInput();
  bool waitForExit(int& status);  // blocking; false if the status was lost
  bool waitForExitWithin(double seconds, int& status);
  std::string stderrTail() const;

  std::string path_;
  int width_;
  int height_;
  int fps_;
  int stdin_fd_ = -1;   // write end of ffmpeg's stdin
  int stderr_fd_ = -1;  // ffmpeg's stderr, an unlinked temporary file
  pid_t pid_ = 0;
  bool finished_ = false;
  std::int64_t frames_written_ = 0;
};

}  // namespace render
