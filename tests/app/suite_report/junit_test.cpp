// The suite's JUnit file is well-formed (parsed back with tinyxml2), has one testcase per
// scenario, and a failure lists every failed criterion with value, limit and time.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "app/core/errors.hpp"
#include "app/suite_report/junit.hpp"
#include "tests/app/suite/suite_test_util.hpp"

namespace rh1 {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using namespace rh1::testing;

std::vector<const tinyxml2::XMLElement*> testcases(const tinyxml2::XMLDocument& doc) {
  std::vector<const tinyxml2::XMLElement*> cases;
  const auto* suite = doc.RootElement()->FirstChildElement("testsuite");
  for (const auto* c = suite->FirstChildElement("testcase"); c;
       c = c->NextSiblingElement("testcase"))
    cases.push_back(c);
  return cases;
}

TEST(Junit, SuiteFileIsWellFormedWithOneTestcasePerScenario) {
  TempDir temp("rh1-junit-");
  const fs::path dir = fs::path(temp.path()) / "scenarios";
  writeFile(dir / "stand_ok.xml", standScenario("stand_ok"));
  // expected to pass, cannot: the failure must name the criteria with value, limit, time
  writeFile(dir / "strict" / "too_strict.xml",
            standScenario("too_strict", 1.0, "min_zmp_margin=\"0.5\" max_torque_ratio=\"0.05\""));
  writeFile(dir / "broken.xml",
            "<scenario name=\"broken\" duration=\"1\" version=\"1\" colour=\"red\"/>\n");
  // not scenarios: skipped
  writeFile(dir / "baseline.json", "{}");
  writeFile(dir / "model.xml", "<mujoco model=\"x\"/>\n");
  const fs::path junit = fs::path(temp.path()) / "out" / "junit.xml";
  fs::create_directories(junit.parent_path());

  const BenchRun run =
      runBench({"suite", dir.string(), "-j", "2", "--junit", junit.string()}, temp.path());
  EXPECT_EQ(run.code, 2) << run.out << run.err;  // the worst: a file the bench rejects
  EXPECT_THAT(run.out, HasSubstr("suite: 3 scenarios: 1 ok, 2 failed"));

  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(junit.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  EXPECT_STREQ(doc.RootElement()->Name(), "testsuites");
  const auto cases = testcases(doc);
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(doc.RootElement()->IntAttribute("tests"), 3);
  EXPECT_EQ(doc.RootElement()->IntAttribute("failures"), 1);
  EXPECT_EQ(doc.RootElement()->IntAttribute("errors"), 1);

  std::map<std::string, const tinyxml2::XMLElement*> by_name;
  for (const auto* c : cases) {
    ASSERT_NE(c->Attribute("classname"), nullptr);
    ASSERT_NE(c->Attribute("time"), nullptr);
    by_name[c->Attribute("name")] = c;
  }
  EXPECT_STREQ(by_name.at("stand_ok")->Attribute("classname"), "scenarios");
  EXPECT_EQ(by_name.at("stand_ok")->FirstChildElement("failure"), nullptr);
  EXPECT_STREQ(by_name.at("too_strict")->Attribute("classname"), "scenarios.strict");

  const auto* failure = by_name.at("too_strict")->FirstChildElement("failure");
  ASSERT_NE(failure, nullptr);
  const std::string message = failure->Attribute("message");
  EXPECT_THAT(message, HasSubstr("zmp_margin: value "));
  EXPECT_THAT(message, HasSubstr("limit 0.5, at t="));
  EXPECT_THAT(message, HasSubstr("torque: value "));
  EXPECT_THAT(message, HasSubstr("limit 0.05, at t="));
  const auto* out = by_name.at("too_strict")->FirstChildElement("system-out");
  ASSERT_NE(out, nullptr);
  EXPECT_THAT(out->GetText(), HasSubstr("min ZMP margin"));

  const auto* error = by_name.at("broken")->FirstChildElement("error");
  ASSERT_NE(error, nullptr);
  EXPECT_STREQ(error->Attribute("type"), "bad_input");
  EXPECT_THAT(error->Attribute("message"), HasSubstr("colour"));
}

TEST(Junit, EscapesMarkupAndStripsWhatXmlCannotHold) {
  JunitCase c;
  c.classname = "s";
  c.name = "a<b>&\"c\"";
  c.error = true;
  c.type = "crash";
  c.message = "torso tilt > 45 deg & \x1b[K\x01 gone";
  c.text = std::string("bad utf-8: \xff\xfe ok: \xc3\xa9");
  const std::string xml = junitXml("suite", {c});
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(xml.c_str()), tinyxml2::XML_SUCCESS) << xml;
  const auto* tc = testcases(doc).at(0);
  EXPECT_STREQ(tc->Attribute("name"), "a<b>&\"c\"");
  EXPECT_STREQ(tc->FirstChildElement("error")->Attribute("message"),
               "torso tilt > 45 deg & ?[K? gone");
  EXPECT_STREQ(tc->FirstChildElement("error")->GetText(), "bad utf-8: ?? ok: \xc3\xa9");
  EXPECT_THAT(xml, Not(HasSubstr("\x1b")));
}

TEST(Junit, MergeCombinesShardsAndRejectsOverlap) {
  TempDir temp("rh1-merge-");
  auto caseNamed = [](const std::string& name, bool failed) {
    JunitCase c;
    c.classname = "scenarios";
    c.name = name;
    c.time_s = 1.5;
    c.failed = failed;
    c.message = failed ? "torque: value 2, limit 1, at t=0.1 s" : "";
    return c;
  };
  const fs::path a = fs::path(temp.path()) / "a.xml", b = fs::path(temp.path()) / "b.xml",
                 c = fs::path(temp.path()) / "c.xml";
  writeFile(a, junitXml("scenarios", {caseNamed("s3", false), caseNamed("s1", true)}));
  writeFile(b, junitXml("scenarios", {caseNamed("s2", false)}));
  writeFile(c, junitXml("scenarios", {caseNamed("s2", false)}));

  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(mergeJunitFiles({a.string(), b.string()}, "scenarios").c_str()),
            tinyxml2::XML_SUCCESS);
  const auto cases = testcases(doc);
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_STREQ(cases[0]->Attribute("name"), "s1");
  EXPECT_STREQ(cases[2]->Attribute("name"), "s3");
  EXPECT_NE(cases[0]->FirstChildElement("failure"), nullptr);
  EXPECT_EQ(doc.RootElement()->IntAttribute("tests"), 3);
  EXPECT_EQ(doc.RootElement()->IntAttribute("failures"), 1);
  EXPECT_NEAR(doc.RootElement()->DoubleAttribute("time"), 4.5, 1e-9);

  try {
    mergeJunitFiles({a.string(), b.string(), c.string()}, "scenarios");
    ADD_FAILURE() << "overlapping shards were merged";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("s2"));
    EXPECT_THAT(e.what(), HasSubstr("overlap"));
  }
}

}  // namespace
}  // namespace rh1
