// Finds the scenario files of a suite: every `*.xml` under a directory, recursively, whose
// root element is <scenario> (other XML, e.g. an MJCF kept beside the scenarios, and every
// other file such as baseline.json are skipped; hidden entries too). Sorted by path.
#pragma once

#include <string>
#include <vector>

namespace rh1 {

struct SuiteEntry {
  std::string key;        // path relative to the suite directory, '/'-separated: the stable id
  std::string file;       // path to open (the directory joined with the key)
  std::string name;       // the scenario's name attribute (the file stem when unreadable)
  double duration_s = 0;  // [s] its duration attribute (0 when unreadable)
  bool expect_fail = false;  // expect="fail"
};

// Throws InputError when `dir` is not a readable directory or when two files declare the
// same scenario name (their reports, baseline entries and test names would collide). A
// malformed XML file is kept: running it reports its error as that scenario's result.
std::vector<SuiteEntry> discoverScenarios(const std::string& dir);

// "expected_fail/stand_push_over.xml" under suite "scenarios" -> "scenarios.expected_fail".
std::string junitClassName(const std::string& suite_name, const std::string& key);

}  // namespace rh1
