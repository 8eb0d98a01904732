#include "app/sweep/sweep.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <sstream>

#include "app/core/errors.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using tinyxml2::XMLElement;

constexpr size_t kMaxValues = 1000000;

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(s);
  while (std::getline(in, part, sep)) parts.push_back(part);
  if (!s.empty() && s.back() == sep) parts.emplace_back();
  return parts;
}

// A plain decimal ("-0.05", "1", ".5") as an integer count of 10^-decimals, or false.
bool scaledDecimal(const std::string& text, int decimals, long long* out) {
  static const std::regex kDecimal(R"(^([+-]?)(\d*)(?:\.(\d*))?$)");
  std::smatch m;
  if (!std::regex_match(text, m, kDecimal) || (m[2].length() == 0 && m[3].length() == 0))
    return false;
  std::string fraction = m[3].str();
  if (static_cast<int>(fraction.size()) > decimals) return false;
  fraction.append(static_cast<size_t>(decimals) - fraction.size(), '0');
  const std::string digits = m[2].str() + fraction;
  if (digits.size() > 17) return false;
  long long v = digits.empty() ? 0 : std::stoll(digits);
  *out = m[1].str() == "-" ? -v : v;
  return true;
}

int fractionDigits(const std::string& text) {
  const size_t dot = text.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(text.size() - dot - 1);
}

// `v` * 10^-decimals as the shortest decimal text: 75, 2 -> "0.75"; 100, 2 -> "1".
std::string decimalText(long long v, int decimals) {
  const bool negative = v < 0;
  std::string digits = std::to_string(negative ? -v : v);
  if (decimals > 0) {
    if (static_cast<int>(digits.size()) <= decimals)
      digits.insert(0, static_cast<size_t>(decimals) - digits.size() + 1, '0');
    digits.insert(digits.size() - static_cast<size_t>(decimals), ".");
    while (digits.back() == '0') digits.pop_back();
    if (digits.back() == '.') digits.pop_back();
  }
  return (negative && digits != "0" ? "-" : "") + digits;
}

double parseNumber(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    throw InputError("", what + ": '" + text + "' is not a number");
  return v;
}

// One CSV field: quoted when needed; line breaks become spaces so that a row is one line.
std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string quoted = "\"";
  for (char c : s) {
    if (c == '"')
      quoted += "\"\"";
    else
      quoted += c == '\n' || c == '\r' ? ' ' : c;
  }
  return quoted + "\"";
}

std::string csvNumber(const json& object, const char* key) {
  if (!object.is_object() || !object.contains(key) || !object[key].is_number()) return "";
  return object[key].dump();  // shortest text that reads back to the same double
}

std::string csvBool(const json& object, const char* key) {
  if (!object.is_object() || !object.contains(key) || !object[key].is_boolean()) return "";
  return object[key].get<bool>() ? "1" : "0";
}

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::kAsExpected:
      return "as_expected";
    case Outcome::kNotAsExpected:
      return "not_as_expected";
    case Outcome::kBadInput:
      return "bad_input";
    case Outcome::kError:
      break;
  }
  return "error";
}

}  // namespace

std::vector<std::string> rangeValues(const std::string& lo, const std::string& hi,
                                     const std::string& step) {
  const std::string what = "range " + lo + ":" + hi + ":" + step;
  const double lo_v = parseNumber(lo, what), hi_v = parseNumber(hi, what),
               step_v = parseNumber(step, what);
  if (step_v <= 0) throw InputError("", what + ": the step must be positive");
  if (lo_v > hi_v) throw InputError("", what + ": the start is above the end");
  if ((hi_v - lo_v) / step_v + 1 > static_cast<double>(kMaxValues))
    throw InputError("", what + ": more than a million values");

  // plain decimals: exact integer arithmetic in units of the finest decimal place
  const int decimals = std::max({fractionDigits(lo), fractionDigits(hi), fractionDigits(step)});
  long long lo_i = 0, hi_i = 0, step_i = 0;
  std::vector<std::string> values;
  if (decimals <= 12 && scaledDecimal(lo, decimals, &lo_i) && scaledDecimal(hi, decimals, &hi_i) &&
      scaledDecimal(step, decimals, &step_i) && step_i > 0) {
    for (long long v = lo_i; v <= hi_i; v += step_i) values.push_back(decimalText(v, decimals));
    return values;
  }
  // other notations (1e-3): counted in steps, each value computed from its index
  const long long count = static_cast<long long>(std::floor((hi_v - lo_v) / step_v + 1e-9)) + 1;
  for (long long i = 0; i < count; ++i) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.12g", lo_v + static_cast<double>(i) * step_v);
    values.push_back(text);
  }
  return values;
}

SweepParam parseSweepParam(const std::string& option) {
  const size_t eq = option.find('=');
  const std::string where = "--param " + option;
  if (eq == std::string::npos || eq == 0 || eq + 1 == option.size())
    throw InputError("", where + ": expected PATH=LO:HI:STEP, PATH=V1,V2,... or PATH=V");
  SweepParam p;
  p.path = option.substr(0, eq);
  const std::string spec = option.substr(eq + 1);
  const std::vector<std::string> parts = split(p.path, '.');
  if (parts.size() < 2 ||
      std::any_of(parts.begin(), parts.end(), [](const std::string& s) { return s.empty(); }))
    throw InputError("", where + ": PATH must be element.attribute, e.g. gait.step_time");
  try {
    if (spec.find(':') != std::string::npos) {
      const std::vector<std::string> range = split(spec, ':');
      if (range.size() != 3) throw InputError("", "a range is LO:HI:STEP");
      p.values = rangeValues(range[0], range[1], range[2]);
    } else {
      p.values = split(spec, ',');
    }
  } catch (const InputError& e) {
    throw InputError("", where + ": " + e.message());
  }
  for (const auto& v : p.values)
    if (v.empty()) throw InputError("", where + ": empty value");
  return p;
}

size_t gridSize(const std::vector<SweepParam>& params, size_t limit) {
  size_t n = 1;
  for (const auto& p : params) {
    if (p.values.empty()) return 0;
    if (n > limit / p.values.size())
      throw InputError("", "the grid has more than " + std::to_string(limit) + " variants");
    n *= p.values.size();
  }
  return n;
}

std::vector<std::string> gridPoint(const std::vector<SweepParam>& params, size_t index) {
  std::vector<std::string> values(params.size());
  for (size_t i = params.size(); i-- > 0;) {
    values[i] = params[i].values[index % params[i].values.size()];
    index /= params[i].values.size();
  }
  return values;
}

XMLElement* loadVariantDocument(tinyxml2::XMLDocument& doc, const std::string& file,
                                const std::string& variant_name) {
  if (doc.LoadFile(file.c_str()) != tinyxml2::XML_SUCCESS)
    throw InputError(fileLine(file, doc.ErrorLineNum()), "cannot read the scenario XML");
  XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "scenario")
    throw InputError(file, "the root element must be <scenario>");

  // the variant is written elsewhere: its name and model path must not depend on that
  root->SetAttribute("name", variant_name.c_str());
  if (XMLElement* robot = root->FirstChildElement("robot")) {
    if (const char* model = robot->Attribute("model")) {
      fs::path p(model);
      if (!p.is_absolute())
        robot->SetAttribute(
            "model", fs::absolute(fs::path(file).parent_path() / p).lexically_normal().c_str());
    }
  }
  return root;
}

std::string variantXml(const std::string& file, const std::vector<SweepParam>& params,
                       const std::vector<std::string>& values, const std::string& variant_name) {
  tinyxml2::XMLDocument doc;
  XMLElement* root = loadVariantDocument(doc, file, variant_name);

  for (size_t i = 0; i < params.size(); ++i) {
    std::vector<std::string> parts = split(params[i].path, '.');
    const std::string attribute = parts.back();
    parts.pop_back();
    if (parts.front() == "scenario") parts.erase(parts.begin());

    // every element along the path
    std::vector<XMLElement*> matches = {root};
    std::string so_far = "<scenario>";
    for (const auto& name : parts) {
      std::vector<XMLElement*> next;
      for (XMLElement* e : matches)
        for (XMLElement* c = e->FirstChildElement(name.c_str()); c;
             c = c->NextSiblingElement(name.c_str()))
          next.push_back(c);
      so_far += "<" + name + ">";
      // optional settings with defaults may be absent: create them
      static const char* const kCreatable[] = {"gait", "criteria", "video"};
      if (next.empty() && matches.size() == 1 && matches[0] == root &&
          std::find(std::begin(kCreatable), std::end(kCreatable), name) != std::end(kCreatable)) {
        next.push_back(root->InsertNewChildElement(name.c_str()));
      }
      if (next.empty()) {
        throw InputError(
            file, "--param " + params[i].path + ": no element " + so_far + " in the scenario");
      }
      matches = next;
    }
    for (XMLElement* e : matches) e->SetAttribute(attribute.c_str(), values[i].c_str());
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

std::string sweepCsvHeader(const std::vector<SweepParam>& params) {
  std::string header = "variant";
  for (const auto& p : params) header += "," + csvField(p.path);
  header +=
      ",outcome,passed,verdict_ok,min_zmp_margin,zmp_margin_p01,max_torque_ratio,"
      "worst_torque_joint,max_speed_ratio,max_joint_limit_excess_deg,mean_speed_kmh,"
      "final_error,fell,realtime_factor,failed_criteria,error\n";
  return header;
}

std::string sweepCsvRow(const std::string& variant, const std::vector<std::string>& values,
                        const ScenarioResult& r) {
  static const json kNone = json::object();
  const json& report = r.report.is_object() ? r.report : kNone;
  const json& m = report.contains("metrics") ? report["metrics"] : kNone;
  std::string failed;
  if (report.contains("failures") && report["failures"].is_array())
    for (const auto& f : report["failures"])
      failed += (failed.empty() ? "" : ";") + f.value("criterion", std::string("?"));
  std::string row = csvField(variant);
  for (const auto& v : values) row += "," + csvField(v);
  row += std::string(",") + outcomeName(r.outcome) + "," + csvBool(report, "passed") + "," +
         csvBool(report, "verdict_ok") + "," + csvNumber(m, "min_zmp_margin") + "," +
         csvNumber(m, "zmp_margin_p01") + "," + csvNumber(m, "max_torque_ratio") + "," +
         csvField(m.is_object() && m.contains("worst_torque_joint") &&
                          m["worst_torque_joint"].is_string()
                      ? m["worst_torque_joint"].get<std::string>()
                      : "") +
         "," + csvNumber(m, "max_speed_ratio") + "," + csvNumber(m, "max_joint_limit_excess_deg") +
         "," + csvNumber(m, "mean_speed_kmh") + "," + csvNumber(m, "final_error") + "," +
         csvBool(m, "fell") + "," + csvNumber(m, "realtime_factor") + "," + csvField(failed) + "," +
         csvField(r.error) + "\n";
  return row;
}

std::string mergeSweepCsv(const std::vector<std::string>& paths) {
  std::string header;
  std::map<std::string, std::string> rows;  // variant -> line; variant names sort by index
  std::map<std::string, std::string> source;
  for (const auto& path : paths) {
    std::ifstream in(path);
    if (!in) throw InputError(path, "cannot read the CSV");
    std::string line;
    if (!std::getline(in, line)) throw InputError(path, "empty CSV (no header)");
    if (header.empty()) header = line;
    if (line != header)
      throw InputError(path, "its header differs from " + paths.front() + "'s (another sweep?)");
    while (std::getline(in, line)) {
      if (line.empty()) continue;
      const std::string variant = line.substr(0, line.find(','));
      if (!source.emplace(variant, path).second) {
        throw InputError(path, "variant '" + variant + "' is also in " + source[variant] +
                                   " (do the shards overlap?)");
      }
      rows[variant] = line;
    }
  }
  std::string out = header + "\n";
  for (const auto& [variant, line] : rows) out += line + "\n";
  return out;
}

}  // namespace rh1
