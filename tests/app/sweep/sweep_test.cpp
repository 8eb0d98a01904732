// Sweeps: exact inclusive ranges, element.attribute paths, and one CSV row per grid point.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include "app/core/errors.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/sweep/sweep.hpp"
#include "tests/app/suite/suite_test_util.hpp"

namespace rh1 {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;
using namespace rh1::testing;

std::vector<std::vector<std::string>> readCsv(const fs::path& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(readFile(path));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::istringstream l(line);
    for (std::string f; std::getline(l, f, ',');) fields.push_back(f);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

TEST(Sweep, RangesAreExactDecimalsWithoutDrift) {
  EXPECT_THAT(rangeValues("0.7", "1.0", "0.05"),
              ElementsAre("0.7", "0.75", "0.8", "0.85", "0.9", "0.95", "1"));
  EXPECT_THAT(rangeValues("0.10", "0.25", "0.05"), ElementsAre("0.1", "0.15", "0.2", "0.25"));
  EXPECT_THAT(rangeValues("-0.1", "0.1", "0.1"), ElementsAre("-0.1", "0", "0.1"));
  EXPECT_THAT(rangeValues("1", "2", "0.3"), ElementsAre("1", "1.3", "1.6", "1.9"));
  EXPECT_THAT(rangeValues("1e-3", "3e-3", "1e-3"), ElementsAre("0.001", "0.002", "0.003"));
  EXPECT_THAT(rangeValues("5", "5", "1"), ElementsAre("5"));
  // 0.1 + 0.1 + 0.1 > 0.3 in floating point: the count must still reach the end
  EXPECT_THAT(rangeValues("0", "0.3", "0.1"), ElementsAre("0", "0.1", "0.2", "0.3"));
  EXPECT_THROW(rangeValues("1", "0", "0.1"), InputError);
  EXPECT_THROW(rangeValues("0", "1", "0"), InputError);
  EXPECT_THROW(rangeValues("0", "x", "0.1"), InputError);
}

TEST(Sweep, ParamSpecsAndGridOrder) {
  const SweepParam a = parseSweepParam("gait.step_time=0.7:0.8:0.05");
  EXPECT_EQ(a.path, "gait.step_time");
  EXPECT_THAT(a.values, ElementsAre("0.7", "0.75", "0.8"));
  const SweepParam b = parseSweepParam("criteria.fall=forbid,allow");
  EXPECT_THAT(b.values, ElementsAre("forbid", "allow"));
  EXPECT_EQ(gridSize({a, b}), 6u);
  EXPECT_THAT(gridPoint({a, b}, 0), ElementsAre("0.7", "forbid"));
  EXPECT_THAT(gridPoint({a, b}, 1), ElementsAre("0.7", "allow"));
  EXPECT_THAT(gridPoint({a, b}, 5), ElementsAre("0.8", "allow"));
  for (const char* bad : {"gait", "gait.step_time", "=1", "step_time=1", "gait..x=1",
                          "gait.step_time=1:2", "gait.step_time=1,,2"})
    EXPECT_THROW(parseSweepParam(bad), InputError) << bad;
}

TEST(Sweep, WalkStepPathSetsEveryStepAndMissingElementsAreErrors) {
  TempDir temp("rh1-sweep-");
  const fs::path file = fs::path(temp.path()) / "w.xml";
  writeFile(file,
            "<scenario name=\"w\" duration=\"4\" version=\"1\">\n"
            "  <robot model=\"../model/rh1.xml\"/>\n"
            "  <walk>\n"
            "    <step lx=\"0.1\" ly=\"0.18\" repeat=\"2\"/>\n"
            "    <step lx=\"0\" ly=\"0.18\"/>\n"
            "  </walk>\n"
            "</scenario>\n");
  const std::vector<SweepParam> params = {parseSweepParam("walk.step.lx=0.15"),
                                          parseSweepParam("gait.step_time=0.9"),
                                          parseSweepParam("scenario.duration=6")};
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(variantXml(file.string(), params, {"0.15", "0.9", "6"}, "w_v0001").c_str()),
            tinyxml2::XML_SUCCESS);
  const auto* root = doc.RootElement();
  EXPECT_STREQ(root->Attribute("name"), "w_v0001");
  EXPECT_STREQ(root->Attribute("duration"), "6");
  EXPECT_STREQ(root->FirstChildElement("gait")->Attribute("step_time"), "0.9");  // created
  int steps = 0;
  for (const auto* s = root->FirstChildElement("walk")->FirstChildElement("step"); s;
       s = s->NextSiblingElement("step"), ++steps)
    EXPECT_STREQ(s->Attribute("lx"), "0.15");
  EXPECT_EQ(steps, 2);
  // the variant lives in another directory: its model path no longer depends on that
  EXPECT_EQ(std::string(root->FirstChildElement("robot")->Attribute("model")),
            (fs::path(temp.path()).parent_path() / "model" / "rh1.xml").string());

  try {
    variantXml(file.string(), {parseSweepParam("events.push.at=1")}, {"1"}, "w_v0");
    ADD_FAILURE() << "a path to no element was accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("--param events.push.at: no element <scenario><events>"));
  }
}

TEST(Sweep, UnknownPathOrAttributeIsBadInput) {
  TempDir temp("rh1-sweep-");
  const fs::path file = fs::path(temp.path()) / "s.xml";
  writeFile(file, standScenario("s"));
  const fs::path csv = fs::path(temp.path()) / "s.csv";
  BenchRun run = runBench(
      {"sweep", file.string(), "--param", "walk.step.lx=0.1:0.2:0.05", "--csv", csv.string()},
      temp.path());
  EXPECT_EQ(run.code, 2);
  EXPECT_THAT(run.err, HasSubstr("--param walk.step.lx: no element <scenario><walk>"));
  run = runBench({"sweep", file.string(), "--param", "gait.step_tme=0.8", "--csv", csv.string()},
                 temp.path());
  EXPECT_EQ(run.code, 2);
  EXPECT_THAT(run.err, HasSubstr("step_tme"));
  EXPECT_FALSE(fs::exists(csv));
}

TEST(Sweep, TwoParametersWriteOneRowPerGridPoint) {
  TempDir temp("rh1-sweep-");
  const fs::path file = fs::path(temp.path()) / "s.xml";
  writeFile(file, standScenario("s"));
  // standing needs ~0.18 x the knees' nominal torque: 0.1 fails, 0.2 and 0.3 pass
  const std::vector<std::string> grid = {"--param", "criteria.max_torque_ratio=0.1:0.3:0.1",
                                         "--param", "scenario.duration=0.8,1"};
  const fs::path csv = fs::path(temp.path()) / "sweep.csv";
  std::vector<std::string> args = {"sweep", file.string(), "-j", "2", "--csv", csv.string()};
  args.insert(args.end(), grid.begin(), grid.end());
  const BenchRun run = runBench(args, temp.path());
  ASSERT_EQ(run.code, 0) << run.out << run.err;
  EXPECT_THAT(run.out, HasSubstr("sweep: 6 of 6 variants: 4 passed, 2 failed, 0 errors"));

  const auto rows = readCsv(csv);
  ASSERT_EQ(rows.size(), 7u);  // header + 3 x 2
  EXPECT_THAT(std::vector<std::string>(rows[0].begin(), rows[0].begin() + 6),
              ElementsAre("variant", "criteria.max_torque_ratio", "scenario.duration", "outcome",
                          "passed", "verdict_ok"));
  for (const char* column :
       {"min_zmp_margin", "zmp_margin_p01", "max_torque_ratio", "worst_torque_joint",
        "max_speed_ratio", "max_joint_limit_excess_deg", "mean_speed_kmh", "final_error", "fell",
        "realtime_factor", "failed_criteria"})
    EXPECT_NE(std::find(rows[0].begin(), rows[0].end(), column), rows[0].end()) << column;
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"0.1", "0.8"}, {"0.1", "1"}, {"0.2", "0.8"}, {"0.2", "1"}, {"0.3", "0.8"}, {"0.3", "1"}};
  const size_t failed_col =
      std::find(rows[0].begin(), rows[0].end(), "failed_criteria") - rows[0].begin();
  for (size_t i = 0; i < expected.size(); ++i) {
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), rows[0].size());
    EXPECT_EQ(row[0], "s_v000" + std::to_string(i));
    EXPECT_EQ(row[1], expected[i].first);
    EXPECT_EQ(row[2], expected[i].second);
    EXPECT_EQ(row[3], i < 2 ? "not_as_expected" : "as_expected");
    EXPECT_EQ(row[4], i < 2 ? "0" : "1") << "variant " << i;
    EXPECT_EQ(row[failed_col], i < 2 ? "torque" : "");
  }

  // shards of the grid merge back into the same rows
  std::vector<std::string> merge = {"merge", "--csv",
                                    (fs::path(temp.path()) / "merged.csv").string()};
  for (int k = 1; k <= 2; ++k) {
    const fs::path part = fs::path(temp.path()) / ("part" + std::to_string(k) + ".csv");
    std::vector<std::string> shard_args = {
        "sweep", file.string(), "--shard", std::to_string(k) + "/2", "--csv", part.string()};
    shard_args.insert(shard_args.end(), grid.begin(), grid.end());
    ASSERT_EQ(runBench(shard_args, temp.path()).code, 0);
    EXPECT_EQ(readCsv(part).size(), 4u);
    merge.push_back(part.string());
  }
  ASSERT_EQ(runBench(merge, temp.path()).code, 0);
  const auto merged = readCsv(fs::path(temp.path()) / "merged.csv");
  ASSERT_EQ(merged.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(merged[i][0], rows[i][0]);
}

}  // namespace
}  // namespace rh1
