#include "app/suite_report/junit.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <utility>

#include "app/core/errors.hpp"

namespace rh1 {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

std::string seconds(double t) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3f", t);
  return text;
}

bool allowedCodePoint(unsigned long c) {
  return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) ||
         (c >= 0xE000 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0x10FFFF);
}

// <testsuites><testsuite> with the totals of its testcases
struct Totals {
  int tests = 0, failures = 0, errors = 0, skipped = 0;
  double time = 0;
};

void setTotals(XMLElement* e, const std::string& name, const Totals& t) {
  e->SetAttribute("name", xmlSafe(name).c_str());
  e->SetAttribute("tests", t.tests);
  e->SetAttribute("failures", t.failures);
  e->SetAttribute("errors", t.errors);
  e->SetAttribute("skipped", t.skipped);
  e->SetAttribute("time", seconds(t.time).c_str());
}

XMLElement* suiteSkeleton(XMLDocument& doc, XMLElement** suites) {
  doc.InsertEndChild(doc.NewDeclaration("xml version=\"1.0\" encoding=\"UTF-8\""));
  *suites = doc.NewElement("testsuites");
  doc.InsertEndChild(*suites);
  XMLElement* suite = doc.NewElement("testsuite");
  (*suites)->InsertEndChild(suite);
  return suite;
}

std::string print(const XMLDocument& doc) {
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

void addText(XMLDocument& doc, XMLElement* parent, const char* tag, const std::string& text,
             const std::vector<std::pair<const char*, std::string>>& attributes = {}) {
  XMLElement* e = doc.NewElement(tag);
  for (const auto& [name, value] : attributes) e->SetAttribute(name, xmlSafe(value).c_str());
  if (!text.empty()) e->SetText(xmlSafe(text).c_str());
  parent->InsertEndChild(e);
}

void collectCases(XMLElement* e, std::vector<XMLElement*>& cases) {
  for (XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    const std::string tag = c->Name();
    if (tag == "testcase")
      cases.push_back(c);
    else if (tag == "testsuite" || tag == "testsuites")
      collectCases(c, cases);
  }
}

}  // namespace

std::string xmlSafe(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const size_t n = text.size();
  for (size_t i = 0; i < n;) {
    // decode one UTF-8 sequence
    const unsigned char b = s[i];
    size_t len = b < 0x80           ? 1
                 : (b >> 5) == 0x6  ? 2
                 : (b >> 4) == 0xE  ? 3
                 : (b >> 3) == 0x1E ? 4
                                    : 0;
    unsigned long c = len == 1 ? b : len == 2 ? (b & 0x1F) : len == 3 ? (b & 0x0F) : (b & 0x07);
    bool ok = len > 0 && i + len <= n;
    for (size_t k = 1; ok && k < len; ++k) {
      if ((s[i + k] & 0xC0) != 0x80) ok = false;
      c = (c << 6) | (s[i + k] & 0x3F);
    }
    // no overlong forms, no surrogates, only characters XML allows
    static const unsigned long kMin[] = {0, 0, 0x80, 0x800, 0x10000};
    ok = ok && c >= kMin[len] && allowedCodePoint(c);
    if (ok) {
      out.append(text, i, len);
      i += len;
    } else {
      out.push_back('?');
      i += 1;
    }
  }
  return out;
}

std::string junitXml(const std::string& suite_name, const std::vector<JunitCase>& cases) {
  XMLDocument doc;
  XMLElement* suites = nullptr;
  XMLElement* suite = suiteSkeleton(doc, &suites);
  Totals totals;
  for (const auto& c : cases) {
    XMLElement* e = doc.NewElement("testcase");
    e->SetAttribute("classname", xmlSafe(c.classname).c_str());
    e->SetAttribute("name", xmlSafe(c.name).c_str());
    e->SetAttribute("time", seconds(c.time_s).c_str());
    suite->InsertEndChild(e);
    if (c.failed || c.error) {
      addText(doc, e, c.error ? "error" : "failure", c.text,
              {{"message", c.message}, {"type", c.type}});
    }
    if (!c.system_out.empty()) addText(doc, e, "system-out", c.system_out);
    if (!c.system_err.empty()) addText(doc, e, "system-err", c.system_err);
    ++totals.tests;
    totals.failures += c.failed && !c.error;
    totals.errors += c.error;
    totals.time += c.time_s;
  }
  setTotals(suites, suite_name, totals);
  setTotals(suite, suite_name, totals);
  return print(doc);
}

std::string mergeJunitFiles(const std::vector<std::string>& paths, const std::string& suite_name) {
  // read every input, keep its testcases
  std::vector<std::unique_ptr<XMLDocument>> inputs;
  std::vector<std::pair<std::pair<std::string, std::string>, XMLElement*>> cases;
  std::map<std::pair<std::string, std::string>, std::string> source;
  for (const auto& path : paths) {
    inputs.push_back(std::make_unique<XMLDocument>());
    XMLDocument& in = *inputs.back();
    if (in.LoadFile(path.c_str()) != tinyxml2::XML_SUCCESS) {
      throw InputError(fileLine(path, in.ErrorLineNum()),
                       std::string("not a readable XML file (") + in.ErrorName() + ")");
    }
    XMLElement* root = in.RootElement();
    const std::string tag = root ? root->Name() : "";
    if (tag != "testsuites" && tag != "testsuite")
      throw InputError(path, "not a JUnit file (root must be <testsuites> or <testsuite>)");
    std::vector<XMLElement*> found;
    collectCases(root, found);
    for (XMLElement* c : found) {
      std::pair<std::string, std::string> id{
          c->Attribute("classname") ? c->Attribute("classname") : "",
          c->Attribute("name") ? c->Attribute("name") : ""};
      auto [pos, inserted] = source.emplace(id, path);
      if (!inserted) {
        throw InputError(path, "testcase '" + id.first + "." + id.second + "' is also in " +
                                   pos->second + " (do the shards overlap?)");
      }
      cases.emplace_back(id, c);
    }
  }
  std::sort(cases.begin(), cases.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });

  // one suite, totals recounted
  XMLDocument doc;
  XMLElement* suites = nullptr;
  XMLElement* suite = suiteSkeleton(doc, &suites);
  Totals totals;
  for (const auto& [id, c] : cases) {
    suite->InsertEndChild(c->DeepClone(&doc));
    ++totals.tests;
    const bool error = c->FirstChildElement("error") != nullptr;
    totals.errors += error;
    totals.failures += !error && c->FirstChildElement("failure") != nullptr;
    totals.skipped += c->FirstChildElement("skipped") != nullptr;
    totals.time += c->DoubleAttribute("time", 0);
  }
  setTotals(suites, suite_name, totals);
  setTotals(suite, suite_name, totals);
  return print(doc);
}

}  // namespace rh1
