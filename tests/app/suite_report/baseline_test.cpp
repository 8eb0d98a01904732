// Baselines: the regression rules, stable rewriting, and a doctored baseline failing the
// suite with the regression named.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/suite_report/baseline.hpp"
#include "app/core/errors.hpp"
#include "tests/app/suite/suite_test_util.hpp"

namespace rh1 {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::SizeIs;
using namespace rh1::testing;

json report(double zmp, double torque, bool passed = true, const std::string& expected = "pass") {
  return {{"expected", expected},
          {"passed", passed},
          {"verdict_ok", passed == (expected == "pass")},
          {"metrics",
           {{"min_zmp_margin", zmp},
            {"max_torque_ratio", torque},
            {"worst_torque_joint", "l_knee_pitch"}}}};
}

TEST(Baseline, ZmpMarginRuleUsesTheLargerAllowance) {
  const Tolerances tol;
  // 80 mm: 20 % = 16 mm beats the 5 mm floor
  const json big = baselineEntry(report(0.080, 0.5), "a.xml");
  EXPECT_THAT(compareToBaseline("a", big, report(0.0650, 0.5), tol), IsEmpty());
  const auto shrunk = compareToBaseline("a", big, report(0.0630, 0.5), tol);
  ASSERT_THAT(shrunk, SizeIs(1));
  EXPECT_EQ(shrunk[0].metric, "min_zmp_margin");
  EXPECT_THAT(shrunk[0].message, HasSubstr("16.0 mm allowed by the 20 % of the baseline"));
  // 10 mm: the 5 mm floor beats 20 % = 2 mm
  const json small = baselineEntry(report(0.010, 0.5), "a.xml");
  EXPECT_THAT(compareToBaseline("a", small, report(0.0060, 0.5), tol), IsEmpty());
  const auto floor = compareToBaseline("a", small, report(0.0040, 0.5), tol);
  ASSERT_THAT(floor, SizeIs(1));
  EXPECT_THAT(floor[0].message, HasSubstr("5.0 mm allowed by the 5.0 mm floor"));
  // growing margins are never a regression
  EXPECT_THAT(compareToBaseline("a", small, report(0.05, 0.5), tol), IsEmpty());
}

TEST(Baseline, TorqueRatioGrowthBeyondTenPercent) {
  const Tolerances tol;
  const json entry = baselineEntry(report(0.05, 0.50), "a.xml");
  EXPECT_THAT(compareToBaseline("a", entry, report(0.05, 0.549), tol), IsEmpty());
  const auto grown = compareToBaseline("a", entry, report(0.05, 0.56), tol);
  ASSERT_THAT(grown, SizeIs(1));
  EXPECT_EQ(grown[0].metric, "max_torque_ratio");
  EXPECT_THAT(grown[0].message, HasSubstr("grew by 12.0 %"));
  EXPECT_THAT(grown[0].message, HasSubstr("l_knee_pitch"));
}

TEST(Baseline, PassedNowFailingIsARegression) {
  const Tolerances tol;
  const auto r = compareToBaseline("a", baselineEntry(report(0.05, 0.5), "a.xml"),
                                   report(0.05, 0.5, false), tol);
  ASSERT_THAT(r, SizeIs(1));
  EXPECT_EQ(r[0].metric, "verdict");
  // an expected failure's metrics describe the failure: only its verdict is compared
  const json fall = baselineEntry(report(0.05, 0.5, false, "fail"), "f.xml");
  EXPECT_THAT(compareToBaseline("f", fall, report(-0.2, 3.0, false, "fail"), tol), IsEmpty());
  EXPECT_THAT(compareToBaseline("f", fall, report(0.05, 0.5, true, "fail"), tol), SizeIs(1));
}

TEST(Baseline, MalformedFileIsBadInput) {
  TempDir temp("rh1-baseline-");
  const fs::path p = fs::path(temp.path()) / "b.json";
  writeFile(p, R"({"format": 1, "scenarios": []})");
  EXPECT_THROW(loadBaseline(p.string()), InputError);
  writeFile(p, "{");
  EXPECT_THROW(loadBaseline(p.string()), InputError);
  EXPECT_THROW(loadBaseline((fs::path(temp.path()) / "none.json").string()), InputError);
}

TEST(Baseline, DoctoredBaselineFailsTheSuiteNamingTheRegression) {
  TempDir temp("rh1-baseline-");
  const fs::path dir = fs::path(temp.path()) / "scenarios";
  writeFile(dir / "stand_a.xml", standScenario("stand_a"));
  writeFile(dir / "stand_b.xml", standScenario("stand_b", 0.8));
  const std::string baseline = (dir / "baseline.json").string();

  // written by --update-baseline, identical when rewritten (sorted keys, stable numbers)
  BenchRun run =
      runBench({"suite", dir.string(), "--baseline", baseline, "--update-baseline"}, temp.path());
  ASSERT_EQ(run.code, 0) << run.out << run.err;
  const std::string first = readFile(baseline);
  run = runBench({"suite", dir.string(), "--baseline", baseline, "--update-baseline"}, temp.path());
  ASSERT_EQ(run.code, 0) << run.out << run.err;
  EXPECT_EQ(readFile(baseline), first);
  json b = json::parse(first);
  ASSERT_TRUE(b["scenarios"].contains("stand_a"));
  EXPECT_EQ(b["scenarios"]["stand_a"]["file"], "stand_a.xml");

  // as it is: no regression
  run = runBench({"suite", dir.string(), "--baseline", baseline}, temp.path());
  EXPECT_EQ(run.code, 0) << run.out << run.err;
  EXPECT_THAT(run.out, HasSubstr("0 regressions"));

  // doctored: the baseline claims a much wider ZMP margin and a much lower torque for
  // stand_a, and does not know stand_b (reported, not failed)
  json& a = b["scenarios"]["stand_a"]["metrics"];
  a["min_zmp_margin"] = a["min_zmp_margin"].get<double>() + 0.030;
  a["max_torque_ratio"] = a["max_torque_ratio"].get<double>() * 0.5;
  b["scenarios"].erase("stand_b");
  writeFile(baseline, b.dump(2));
  const fs::path junit = fs::path(temp.path()) / "junit.xml";
  run = runBench({"suite", dir.string(), "--baseline", baseline, "--junit", junit.string()},
                 temp.path());
  EXPECT_EQ(run.code, 1) << run.out << run.err;
  EXPECT_THAT(run.out, HasSubstr("REGRESSION stand_a: min_zmp_margin"));
  EXPECT_THAT(run.out, HasSubstr("REGRESSION stand_a: max_torque_ratio"));
  EXPECT_THAT(run.out, HasSubstr("note: stand_b (stand_b.xml) is not in the baseline"));
  EXPECT_THAT(run.out, HasSubstr("1 ok, 1 failed (0 not as expected, 0 errors, 1 regressions)"));
  const std::string xml = readFile(junit);
  EXPECT_THAT(xml, HasSubstr("type=\"regression\""));
  EXPECT_THAT(xml, HasSubstr("regression of min_zmp_margin"));
}

}  // namespace
}  // namespace rh1
