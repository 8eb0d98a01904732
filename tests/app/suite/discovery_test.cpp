// Which files a suite runs: *.xml scenarios under DIR, recursively, sorted by path.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/core/errors.hpp"
#include "app/suite/suite_discovery.hpp"
#include "tests/app/suite/suite_test_util.hpp"

namespace rh1 {
namespace {

using ::testing::HasSubstr;
using namespace rh1::testing;

TEST(SuiteDiscovery, FindsScenariosRecursivelyAndSkipsOtherFiles) {
  TempDir temp("rh1-discovery-");
  const fs::path dir = temp.path();
  writeFile(dir / "b.xml", standScenario("bee"));
  writeFile(dir / "a" / "z.xml", standScenario("zed"));
  writeFile(dir / "a" / "deep" / "c.xml", standScenario("sea"));
  writeFile(dir / "broken.xml", "<scenario name=\"broken\"");  // kept: its run reports it
  writeFile(dir / "baseline.json", "{}");
  writeFile(dir / "notes.txt", "x");
  writeFile(dir / "model.xml", "<mujoco model=\"m\"/>");
  writeFile(dir / ".hidden" / "h.xml", standScenario("hidden"));

  const auto entries = discoverScenarios(dir.string());
  std::vector<std::string> keys, names;
  for (const auto& e : entries) {
    keys.push_back(e.key);
    names.push_back(e.name);
    EXPECT_TRUE(fs::exists(e.file)) << e.file;
  }
  EXPECT_EQ(keys, (std::vector<std::string>{"a/deep/c.xml", "a/z.xml", "b.xml", "broken.xml"}));
  EXPECT_EQ(names, (std::vector<std::string>{"sea", "zed", "bee", "broken"}));
  EXPECT_EQ(junitClassName("scenarios", "a/deep/c.xml"), "scenarios.a.deep");
  EXPECT_EQ(junitClassName("scenarios", "b.xml"), "scenarios");
}

// A scenario expected to fail is marked (its child skips the nearest fit's search).
TEST(SuiteDiscovery, ReadsWhichScenariosAreExpectedToFail) {
  TempDir temp("rh1-discovery-");
  const fs::path dir = temp.path();
  writeFile(dir / "a.xml", standScenario("passes"));
  writeFile(dir / "b.xml", standScenario("fails", 1.0, "max_torque_ratio=\"0.01\"", "fail"));
  const auto entries = discoverScenarios(dir.string());
  ASSERT_EQ(entries.size(), 2u);
  EXPECT_FALSE(entries[0].expect_fail);
  EXPECT_TRUE(entries[1].expect_fail);
}

TEST(SuiteDiscovery, DuplicateNamesAndMissingDirectoryAreBadInput) {
  TempDir temp("rh1-discovery-");
  const fs::path dir = temp.path();
  writeFile(dir / "one.xml", standScenario("same"));
  writeFile(dir / "sub" / "two.xml", standScenario("same"));
  try {
    discoverScenarios(dir.string());
    ADD_FAILURE() << "duplicate names accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'same' is also used by"));
  }
  EXPECT_THROW(discoverScenarios((dir / "nope").string()), InputError);
}

}  // namespace
}  // namespace rh1
