#include "app/suite_report/baseline.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

#include "app/core/errors.hpp"

namespace rh1 {
namespace {

using nlohmann::json;

// the metrics a baseline keeps: everything deterministic that a regression could concern
const char* const kMetrics[] = {"fell",
                                "final_error",
                                "max_joint_limit_excess_deg",
                                "max_speed_ratio",
                                "max_torque_ratio",
                                "mean_speed_kmh",
                                "min_zmp_margin",
                                "worst_torque_joint",
                                "zmp_margin_p01"};

// 6 significant digits: the file shows what matters and stays stable across compilers
json rounded(const json& v) {
  if (!v.is_number_float()) return v;
  const double x = v.get<double>();
  if (!std::isfinite(x)) return nullptr;
  char text[32];
  std::snprintf(text, sizeof(text), "%.6g", x);
  return std::strtod(text, nullptr);
}

std::string mm(double metres) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f mm", metres * 1000);
  return text;
}

std::string fixed(double v, int digits) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", digits, v);
  return text;
}

const json* metric(const json& j, const char* name) {
  if (!j.is_object() || !j.contains("metrics") || !j["metrics"].is_object()) return nullptr;
  const json& m = j["metrics"];
  return m.contains(name) ? &m[name] : nullptr;
}

double toleranceValue(const json& t, const char* name, double fallback) {
  if (!t.contains(name)) return fallback;
  if (!t[name].is_number() || t[name].get<double>() < 0)
    throw std::runtime_error(std::string("tolerances.") + name + " must be a number >= 0");
  return t[name].get<double>();
}

}  // namespace

Baseline loadBaseline(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot read the baseline");
  Baseline b;
  try {
    const json j = json::parse(in);
    if (!j.is_object() || j.value("format", 0) != 1)
      throw std::runtime_error("not a baseline file (expected \"format\": 1)");
    if (!j.contains("scenarios") || !j["scenarios"].is_object())
      throw std::runtime_error("no \"scenarios\" object");
    b.scenarios = j["scenarios"];
    for (const auto& [name, entry] : b.scenarios.items())
      if (!entry.is_object()) throw std::runtime_error("scenario '" + name + "' is not an object");
    if (j.contains("tolerances")) {
      const json& t = j["tolerances"];
      b.tolerances.min_zmp_margin_rel =
          toleranceValue(t, "min_zmp_margin_rel", b.tolerances.min_zmp_margin_rel);
      b.tolerances.min_zmp_margin_abs_m =
          toleranceValue(t, "min_zmp_margin_abs_m", b.tolerances.min_zmp_margin_abs_m);
      b.tolerances.max_torque_ratio_rel =
          toleranceValue(t, "max_torque_ratio_rel", b.tolerances.max_torque_ratio_rel);
      b.tolerances.max_torque_ratio_abs =
          toleranceValue(t, "max_torque_ratio_abs", b.tolerances.max_torque_ratio_abs);
    }
  } catch (const std::exception& e) {
    throw InputError(path, std::string("malformed baseline: ") + e.what());
  }
  return b;
}

json baselineEntry(const json& report, const std::string& key) {
  json metrics = json::object();
  for (const char* name : kMetrics)
    if (const json* v = metric(report, name)) metrics[name] = rounded(*v);
  return {{"file", key},
          {"expected", report.value("expected", "pass")},
          {"passed", report.value("passed", false)},
          {"verdict_ok", report.value("verdict_ok", false)},
          {"metrics", metrics}};
}

std::vector<Regression> compareToBaseline(const std::string& scenario, const json& entry,
                                          const json& report, const Tolerances& tol) {
  std::vector<Regression> found;
  auto add = [&](const char* metric_name, const std::string& message) {
    found.push_back({scenario, metric_name, message});
  };

  // verdict: judged as expected before, not now
  const bool was_ok = entry.value("verdict_ok", false);
  const bool is_ok = report.value("verdict_ok", false);
  if (was_ok && !is_ok) {
    const bool was_passed = entry.value("passed", false), is_passed = report.value("passed", false);
    add("verdict", std::string("verdict: ") + (was_passed ? "passed" : "failed") +
                       " as expected in the baseline, now " + (is_passed ? "passes" : "fails") +
                       " (not as expected)");
  }
  if (report.value("expected", "pass") != "pass") return found;

  // min ZMP margin: may shrink by the larger of the relative and the absolute allowance
  const json* base_zmp = metric(entry, "min_zmp_margin");
  const json* zmp = metric(report, "min_zmp_margin");
  if (base_zmp && base_zmp->is_number()) {
    const double base = base_zmp->get<double>();
    const double rel = tol.min_zmp_margin_rel * std::fabs(base);
    const double allowed = std::max(rel, tol.min_zmp_margin_abs_m);
    const std::string rule =
        rel >= tol.min_zmp_margin_abs_m
            ? fixed(tol.min_zmp_margin_rel * 100, 0) + " % of the baseline (larger than the " +
                  mm(tol.min_zmp_margin_abs_m) + " floor)"
            : mm(tol.min_zmp_margin_abs_m) + " floor (larger than " +
                  fixed(tol.min_zmp_margin_rel * 100, 0) + " % of the baseline)";
    if (!zmp || !zmp->is_number()) {
      add("min_zmp_margin", "min_zmp_margin: not measured any more (baseline " + mm(base) + ")");
    } else if (zmp->get<double>() < base - allowed) {
      const double now = zmp->get<double>();
      add("min_zmp_margin", "min_zmp_margin: " + mm(now) + ", baseline " + mm(base) +
                                ": shrank by " + mm(base - now) + ", more than the " + mm(allowed) +
                                " allowed by the " + rule);
    }
  }

  // worst torque ratio: may grow by the larger of the relative and the absolute allowance
  const json* base_tau = metric(entry, "max_torque_ratio");
  const json* tau = metric(report, "max_torque_ratio");
  if (base_tau && base_tau->is_number() && tau && tau->is_number()) {
    const double base = base_tau->get<double>(), now = tau->get<double>();
    const double rel = tol.max_torque_ratio_rel * std::fabs(base);
    const double allowed = std::max(rel, tol.max_torque_ratio_abs);
    if (now > base + allowed) {
      auto joint = [](const json* j) {
        return j && j->is_string() ? " (" + j->get<std::string>() + ")" : std::string();
      };
      const std::string rule = rel >= tol.max_torque_ratio_abs
                                   ? fixed(tol.max_torque_ratio_rel * 100, 0) + " % of the baseline"
                                   : fixed(tol.max_torque_ratio_abs, 3) + " x nominal floor";
      add("max_torque_ratio",
          "max_torque_ratio: " + fixed(now, 3) + joint(metric(report, "worst_torque_joint")) +
              ", baseline " + fixed(base, 3) + joint(metric(entry, "worst_torque_joint")) +
              ": grew by " + fixed(base > 0 ? (now - base) / base * 100 : 0, 1) +
              " %, more than the " + fixed(allowed, 3) + " allowed by the " + rule);
    }
  }
  return found;
}

std::string baselineText(const Baseline& b) {
  const json j = {{"format", 1},
                  {"tolerances",
                   {{"min_zmp_margin_rel", b.tolerances.min_zmp_margin_rel},
                    {"min_zmp_margin_abs_m", b.tolerances.min_zmp_margin_abs_m},
                    {"max_torque_ratio_rel", b.tolerances.max_torque_ratio_rel},
                    {"max_torque_ratio_abs", b.tolerances.max_torque_ratio_abs}}},
                  {"scenarios", b.scenarios}};
  return j.dump(2) + "\n";
}

}  // namespace rh1
