#include "app/suite_report/html_report.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "app/suite_report/suite_table.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Percent-encodes a relative path for an href/src ('/' kept), so names with spaces or '#'
// still resolve from file://.
std::string url(const std::string& path) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : path) {
    if (std::isalnum(c) || c == '/' || c == '.' || c == '-' || c == '_' || c == '~') {
      out += static_cast<char>(c);
    } else {
      out += '%';
      out += hex[c >> 4];
      out += hex[c & 15];
    }
  }
  return out;
}

// An id for the section anchor: letters, digits, '-' and '_' only.
std::string anchor(const std::string& name) {
  std::string id = "s-";
  for (unsigned char c : name) id += std::isalnum(c) || c == '-' || c == '_' ? c : '_';
  return id;
}

double number(const json& object, const char* key) {
  return object.is_object() && object.contains(key) && object[key].is_number()
             ? object[key].get<double>()
             : NAN;
}

const json& metricsOf(const json& report) {
  static const json kNone = json::object();
  return report.is_object() && report.contains("metrics") && report["metrics"].is_object()
             ? report["metrics"]
             : kNone;
}

std::string format(const char* fmt, double v) {
  if (!std::isfinite(v)) return "-";
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), fmt, v);
  return buffer;
}

// A signed difference, "0" when it rounds to nothing (not "-0.000").
std::string difference(const char* fmt, double v, double resolution) {
  if (std::isfinite(v) && std::fabs(v) < resolution / 2) return "0";
  return format(fmt, v);
}

// "+1.2 mm, -0.031" against the baseline's metrics; why not, when there is no comparison.
std::string baselineDifference(const HtmlScenario& s) {
  if (!s.compared) return "-";
  if (!s.baseline.is_object()) return "not in baseline";
  const json& now = metricsOf(s.report);
  const json& then = metricsOf(s.baseline);
  const double dz = (number(now, "min_zmp_margin") - number(then, "min_zmp_margin")) * 1000;
  const double dt = number(now, "max_torque_ratio") - number(then, "max_torque_ratio");
  return "ZMP " + difference("%+.1f", dz, 0.1) + " mm, torque " + difference("%+.3f", dt, 0.001);
}

std::string verdictClass(const HtmlScenario& s) {
  return s.problem ? "bad" : s.verdict == "pass" ? "ok" : "expected";
}

void row(std::ostringstream& out, const HtmlScenario& s) {
  const json& m = metricsOf(s.report);
  const std::string worst = m.contains("worst_torque_joint") && m["worst_torque_joint"].is_string()
                                ? m["worst_torque_joint"].get<std::string>()
                                : "";
  out << "<tr class=\"" << verdictClass(s) << "\"><td><a href=\"#" << anchor(s.name) << "\">"
      << escape(s.name) << "</a></td><td>" << escape(s.verdict)
      << (s.regressions.empty() ? "" : " REGRESSION") << "</td><td class=\"n\">"
      << format("%.1f", number(m, "min_zmp_margin") * 1000) << "</td><td class=\"n\">"
      << format("%.3f", number(m, "max_torque_ratio")) << "</td><td>"
      << escape(worst.empty() ? "-" : worst) << "</td><td class=\"n\">"
      << format("%.2f", number(m, "mean_speed_kmh")) << "</td><td class=\"n\">"
      << format("%.1f", number(m, "realtime_factor")) << "</td><td>"
      << escape(baselineDifference(s)) << "</td></tr>\n";
}

void section(std::ostringstream& out, const HtmlScenario& s, const std::string& prefix) {
  out << "<section id=\"" << anchor(s.name) << "\" class=\"" << verdictClass(s) << "\">\n<h2>"
      << escape(s.name) << " <span class=\"verdict\">" << escape(s.verdict) << "</span></h2>\n"
      << "<p class=\"file\">" << escape(s.key);
  if (s.report.is_object()) {
    const std::string expected = s.report.value("expected", "pass");
    const json reason = s.report.value("expect_reason", json());
    out << " &mdash; expected " << escape(expected)
        << (reason.is_string() ? ": " + escape(reason.get<std::string>()) : "");
  }
  out << "</p>\n";
  if (!s.error.empty()) out << "<p class=\"error\">" << escape(s.error) << "</p>\n";
  if (!s.stderr_tail.empty()) out << "<pre>" << escape(s.stderr_tail) << "</pre>\n";

  // what the run warns of (a walk terrain following shortened) before the judges' findings
  const json warnings = s.report.is_object() ? s.report.value("warnings", json::array()) : json();
  if (warnings.is_array())
    for (const auto& w : warnings)
      if (w.is_string()) out << "<p class=\"warning\">" << escape(w.get<std::string>()) << "</p>\n";

  // every failed criterion, expected or not: what the judges saw, and when
  const json failures = s.report.is_object() ? s.report.value("failures", json::array()) : json();
  if (failures.is_array() && !failures.empty()) {
    out << "<table class=\"failures\"><tr><th>criterion</th><th>value</th><th>limit</th>"
           "<th>time [s]</th><th>detail</th></tr>\n";
    for (const auto& f : failures) {
      out << "<tr><td class=\"criterion\">" << escape(f.value("criterion", ""))
          << "</td><td class=\"n\">" << format("%.4g", number(f, "value"))
          << "</td><td class=\"n\">" << format("%.4g", number(f, "limit"))
          << "</td><td class=\"n\">" << format("%.3f", number(f, "time")) << "</td><td>"
          << escape(f.value("detail", "")) << "</td></tr>\n";
    }
    out << "</table>\n";
  } else if (s.report.is_object()) {
    out << "<p>Every criterion held.</p>\n";
  }
  if (!s.regressions.empty()) {
    out << "<ul class=\"regressions\">\n";
    for (const auto& r : s.regressions) out << "<li>regression of " << escape(r) << "</li>\n";
    out << "</ul>\n";
  }
  for (const auto& w : s.artefacts.warnings)
    out << "<p class=\"warning\">" << escape(w) << "</p>\n";
  if (!s.artefacts.video.empty()) {
    const std::string src = prefix + url(s.artefacts.video);
    out << "<video controls preload=\"metadata\" width=\"640\" src=\"" << src
        << "\"></video>\n<p><a href=\"" << src << "\">" << escape(s.artefacts.video)
        << "</a></p>\n";
  }
  for (const auto& p : s.artefacts.plots) {
    const std::string src = prefix + url(p);
    out << "<figure><a href=\"" << src << "\"><img src=\"" << src << "\" alt=\"" << escape(p)
        << "\"></a><figcaption>" << escape(p) << "</figcaption></figure>\n";
  }
  out << "</section>\n";
}

constexpr char kStyle[] = R"(body{font-family:sans-serif;margin:1.5em;color:#222}
table{border-collapse:collapse;margin:0.5em 0}td,th{border:1px solid #ccc;padding:3px 8px}
th{background:#eee}td.n{text-align:right;font-variant-numeric:tabular-nums}
tr.bad td{background:#fdd}tr.expected td{background:#fff6d5}
section{border-top:2px solid #ccc;margin-top:1.5em}section.bad h2{color:#b00}
.verdict{font-size:0.7em;padding:2px 6px;border:1px solid #888;border-radius:4px}
.warning{color:#a60}.error{color:#b00;font-weight:bold}.file{color:#666}
figure{display:inline-block;margin:0.5em}img{max-width:480px;border:1px solid #ddd}
video{display:block;max-width:100%}pre{background:#f4f4f4;padding:0.5em;overflow:auto})";

}  // namespace

std::string htmlReport(const HtmlPage& page) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>"
      << escape(page.title) << "</title>\n<style>" << kStyle << "</style></head><body>\n<h1>"
      << escape(page.title) << "</h1>\n";
  if (!page.summary.empty()) out << "<p class=\"summary\">" << escape(page.summary) << "</p>\n";

  // problems first, then the others in their own order
  std::vector<const HtmlScenario*> order;
  for (const auto& s : page.scenarios)
    if (s.problem) order.push_back(&s);
  for (const auto& s : page.scenarios)
    if (!s.problem) order.push_back(&s);

  out << "<table class=\"results\"><tr><th>scenario</th><th>verdict</th><th>ZMP min [mm]</th>"
         "<th>torque / nominal</th><th>worst joint</th><th>km/h</th><th>RTF</th>"
         "<th>vs baseline</th></tr>\n";
  for (const auto* s : order) row(out, *s);
  out << "</table>\n";
  for (const auto* s : order) section(out, *s, page.artefact_prefix);
  // notes (e.g. baseline entries a shard does not run) can be many: folded, at the end
  if (!page.notes.empty()) {
    out << "<details class=\"notes\"><summary>" << page.notes.size() << " notes</summary><ul>\n";
    for (const auto& n : page.notes) out << "<li>" << escape(n) << "</li>\n";
    out << "</ul></details>\n";
  }
  out << "</body></html>\n";
  return out.str();
}

HtmlScenario htmlScenario(const ScenarioResult& r, const std::vector<Regression>& regressions,
                          const Artefacts& artefacts) {
  HtmlScenario h;
  h.name = r.job.name;
  h.key = r.job.key;
  h.verdict = verdictLabel(r);
  h.problem = r.outcome != Outcome::kAsExpected || !regressions.empty();
  h.report = r.report;
  for (const auto& reg : regressions) h.regressions.push_back(reg.message);
  h.error = r.error;
  if (r.outcome == Outcome::kError || r.outcome == Outcome::kBadInput) {
    h.stderr_tail = r.stderr_tail;
  }
  h.artefacts = artefacts;
  return h;
}

std::string relativeUrlPrefix(const std::string& html_file, const std::string& dir) {
  const fs::path from = fs::absolute(fs::path(html_file)).parent_path().lexically_normal();
  const fs::path to = fs::absolute(fs::path(dir)).lexically_normal();
  std::string rel = to.lexically_relative(from).generic_string();
  if (rel.empty() || rel == ".") return "";
  if (rel.back() != '/') rel += '/';
  return url(rel);
}

std::string defaultArtefactDir(const std::string& html_file) {
  const fs::path p(html_file);
  return (p.parent_path() / (p.stem().string() + "_files")).string();
}

}  // namespace rh1
