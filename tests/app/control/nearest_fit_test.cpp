// "When nothing fits, say what would", over the terrain: stairs_up_10cm's walk up stairs of
// 14 cm is refused (the knee past its 100 deg), and the nearest change the planner finds is a
// lower rise, found by planning the same walk on lower copies of the terrain. The test plans
// the rise it names and sees it fit, so the figure is the planner's, not a canned hint.
// Followed terrain with nothing on it is flat ground, where shorter steps are tried; where
// no lower terrain fits with the short search, the lowest is shaped as `run` shapes it; and
// where no terrain fits at all, what fits on flat ground is said.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include "tests/app/cli/cli_run.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;

const std::string kStairs = std::string(RH1_SOURCE_DIR) + "/scenarios/stairs_up_10cm.xml";

fs::path scratch() {
  const fs::path dir = fs::path(::testing::TempDir()) / "nearest_fit";
  fs::create_directories(dir);
  return dir;
}

// stairs_up_10cm with every stair `rise` high and the platform at their top
fs::path stairsOf(double rise) {
  std::ifstream in(kStairs);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string stairs = "rise=\"0.10\"", top = "pos=\"2.4 0 0.2\" size=\"0.6 0.8 0.2\"";
  if (xml.find(stairs) == std::string::npos || xml.find(top) == std::string::npos) {
    ADD_FAILURE() << kStairs << " no longer has the stairs and platform this test rescales";
    return {};
  }
  char buf[128];
  std::snprintf(buf, sizeof(buf), "rise=\"%.4f\"", rise);
  xml.replace(xml.find(stairs), stairs.size(), buf);
  std::snprintf(buf, sizeof(buf), "pos=\"2.4 0 %.4f\" size=\"0.6 0.8 %.4f\"", 2 * rise, 2 * rise);
  xml.replace(xml.find(top), top.size(), buf);
  const fs::path out = scratch() / ("stairs_" + std::to_string(rise) + ".xml");
  std::ofstream(out) << xml;
  return out;
}

TEST(NearestFit, StairsTooHighAreRefusedWithTheHighestRiseThatFits) {
  const testing::CliRun refused = testing::runCli({"plan", stairsOf(0.14).string()}, scratch());
  ASSERT_EQ(refused.code, 1) << refused.err;
  EXPECT_THAT(refused.err, ::testing::HasSubstr("l_knee_pitch"));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      refused.err, m,
      std::regex("nearest change that fits: stairs of (0\\.[0-9]{3}) m rise fit \\(the highest "
                 "asked: 0\\.140 m\\)")))
      << refused.err;
  const double rise = std::stod(m[1]);
  // near the 10 cm the suite climbs and below the 14 cm asked (a tenth of the height bisected
  // three times: within 1.75 mm of the highest the search's candidates fit; each candidate is
  // shaped by a short search of 12 plans, which since the reference's early move onto the lead
  // foot between levels, one more free quantity, names 9.6 cm where run's full shaping fits 10)
  EXPECT_GE(rise, 0.09);
  EXPECT_LT(rise, 0.14);
  // the rise named (rounded down) fits when planned as `run` plans it
  const testing::CliRun fits = testing::runCli({"plan", stairsOf(rise).string()}, scratch());
  EXPECT_EQ(fits.code, 0) << fits.err;
}

fs::path written(const std::string& name, const std::string& xml) {
  const fs::path out = scratch() / name;
  std::ofstream(out) << xml;
  return out;
}

// walk_step_too_long's 0.6 m steps with terrain following over flat ground: told the same
// shorter step as without it, and the step named fits
TEST(NearestFit, FollowedFlatGroundIsToldShorterSteps) {
  const std::string walk = R"(<scenario name="long_steps_followed" duration="8" version="1">
  <gait step_time="0.8" double_support="0.2" swing_height="0.025"/>
  <walk terrain="follow">
    <step lx="0.3" ly="0.18"/>
    <step lx="%s" ly="0.18" repeat="3"/>
    <step lx="0" ly="0.18"/>
  </walk>
</scenario>)";
  const auto withStep = [&](const std::string& lx) {
    std::string xml = walk;
    xml.replace(xml.find("%s"), 2, lx);
    return written("long_steps_" + lx + ".xml", xml);
  };
  const testing::CliRun refused = testing::runCli({"plan", withStep("0.6").string()}, scratch());
  ASSERT_EQ(refused.code, 1) << refused.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      refused.err, m,
      std::regex("nearest change that fits: steps of (0\\.[0-9]{3}) m fit \\(the longest asked: "
                 "0\\.600 m\\)")))
      << refused.err;
  const double k = std::stod(m[1]) / 0.6;
  char first[16], step[16];
  std::snprintf(first, sizeof(first), "%.4f", 0.3 * k);
  std::snprintf(step, sizeof(step), "%.4f", 0.6 * k);
  std::string xml = walk;
  xml.replace(xml.find("%s"), 2, step);
  xml.replace(xml.find("lx=\"0.3\""), 8, std::string("lx=\"") + first + "\"");
  const testing::CliRun fits =
      testing::runCli({"plan", written("long_steps_named.xml", xml).string()}, scratch());
  EXPECT_EQ(fits.code, 0) << fits.err;
}

// Down four 2 cm stairs facing forward in 0.20 m steps (0.20 m treads): the short search fits
// no lower copy of them, the lowest shaped as `run` shapes it does, and the rise named fits
TEST(NearestFit, NoLowerTerrainFittingTheShortSearchIsTriedAsRunShapesIt) {
  const auto stairsDown = [&](double rise) {
    char xml[2048];
    std::snprintf(xml, sizeof(xml), R"(<scenario name="down_forward" duration="30" version="1">
  <terrain>
    <box pos="0 0 %.4f" size="0.6 0.8 %.4f"/>
    <stairs x="0.60" z="%.4f" count="4" rise="-%.4f" tread="0.20" width="1.6"/>
  </terrain>
  <gait step_time="1.2" double_support="0.2" swing_height="0.04"/>
  <walk terrain="follow">
    <step lx="0.1" ly="0.18" repeat="4"/>
    <step lx="0.05" ly="0.18" repeat="2"/>
    <step lx="0.2" ly="0.18" repeat="6"/>
    <step lx="0.1" ly="0.18" repeat="2"/>
    <step lx="0" ly="0.18"/>
  </walk>
</scenario>)",
                  2 * rise, 2 * rise, 4 * rise, rise);
    return written("down_forward_" + std::to_string(rise) + ".xml", xml);
  };
  const testing::CliRun refused = testing::runCli({"plan", stairsDown(0.02).string()}, scratch());
  ASSERT_EQ(refused.code, 1) << refused.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      refused.err, m,
      std::regex("nearest change that fits: stairs of (0\\.[0-9]{3}) m rise fit \\(the highest "
                 "asked: 0\\.020 m\\)")))
      << refused.err;
  const double rise = std::stod(m[1]);
  EXPECT_GT(rise, 0.0);
  EXPECT_LT(rise, 0.02);
  const testing::CliRun fits = testing::runCli({"plan", stairsDown(rise).string()}, scratch());
  EXPECT_EQ(fits.code, 0) << fits.err;
}

// Up 6 cm stairs a tread per foot (0.30 m steps on 0.30 m treads): no lower copy of the
// stairs fits, and the refusal says that on flat ground the same steps do not fit either,
// naming the shorter ones that do; planned on flat ground, those fit
TEST(NearestFit, StepsThatFitNowhereAreToldWhatFitsOnFlatGround) {
  const auto walk = [&](const std::string& terrain, double first, double step) {
    char xml[2048];
    std::snprintf(xml, sizeof(xml), R"(<scenario name="tread_per_foot" duration="24" version="1">
  %s
  <gait step_time="1.0" double_support="0.2" swing_height="0.04"/>
  <walk terrain="follow">
    <step lx="%.4f" ly="0.18"/>
    <step lx="%.4f" ly="0.18" repeat="6"/>
    <step lx="0" ly="0.18"/>
  </walk>
</scenario>)",
                  terrain.c_str(), first, step);
    return written("tread_per_foot_" + std::to_string(step) + ".xml", xml);
  };
  const std::string stairs = R"(<terrain>
    <stairs x="0.45" count="4" rise="0.06" tread="0.30" width="1.6"/>
    <box pos="2.35 0 0.12" size="0.7 0.8 0.12"/>
  </terrain>)";
  const testing::CliRun refused =
      testing::runCli({"plan", walk(stairs, 0.15, 0.30).string()}, scratch());
  ASSERT_EQ(refused.code, 1) << refused.err;
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      refused.err, m,
      std::regex("no terrain down to a tenth of its height fits; on flat ground steps of "
                 "(0\\.[0-9]{3}) m fit \\(the longest asked: 0\\.300 m\\)")))
      << refused.err;
  const double k = std::stod(m[1]) / 0.30;
  EXPECT_LT(k, 1.0);
  const testing::CliRun fits =
      testing::runCli({"plan", walk("", 0.15 * k, 0.30 * k).string()}, scratch());
  EXPECT_EQ(fits.code, 0) << fits.err;
}

}  // namespace
}  // namespace rh1
