#include "app/suite/suite_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace rh1 {

std::string ExitStatus::describe(double timeout_s) const {
  if (timed_out) {
    char text[96];
    std::snprintf(text, sizeof(text), "timed out after %g s (process group killed)", timeout_s);
    return text;
  }
  if (exited) return "exit " + std::to_string(code);
  if (signal) {
    const char* abbrev = sigabbrev_np(signal);
    return "signal " + std::to_string(signal) + (abbrev ? std::string(" (SIG") + abbrev + ")" : "");
  }
  return "not started";
}

ChildProcess::ChildProcess(const std::string& executable, const std::vector<std::string>& argv,
                           const std::string& stdout_path, const std::string& stderr_path)
    : start_(std::chrono::steady_clock::now()) {
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);

  // redirections: no terminal input; output into files
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  const int out_flags = O_WRONLY | O_CREAT | O_TRUNC;  // no O_CLOEXEC: they must survive exec
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO,
                                   stdout_path.empty() ? "/dev/null" : stdout_path.c_str(),
                                   out_flags, 0644);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO,
                                   stderr_path.empty() ? "/dev/null" : stderr_path.c_str(),
                                   out_flags, 0644);

  // its own process group (so a timeout kills all of it), default signal handling
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults, empty;
  sigemptyset(&defaults);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGPIPE, SIGCHLD, SIGQUIT}) sigaddset(&defaults, s);
  sigemptyset(&empty);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setsigmask(&attr, &empty);
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr,
                           POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);

  const int err = posix_spawn(&pid_, executable.c_str(), &actions, &attr, args.data(), environ);
  posix_spawnattr_destroy(&attr);
  posix_spawn_file_actions_destroy(&actions);
  if (err != 0) {
    throw std::runtime_error("cannot start " + executable + ": " + std::strerror(err));
  }
}

ChildProcess::~ChildProcess() {
  // never leave a running child or a zombie behind
  if (!done_ && pid_ > 0) {
    killGroup();
    wait();
  }
}

void ChildProcess::record(int wait_status) {
  done_ = true;
  end_ = std::chrono::steady_clock::now();
  if (WIFEXITED(wait_status)) {
    status_.exited = true;
    status_.code = WEXITSTATUS(wait_status);
  } else if (WIFSIGNALED(wait_status)) {
    status_.signal = WTERMSIG(wait_status);
  }
}

void ChildProcess::lost() {
  done_ = true;  // status stays "not started/unknown"
  end_ = std::chrono::steady_clock::now();
}

bool ChildProcess::poll() {
  if (done_) return true;
  int wait_status = 0;
  const pid_t r = ::waitpid(pid_, &wait_status, WNOHANG);
  if (r == pid_) record(wait_status);
  if (r < 0 && errno != EINTR) lost();  // not ours any more: nothing to wait for
  return done_;
}

void ChildProcess::wait() {
  while (!done_) {
    int wait_status = 0;
    const pid_t r = ::waitpid(pid_, &wait_status, 0);
    if (r == pid_) record(wait_status);
    if (r < 0 && errno != EINTR) lost();
  }
}

void ChildProcess::killGroup() {
  // the child is not reaped yet, so its pid (and group id) cannot have been reused
  if (!done_ && pid_ > 0) ::kill(-pid_, SIGKILL);
}

double ChildProcess::elapsedSeconds() const {
  const auto end = done_ ? end_ : std::chrono::steady_clock::now();
  return std::chrono::duration<double>(end - start_).count();
}

ExitStatus runChild(const std::string& executable, const std::vector<std::string>& argv,
                    const std::string& stdout_path, const std::string& stderr_path,
                    double timeout_s) {
  ChildProcess child(executable, argv, stdout_path, stderr_path);
  while (!child.poll()) {
    if (timeout_s > 0 && child.elapsedSeconds() > timeout_s) {
      child.markTimedOut();
      child.killGroup();
      child.wait();
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return child.status();
}

std::string fileTail(const std::string& path, int max_lines, size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "";
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  const std::streamoff from = size > static_cast<std::streamoff>(max_bytes)
                                  ? size - static_cast<std::streamoff>(max_bytes)
                                  : 0;
  in.seekg(from);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  // keep the last lines
  size_t pos = text.size();
  for (int n = 0; n < max_lines && pos != std::string::npos && pos > 0; ++n)
    pos = text.rfind('\n', pos - 1);
  if (pos != std::string::npos && pos > 0) text = text.substr(pos + 1);
  return text;
}

}  // namespace rh1
