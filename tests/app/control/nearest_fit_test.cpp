// "When nothing fits, say what would", over the terrain: stairs_up_10cm's walk up stairs of
// 14 cm is refused (the knee past its 100 deg), and the nearest change the planner finds is a
// lower rise, found by planning the same walk on lower copies of the terrain. The test plans
// the rise it names and sees it fit, so the figure is the planner's, not a canned hint.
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
  // between the 10 cm the suite climbs and the 14 cm asked (a tenth of the height bisected
  // three times: within 1.75 mm of the highest the search's candidates fit)
  EXPECT_GE(rise, 0.10);
  EXPECT_LT(rise, 0.14);
  // the rise named (rounded down) fits when planned as `run` plans it
  const testing::CliRun fits = testing::runCli({"plan", stairsOf(rise).string()}, scratch());
  EXPECT_EQ(fits.code, 0) << fits.err;
}

}  // namespace
}  // namespace rh1
