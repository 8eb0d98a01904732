// A suite run against its baseline: what a whole run and a shard may say about scenarios
// only one side knows, and what each refreshes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/suite_report/suite_baseline.hpp"

namespace rh1 {
namespace {

using nlohmann::json;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::SizeIs;

json report(double zmp) {
  return {{"expected", "pass"},
          {"passed", true},
          {"verdict_ok", true},
          {"metrics", {{"min_zmp_margin", zmp}, {"max_torque_ratio", 0.5}}}};
}

ScenarioResult result(const std::string& name, const json& report) {
  ScenarioResult r;
  r.job.name = name;
  r.job.key = name + ".xml";
  r.outcome = Outcome::kAsExpected;
  r.report = report;
  return r;
}

// "a" and "gone" in the baseline; the run has "a" (shrunk margin) and "new".
struct SuiteBaselineTest : ::testing::Test {
  Baseline baseline;
  std::vector<ScenarioResult> results{result("a", report(0.01)), result("new", report(0.05))};
  SuiteBaselineTest() {
    baseline.scenarios["a"] = baselineEntry(report(0.05), "a.xml");
    baseline.scenarios["gone"] = baselineEntry(report(0.05), "gone.xml");
  }
};

TEST_F(SuiteBaselineTest, WholeRunNotesBothSidesAndFindsTheRegression) {
  const BaselineComparison c =
      compareWithBaseline(baseline, "b.json", results, std::set<std::string>{"a", "new"});
  ASSERT_THAT(c.regressions, SizeIs(2));
  EXPECT_THAT(c.regressions[0], SizeIs(1));
  EXPECT_THAT(c.regressions[1], IsEmpty());
  ASSERT_THAT(c.notes, SizeIs(2));
  EXPECT_THAT(c.notes[0], HasSubstr("new (new.xml) is not in the baseline b.json"));
  EXPECT_THAT(c.notes[1], HasSubstr("gone is in the baseline but not in the suite"));
}

TEST_F(SuiteBaselineTest, ShardCannotTellWhatIsGone) {
  const BaselineComparison c = compareWithBaseline(baseline, "b.json", results, std::nullopt);
  ASSERT_THAT(c.notes, SizeIs(1));
  EXPECT_THAT(c.notes[0], HasSubstr("new (new.xml)"));
}

TEST_F(SuiteBaselineTest, WholeRunDropsWhatIsGoneAShardKeepsIt) {
  Baseline shard = baseline;
  refreshBaseline(shard, results, std::nullopt);
  std::vector<std::string> names;
  for (const auto& [name, entry] : shard.scenarios.items()) names.push_back(name);
  EXPECT_THAT(names, ElementsAre("a", "gone", "new"));

  refreshBaseline(baseline, results, std::set<std::string>{"a", "new"});
  names.clear();
  for (const auto& [name, entry] : baseline.scenarios.items()) names.push_back(name);
  EXPECT_THAT(names, ElementsAre("a", "new"));
  EXPECT_EQ(baseline.scenarios["a"], baselineEntry(report(0.01), "a.xml"));
}

}  // namespace
}  // namespace rh1
