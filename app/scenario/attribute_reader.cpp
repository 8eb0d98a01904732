#include "app/scenario/attribute_reader.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "app/core/errors.hpp"

namespace rh1 {

void AttributeReader::fail(const std::string& message) const {
  throw InputError(fileLine(file_, element_->GetLineNum()),
                   std::string("<") + element_->Name() + "> " + message);
}

bool AttributeReader::has(const char* name) const {
  return element_->Attribute(name) != nullptr;
}

std::optional<std::string> AttributeReader::text(const char* name) {
  used_.insert(name);
  const char* value = element_->Attribute(name);
  if (!value) return std::nullopt;
  return std::string(value);
}

void AttributeReader::require(const char* name) const {
  if (!has(name)) fail(std::string("is missing the required attribute '") + name + "'");
}

std::string AttributeReader::requiredText(const char* name) {
  require(name);
  return *text(name);
}

std::string AttributeReader::choice(const char* name, const std::set<std::string>& allowed,
                                    const std::string& fallback) {
  auto value = text(name);
  if (!value) return fallback;
  if (!allowed.count(*value)) {
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : "|") + a;
    fail(std::string("attribute '") + name + "': '" + *value + "' is not one of " + list);
  }
  return *value;
}

std::optional<double> AttributeReader::number(const char* name, double lo, double hi) {
  auto value = text(name);
  if (!value) return std::nullopt;
  return parseNumber(name, *value, lo, hi);
}

double AttributeReader::number(const char* name, double lo, double hi, double fallback) {
  return number(name, lo, hi).value_or(fallback);
}

double AttributeReader::requiredNumber(const char* name, double lo, double hi) {
  require(name);
  return *number(name, lo, hi);
}

int AttributeReader::requiredInteger(const char* name, int lo, int hi) {
  require(name);
  return *integer(name, lo, hi);
}

Vec3 AttributeReader::requiredVector3(const char* name, double lo, double hi) {
  require(name);
  return vector3(name, lo, hi, Vec3{});
}

std::optional<int> AttributeReader::integer(const char* name, int lo, int hi) {
  auto value = text(name);
  if (!value) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(value->c_str(), &end, 10);
  if (value->empty() || *end != '\0' || errno == ERANGE)
    fail(std::string("attribute '") + name + "': expected an integer, got '" + *value + "'");
  if (v < lo || v > hi)
    fail(std::string("attribute '") + name + "' = " + *value + " is out of range [" +
         std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return static_cast<int>(v);
}

std::vector<double> AttributeReader::numbers(const char* name, double lo, double hi) {
  std::vector<double> out;
  auto value = text(name);
  if (!value) return out;
  std::istringstream in(*value);
  std::string token;
  while (in >> token) out.push_back(parseNumber(name, token, lo, hi));
  return out;
}

Vec3 AttributeReader::vector3(const char* name, double lo, double hi, const Vec3& fallback) {
  auto value = text(name);
  if (!value) return fallback;
  std::istringstream in(*value);
  Vec3 out{};
  std::string token;
  int n = 0;
  while (in >> token) {
    if (n == 3) fail(std::string("attribute '") + name + "': expected 3 numbers, got more");
    out[n++] = parseNumber(name, token, lo, hi);
  }
  if (n != 3)
    fail(std::string("attribute '") + name + "': expected 3 numbers, got '" + *value + "'");
  return out;
}

std::set<std::string> AttributeReader::given() const {
  std::set<std::string> out;
  for (const auto* a = element_->FirstAttribute(); a; a = a->Next()) out.insert(a->Name());
  return out;
}

void AttributeReader::rejectUnknown() const {
  for (const auto* a = element_->FirstAttribute(); a; a = a->Next()) {
    if (!used_.count(a->Name())) fail(std::string("has an unknown attribute '") + a->Name() + "'");
  }
}

double AttributeReader::parseNumber(const char* name, const std::string& s, double lo,
                                    double hi) const {
  char* end = nullptr;
  double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0')
    fail(std::string("attribute '") + name + "': expected a number, got '" + s + "'");
  if (!std::isfinite(v))
    fail(std::string("attribute '") + name + "': '" + s + "' is not a finite number");
  // a stream, not to_string: the bounds print short ("1000", not "1000.000000")
  if (v < lo || v > hi) {
    std::ostringstream msg;
    msg << "attribute '" << name << "' = " << s << " is out of range [" << lo << ", " << hi << "]";
    const auto note = range_notes_.find(name);
    if (note != range_notes_.end()) msg << ": " << note->second;
    fail(msg.str());
  }
  return v;
}

}  // namespace rh1
