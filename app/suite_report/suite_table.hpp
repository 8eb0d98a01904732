// How suite results read: verdict labels, the table on stdout, one-line failure messages
// and the JUnit testcase of each scenario.
#pragma once

#include <string>
#include <vector>

#include "app/suite_report/baseline.hpp"
#include "app/suite_report/junit.hpp"
#include "app/suite/suite_runner.hpp"

namespace rh1 {

// "pass", "fail (expected)", "FAIL", "PASS (expected fail)", "BAD INPUT", "CRASH (SIGSEGV)",
// "TIMEOUT", "ERROR".
std::string verdictLabel(const ScenarioResult& r);

// Why a judged scenario is not as expected: each failed criterion with its value, limit and
// time ("zmp_margin: value 0.0031, limit 0.005, at t=1.234 s", with `details` followed by
// the judge's detail in parentheses), or the expectation it missed ("expected to fail for
// fall but passed"). Empty when as expected.
std::vector<std::string> verdictProblems(const ScenarioResult& r, bool details);

// Each failed criterion of a report, as above, whether or not failing was expected.
std::vector<std::string> failedCriteria(const nlohmann::json& report, bool details);

// The paragraph for <system-out>: verdict and key numbers from the report, or the error.
std::string resultSummary(const ScenarioResult& r);

// The table printed on stdout, one row per result (`regressions[i]` belongs to result i).
std::string resultsTable(const std::vector<ScenarioResult>& results,
                         const std::vector<std::vector<Regression>>& regressions);

JunitCase junitCase(const ScenarioResult& r, const std::string& classname,
                    const std::vector<Regression>& regressions);

}  // namespace rh1
