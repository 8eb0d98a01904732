// Reading one scenario element's attributes: types and ranges checked, every error thrown as
// an InputError at the element's line, and the attributes not asked for reported as unknown
// (a typo in a file is an error, not a silent default).
#pragma once

#include <tinyxml2.h>

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "app/scenario/scenario.hpp"

namespace rh1 {

class AttributeReader {
 public:
  // `file` names the scenario in messages; both must outlive the reader.
  AttributeReader(const tinyxml2::XMLElement* element, const std::string& file)
      : element_(element), file_(file) {}

  // "FILE:LINE: <element> " + message
  [[noreturn]] void fail(const std::string& message) const;

  // whether the element writes `name` (does not count as reading it)
  bool has(const char* name) const;

  std::optional<std::string> text(const char* name);
  std::string requiredText(const char* name);
  // one of `allowed`, or `fallback` when absent
  std::string choice(const char* name, const std::set<std::string>& allowed,
                     const std::string& fallback);

  std::optional<double> number(const char* name, double lo, double hi);
  double number(const char* name, double lo, double hi, double fallback);
  double requiredNumber(const char* name, double lo, double hi);
  std::optional<int> integer(const char* name, int lo, int hi);
  int requiredInteger(const char* name, int lo, int hi);
  // three numbers separated by spaces, each in [lo, hi]
  Vec3 vector3(const char* name, double lo, double hi, const Vec3& fallback);
  Vec3 requiredVector3(const char* name, double lo, double hi);
  // any count of numbers separated by spaces, each in [lo, hi]; empty when absent
  std::vector<double> numbers(const char* name, double lo, double hi);

  // Added to the message when `name` is out of range: what the number is, for a slip a
  // reader is likely to make (a negative ly for a step to the right). Call before reading it.
  void explainRange(const char* name, const std::string& why) { range_notes_[name] = why; }

  // the attributes the element writes out
  std::set<std::string> given() const;

  // Call after reading: any attribute not asked for is an error (catches typos).
  void rejectUnknown() const;

 private:
  // fails unless the element writes `name`
  void require(const char* name) const;
  double parseNumber(const char* name, const std::string& s, double lo, double hi) const;

  const tinyxml2::XMLElement* element_;
  const std::string& file_;
  std::set<std::string> used_;
  std::map<std::string, std::string> range_notes_;
};

}  // namespace rh1
