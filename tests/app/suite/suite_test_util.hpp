// Helpers of the suite tests: short standing scenarios written into temporary suites, and
// the built rh1bench run as a child process (argv, no shell) with its output captured.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "app/suite/suite_process.hpp"
#include "app/suite/suite_runner.hpp"

namespace rh1::testing {

namespace fs = std::filesystem;

inline void writeFile(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

inline std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A standing scenario of `duration_s` (1 s: past the 0.5 s settle, so the ZMP is judged).
inline std::string standScenario(
    const std::string& name, double duration_s = 1.0,
    const std::string& criteria = "min_zmp_margin=\"0.02\" max_torque_ratio=\"1.0\"",
    const std::string& expect = "pass") {
  std::ostringstream s;
  s << "<scenario name=\"" << name << "\" duration=\"" << duration_s << "\" version=\"1\" expect=\""
    << expect << "\">\n"
    << "  <criteria " << criteria << " max_final_error=\"0.05\"/>\n"
    << "</scenario>\n";
  return s.str();
}

struct BenchRun {
  int code = -1;
  std::string out, err;
};

// Runs `rh1bench ARGS...` (the real binary unless `executable` says otherwise).
inline BenchRun runBench(const std::vector<std::string>& args, const fs::path& scratch,
                         const std::string& executable = RH1BENCH) {
  std::vector<std::string> argv = {"rh1bench"};
  argv.insert(argv.end(), args.begin(), args.end());
  const fs::path out = scratch / "bench.stdout", err = scratch / "bench.stderr";
  const ExitStatus status = runChild(executable, argv, out.string(), err.string(), 120);
  BenchRun r;
  r.code = status.exited ? status.code : 128 + status.signal;
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

}  // namespace rh1::testing
