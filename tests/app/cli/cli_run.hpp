// The built rh1bench run from a test: its exit code, stdout and stderr. Arguments are the
// tests' own fixed strings (paths under the test's scratch folder), each single-quoted.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace rh1::testing {

struct CliRun {
  int code = -1;
  std::string out, err;
};

inline CliRun runCli(const std::vector<std::string>& args, const std::filesystem::path& scratch) {
  const std::filesystem::path err_path = scratch / "cli.stderr";
  std::string command = std::string("'") + RH1BENCH + "'";
  for (const std::string& a : args) command += " '" + a + "'";
  command += " 2>'" + err_path.string() + "'";
  CliRun r;
  if (FILE* p = popen(command.c_str(), "r")) {
    char buf[512];
    while (fgets(buf, sizeof(buf), p)) r.out += buf;
    const int status = pclose(p);
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  std::ifstream err(err_path);
  std::stringstream text;
  text << err.rdbuf();
  r.err = text.str();
  return r;
}

}  // namespace rh1::testing
