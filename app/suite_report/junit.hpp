// JUnit XML, the format GitLab, Jenkins and GitHub test reporters read: one <testcase> per
// scenario inside one <testsuite>, written with tinyxml2 (so escaping is right) and
// atomically. Text is made XML-safe first: control characters and invalid UTF-8 (e.g. from
// a crashed child's stderr) become '?'.
#pragma once

#include <string>
#include <vector>

namespace rh1 {

struct JunitCase {
  std::string classname;
  std::string name;
  double time_s = 0;
  // at most one of failure / error
  bool failed = false;  // <failure>: judged, but not as expected, or a regression
  bool error = false;   // <error>: crash, timeout, bad file, missing report
  std::string type;     // failure/error type attribute, e.g. "verdict", "regression", "crash"
  std::string message;  // one line: every failed criterion with value, limit and time
  std::string text;     // element body: the details
  std::string system_out;
  std::string system_err;
};

// The document for `cases` (in the given order) as one <testsuite name=suite_name>.
std::string junitXml(const std::string& suite_name, const std::vector<JunitCase>& cases);

// Merges shard files: every <testcase> of every input (inside <testsuite>, possibly under
// <testsuites>), sorted by classname then name, into one suite called `suite_name` with
// the totals recounted. Throws InputError for an unreadable or malformed input and for a
// testcase found in two inputs (overlapping shards).
std::string mergeJunitFiles(const std::vector<std::string>& paths, const std::string& suite_name);

// `text` with every character XML 1.0 cannot hold replaced by '?'.
std::string xmlSafe(const std::string& text);

}  // namespace rh1
