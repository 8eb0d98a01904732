// Issue "a gait that fits itself", item 2: every expect="pass" scenario of the suite, copied
// with every <gait>/<walk> attribute that format v1 does not define removed (toe-off, ZMP
// point, leans, vertical share, COM lag, clearances, shaping="off"), passes every criterion
// with the planner's own shaping. The few the planner does not fit yet are listed, and must
// still fail stripped: when one starts to pass, the test says so, and its tuning should go.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "app/scenario/scenario_parser.hpp"
#include "app/sim/simulation.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;

// format v1's own attributes (DESIGN.md): the rest is shaping
const std::set<std::string> kV1Gait = {"step_time", "double_support", "com_height",
                                       "swing_height", "preview"};
const std::set<std::string> kV1Walk = {"terrain", "first"};

// not fitted by the shaping yet (README, gait shaping): what binds, stripped, in the note.
// Empty since the rescue's constrained search (ramp_up_10deg stripped: 1.061 -> 0.988 x).
const std::set<std::string> kNotYetShaped = {};

std::vector<std::string> passingScenarios() {
  std::vector<std::string> out;
  const fs::path root = fs::path(RH1_SOURCE_DIR) / "scenarios";
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".xml") continue;
    tinyxml2::XMLDocument doc;
    if (doc.LoadFile(e.path().c_str()) != tinyxml2::XML_SUCCESS) continue;
    const char* expect = doc.RootElement()->Attribute("expect");
    if (expect && std::string(expect) == "pass") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void keepOnly(tinyxml2::XMLElement* e, const std::set<std::string>& keep) {
  if (!e) return;
  std::vector<std::string> drop;
  for (const auto* a = e->FirstAttribute(); a; a = a->Next())
    if (!keep.count(a->Name())) drop.push_back(a->Name());
  for (const std::string& name : drop) e->DeleteAttribute(name.c_str());
}

// the stripped copy, beside the test's temp files, its model path made absolute
std::string strippedCopy(const std::string& file) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.LoadFile(file.c_str()), tinyxml2::XML_SUCCESS);
  tinyxml2::XMLElement* root = doc.RootElement();
  keepOnly(root->FirstChildElement("gait"), kV1Gait);
  keepOnly(root->FirstChildElement("walk"), kV1Walk);
  if (tinyxml2::XMLElement* robot = root->FirstChildElement("robot")) {
    const fs::path model = fs::path(file).parent_path() / robot->Attribute("model");
    robot->SetAttribute("model", fs::absolute(model).string().c_str());
  }
  const std::string out = ::testing::TempDir() + "stripped_" + fs::path(file).filename().string();
  EXPECT_EQ(doc.SaveFile(out.c_str()), tinyxml2::XML_SUCCESS);
  return out;
}

class StrippedSuite : public ::testing::TestWithParam<std::string> {};

TEST_P(StrippedSuite, PassesWithTheGaitOfFormatV1Alone) {
  const Scenario s = parseScenarioFile(strippedCopy(GetParam()));
  ASSERT_TRUE(s.gait.shaping_auto);
  const RunResult r = runScenario(s, {});
  std::string failures;
  for (const Failure& f : r.failures) failures += std::string(criterionName(f.criterion)) + " (" + f.detail + "); ";
  if (kNotYetShaped.count(s.name))
    EXPECT_FALSE(r.passed) << s.name << " now passes with v1's gait alone: drop its tuning and "
                           << "take it off kNotYetShaped";
  else
    EXPECT_TRUE(r.passed) << s.name << ": " << failures;
}

INSTANTIATE_TEST_SUITE_P(Scenarios, StrippedSuite, ::testing::ValuesIn(passingScenarios()),
                         [](const ::testing::TestParamInfo<std::string>& file) {
                           std::string name = fs::path(file.param).stem().string();
                           for (char& c : name)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return name;
                         });

}  // namespace
}  // namespace rh1
