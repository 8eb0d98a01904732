// --shard K/N: a deterministic split whose shards are disjoint and cover the suite; merge
// puts the shards' JUnit files and reports back together.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <set>

#include "app/core/errors.hpp"
#include "app/suite/shard.hpp"
#include "tests/app/suite/suite_test_util.hpp"

namespace rh1 {
namespace {

using ::testing::HasSubstr;
using namespace rh1::testing;

TEST(Shard, ParsesKOverNAndRejectsNonsense) {
  const Shard s = parseShard("2/5");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  for (const char* bad : {"0/3", "4/3", "1/0", "a/b", "1", "1/2/3", "-1/2", "1/ 2", ""})
    EXPECT_THROW(parseShard(bad), InputError) << bad;
}

TEST(Shard, DisjointAndCoverForEveryN) {
  for (size_t total : {0u, 1u, 7u, 23u}) {
    for (int n = 1; n <= 6; ++n) {
      std::vector<int> owner(total, 0);
      size_t smallest = total, largest = 0;
      for (int k = 1; k <= n; ++k) {
        const auto positions = shardPositions(total, {k, n});
        smallest = std::min(smallest, positions.size());
        largest = std::max(largest, positions.size());
        for (size_t p : positions) {
          ASSERT_LT(p, total);
          ++owner[p];
          EXPECT_TRUE(Shard({k, n}).contains(p));
        }
      }
      for (size_t p = 0; p < total; ++p)
        EXPECT_EQ(owner[p], 1) << p << " of " << total << ", N=" << n;
      EXPECT_LE(largest - std::min(smallest, largest), 1u);  // balanced
    }
  }
}

TEST(Shard, SuiteShardsAreDisjointAndCoverTheSuite) {
  TempDir temp("rh1-shard-");
  const fs::path dir = fs::path(temp.path()) / "scenarios";
  std::set<std::string> all;
  for (int i = 0; i < 5; ++i) {
    const std::string name = "s" + std::to_string(i);
    writeFile(dir / (i % 2 ? "sub" : "") / (name + ".xml"), standScenario(name, 0.6));
    all.insert(name);
  }

  std::set<std::string> seen;
  std::vector<std::string> merge_args = {"merge"};
  for (int k = 1; k <= 3; ++k) {
    const fs::path junit = fs::path(temp.path()) / ("shard" + std::to_string(k) + ".xml");
    const fs::path out = fs::path(temp.path()) / ("out" + std::to_string(k));
    const BenchRun run =
        runBench({"suite", dir.string(), "-j", "2", "--shard", std::to_string(k) + "/3", "--junit",
                  junit.string(), "--out", out.string()},
                 temp.path());
    ASSERT_EQ(run.code, 0) << run.out << run.err;
    EXPECT_THAT(run.out, HasSubstr("(shard " + std::to_string(k) + "/3)"));
    tinyxml2::XMLDocument doc;
    ASSERT_EQ(doc.LoadFile(junit.c_str()), tinyxml2::XML_SUCCESS);
    for (const auto* c =
             doc.RootElement()->FirstChildElement("testsuite")->FirstChildElement("testcase");
         c; c = c->NextSiblingElement("testcase"))
      EXPECT_TRUE(seen.insert(c->Attribute("name")).second) << c->Attribute("name") << " twice";
    merge_args.push_back(junit.string());
    merge_args.push_back(out.string());
  }
  EXPECT_EQ(seen, all);

  // the split is by position in the sorted paths (s0, s2, s4, sub/s1, sub/s3), round-robin:
  // shard 2/3 holds positions 1 and 4
  const fs::path again = fs::path(temp.path()) / "again.xml";
  ASSERT_EQ(
      runBench({"suite", dir.string(), "--shard", "2/3", "--junit", again.string()}, temp.path())
          .code,
      0);
  EXPECT_THAT(readFile(again), HasSubstr("name=\"s2\""));
  EXPECT_THAT(readFile(again), HasSubstr("name=\"s3\""));
  EXPECT_THAT(readFile(again), HasSubstr("tests=\"2\""));

  // merge: one JUnit with every scenario, every report in one directory
  const fs::path merged = fs::path(temp.path()) / "merged.xml", out = fs::path(temp.path()) / "all";
  merge_args.insert(merge_args.end(), {"--junit", merged.string(), "--out", out.string()});
  const BenchRun run = runBench(merge_args, temp.path());
  ASSERT_EQ(run.code, 0) << run.out << run.err;
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(merged.c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_EQ(doc.RootElement()->IntAttribute("tests"), 5);
  for (const auto& name : all) {
    EXPECT_TRUE(fs::exists(out / (name + ".json"))) << name;
    EXPECT_TRUE(fs::exists(out / (name + ".csv"))) << name;
  }
}

}  // namespace
}  // namespace rh1
