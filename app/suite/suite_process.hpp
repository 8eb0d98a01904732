// Child processes for the suite: started with posix_spawn from an argv array (never a
// shell), each in its own process group so that a timeout can kill it and everything it
// started (e.g. ffmpeg). Output goes to files, never to pipes that could fill up.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <string>
#include <vector>

namespace rh1 {

// How a child ended.
struct ExitStatus {
  bool exited = false;  // normal exit: `code` is valid
  int code = -1;
  int signal = 0;  // killed by this signal (0 when it exited)
  bool timed_out = false;

  // "exit 3", "signal 11 (SIGSEGV)", "timed out after 2 s (killed)".
  std::string describe(double timeout_s) const;
};

// A started child. Not copyable: it owns the process (group) until reaped.
class ChildProcess {
 public:
  // Starts `argv[0]`'s program `executable` with `argv`, stdin from /dev/null, stdout and
  // stderr into the given files (empty: /dev/null). Throws std::runtime_error.
  ChildProcess(const std::string& executable, const std::vector<std::string>& argv,
               const std::string& stdout_path, const std::string& stderr_path);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // Non-blocking: true once the child has ended (then status() is final).
  bool poll();
  // Blocks until the child ends.
  void wait();
  // SIGKILL to the whole process group; the caller still reaps it with poll()/wait().
  void killGroup();
  void markTimedOut() { status_.timed_out = true; }

  pid_t pid() const { return pid_; }
  bool done() const { return done_; }
  const ExitStatus& status() const { return status_; }
  double elapsedSeconds() const;

 private:
  void record(int wait_status);
  void lost();

  pid_t pid_ = -1;
  bool done_ = false;
  ExitStatus status_;
  std::chrono::steady_clock::time_point start_, end_;
};

// Runs a child to completion (tests and small helpers): returns its status; `timeout_s`
// <= 0 waits forever.
ExitStatus runChild(const std::string& executable, const std::vector<std::string>& argv,
                    const std::string& stdout_path, const std::string& stderr_path,
                    double timeout_s = 0);

// The last `max_lines` lines (at most `max_bytes`) of a text file; "" when unreadable.
std::string fileTail(const std::string& path, int max_lines = 20, size_t max_bytes = 4000);

}  // namespace rh1
