#include "app/suite_report/suite_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

namespace rh1 {
namespace {

using nlohmann::json;

const json& metricsOf(const json& report) {
  static const json kNone = json::object();
  return report.is_object() && report.contains("metrics") && report["metrics"].is_object()
             ? report["metrics"]
             : kNone;
}

// A number of the report, NaN when missing or null.
double number(const json& object, const char* key) {
  return object.contains(key) && object[key].is_number() ? object[key].get<double>() : NAN;
}

std::string text(const json& object, const char* key) {
  return object.contains(key) && object[key].is_string() ? object[key].get<std::string>() : "";
}

std::string format(const char* fmt, double v) {
  if (!std::isfinite(v)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), fmt, v);
  return buffer;
}

std::string pad(const std::string& s, size_t width, bool right = false) {
  if (s.size() >= width) return s;
  return right ? std::string(width - s.size(), ' ') + s : s + std::string(width - s.size(), ' ');
}

}  // namespace

std::string verdictLabel(const ScenarioResult& r) {
  const bool passed = r.report.is_object() && r.report.value("passed", false);
  switch (r.outcome) {
    case Outcome::kAsExpected:
      return passed ? "pass" : "fail (expected)";
    case Outcome::kNotAsExpected:
      return passed ? "PASS (expected fail)" : "FAIL";
    case Outcome::kBadInput:
      return "BAD INPUT";
    case Outcome::kError:
      break;
  }
  if (r.status.timed_out) return "TIMEOUT";
  if (!r.status.exited && r.status.signal) {
    const char* abbrev = sigabbrev_np(r.status.signal);
    return std::string("CRASH (SIG") + (abbrev ? abbrev : std::to_string(r.status.signal)) + ")";
  }
  return "ERROR";
}

std::vector<std::string> failedCriteria(const json& report, bool details) {
  std::vector<std::string> lines;
  if (!report.is_object() || !report.contains("failures") || !report["failures"].is_array())
    return lines;
  for (const auto& f : report["failures"]) {
    std::string line = text(f, "criterion") + ": value " + format("%.4g", number(f, "value")) +
                       ", limit " + format("%.4g", number(f, "limit")) +
                       ", at t=" + format("%.3f", number(f, "time")) + " s";
    const std::string detail = text(f, "detail");
    if (details && !detail.empty()) line += " (" + detail + ")";
    lines.push_back(line);
  }
  return lines;
}

std::vector<std::string> verdictProblems(const ScenarioResult& r, bool details) {
  if (r.outcome != Outcome::kNotAsExpected) return {};
  const json& report = r.report;
  const std::string reason = text(report, "expect_reason");
  if (report.value("expected", "pass") == "fail") {
    if (report.value("passed", false))
      return {"expected to fail" + (reason.empty() ? "" : " for " + reason) + " but passed"};
    std::string line = "expected to fail for " + reason + " but failed for: ";
    const std::vector<std::string> criteria = failedCriteria(report, details);
    for (size_t i = 0; i < criteria.size(); ++i) line += (i ? "; " : "") + criteria[i];
    return {line};
  }
  return failedCriteria(report, details);
}

std::string resultSummary(const ScenarioResult& r) {
  std::ostringstream out;
  out << r.job.name << " (" << r.job.key << "): " << verdictLabel(r) << '\n';
  if (!r.error.empty()) out << "  " << r.error << '\n';
  if (r.report.is_object()) {
    const json& m = metricsOf(r.report);
    char line[512];
    std::snprintf(line, sizeof(line),
                  "  expected %s%s%s, %s\n"
                  "  min ZMP margin %s mm (p01 %s mm), torque %s x nominal (%s), speed ratio %s, "
                  "range excess %s deg\n"
                  "  distance %s m, %s km/h, final error %s m, %s s simulated, real-time "
                  "factor %s\n",
                  r.report.value("expected", "pass").c_str(),
                  text(r.report, "expect_reason").empty() ? "" : ": ",
                  text(r.report, "expect_reason").c_str(),
                  r.report.value("passed", false) ? "passed" : "failed",
                  format("%.1f", number(m, "min_zmp_margin") * 1000).c_str(),
                  format("%.1f", number(m, "zmp_margin_p01") * 1000).c_str(),
                  format("%.3f", number(m, "max_torque_ratio")).c_str(),
                  text(m, "worst_torque_joint").c_str(),
                  format("%.2f", number(m, "max_speed_ratio")).c_str(),
                  format("%.2f", number(m, "max_joint_limit_excess_deg")).c_str(),
                  format("%.3f", number(m, "distance")).c_str(),
                  format("%.2f", number(m, "mean_speed_kmh")).c_str(),
                  format("%.3f", number(m, "final_error")).c_str(),
                  format("%.1f", number(m, "sim_time")).c_str(),
                  format("%.1f", number(m, "realtime_factor")).c_str());
    out << line;
    for (const auto& l : failedCriteria(r.report, true)) out << "  failed " << l << '\n';
  }
  return out.str();
}

std::string resultsTable(const std::vector<ScenarioResult>& results,
                         const std::vector<std::vector<Regression>>& regressions) {
  // columns: scenario, verdict, min ZMP margin, worst torque ratio (joint), speed, RTF
  std::vector<std::vector<std::string>> rows = {
      {"scenario", "verdict", "ZMP min [mm]", "torque/nom", "worst joint", "km/h", "RTF"}};
  for (size_t i = 0; i < results.size(); ++i) {
    const ScenarioResult& r = results[i];
    const json& m = metricsOf(r.report);
    std::string verdict = verdictLabel(r);
    if (i < regressions.size() && !regressions[i].empty()) verdict += " REGRESSION";
    rows.push_back({r.job.name, verdict, format("%.1f", number(m, "min_zmp_margin") * 1000),
                    format("%.3f", number(m, "max_torque_ratio")),
                    text(m, "worst_torque_joint").empty() ? "-" : text(m, "worst_torque_joint"),
                    format("%.2f", number(m, "mean_speed_kmh")),
                    format("%.1f", number(m, "realtime_factor"))});
  }
  std::vector<size_t> width(rows[0].size(), 0);
  for (const auto& row : rows)
    for (size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  std::ostringstream out;
  for (const auto& row : rows) {
    std::string line;
    for (size_t c = 0; c < row.size(); ++c) {
      const bool numeric = c == 2 || c == 3 || c == 5 || c == 6;
      line += (c ? "  " : "") + pad(row[c], width[c], numeric);
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    out << line << '\n';
  }
  return out.str();
}

JunitCase junitCase(const ScenarioResult& r, const std::string& classname,
                    const std::vector<Regression>& regressions) {
  JunitCase c;
  c.classname = classname;
  c.name = r.job.name;
  c.time_s = r.wall_time_s;
  c.system_out = resultSummary(r);
  if (r.outcome == Outcome::kError || r.outcome == Outcome::kBadInput) {
    c.error = true;
    c.type = r.outcome == Outcome::kBadInput ? "bad_input"
             : r.status.timed_out            ? "timeout"
             : !r.status.exited              ? "crash"
                                             : "error";
    c.message = r.error;
    c.text = r.stderr_tail;
    c.system_err = r.stderr_tail;
    return c;
  }
  // a failure lists every failed criterion, then every regression
  std::vector<std::string> brief = verdictProblems(r, false), full = verdictProblems(r, true);
  for (const auto& reg : regressions) {
    brief.push_back("regression of " + reg.message);
    full.push_back("regression of " + reg.message);
  }
  if (brief.empty()) return c;
  c.failed = true;
  c.type = r.outcome == Outcome::kNotAsExpected ? "verdict" : "regression";
  for (const auto& p : brief) c.message += (c.message.empty() ? "" : "; ") + p;
  for (const auto& p : full) c.text += p + '\n';
  return c;
}

}  // namespace rh1
