// `suite --out` and `run --out` render the video and plots of what failed, unasked, and
// nothing for what passed; `--html` writes the page; missing tools are warnings, not crashes;
// the suite's progress bar stays out of pipes.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/suite_report/html_report.hpp"
#include "tests/app/suite/artefacts_test_util.hpp"

namespace rh1 {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;
using namespace rh1::testing;

TEST(HtmlReport, RelativeLinksOnly) {
  EXPECT_EQ(relativeUrlPrefix("/a/b/index.html", "/a/b"), "");
  EXPECT_EQ(relativeUrlPrefix("/a/b/index.html", "/a/b/results"), "results/");
  EXPECT_EQ(relativeUrlPrefix("/a/page/x.html", "/a/res ults"), "../res%20ults/");
  EXPECT_EQ(defaultArtefactDir("out/report.html"), "out/report_files");
}

// A run's warnings (terrain following that left steps in place) show on its section, escaped,
// whether it passed or not.
TEST(HtmlReport, ShowsARunsWarnings) {
  HtmlPage page;
  HtmlScenario s;
  s.name = "board";
  s.key = "board.xml";
  s.verdict = "pass";
  s.report = {{"passed", true},
              {"failures", nlohmann::json::array()},
              {"warnings", {"terrain following left 4 of the 12 steps in place <here>"}},
              {"metrics", nlohmann::json::object()}};
  page.scenarios.push_back(s);
  const std::string html = htmlReport(page);
  EXPECT_THAT(html, HasSubstr("<p class=\"warning\">terrain following left 4 of the 12 steps in "
                              "place &lt;here&gt;</p>"));
  EXPECT_THAT(html, HasSubstr("Every criterion held."));
  page.scenarios.front().report.erase("warnings");  // a report from before warnings
  EXPECT_THAT(htmlReport(page), Not(HasSubstr("class=\"warning\">terrain")));
}

TEST(FailureArtefacts, SuiteRendersThemForTheFailedScenarioOnly) {
  const fs::path dir = scratchDir("artefacts"), suite = dir / "suite", out = dir / "out";
  writeSmallSuite(suite, true);
  const BenchRun r = runBench({"suite", suite.string(), "-j", "2", "--out", out.string(), "--html",
                               (dir / "page" / "index.html").string()},
                              dir);
  EXPECT_EQ(r.code, 1) << r.out << r.err;  // strict.xml is not as expected

  // the failure: its video and its three plots
  EXPECT_TRUE(nonEmptyFile(out / "stand_torque_too_strict.mp4")) << r.out << r.err;
  for (const auto& p : failurePlotNames("stand_torque_too_strict"))
    EXPECT_TRUE(nonEmptyFile(out / p)) << p << '\n' << r.out << r.err;
  // what passed, or failed as expected, gets none
  for (const std::string name : {"stand", "stand_push_over"}) {
    EXPECT_FALSE(fs::exists(out / (name + ".mp4"))) << name;
    for (const auto& p : failurePlotNames(name)) EXPECT_FALSE(fs::exists(out / p)) << p;
    EXPECT_TRUE(nonEmptyFile(out / (name + ".json"))) << name;
  }
  EXPECT_THAT(r.err, Not(HasSubstr("\r")));  // no progress bar into a pipe

  const std::string html = readFile(dir / "page" / "index.html");
  EXPECT_THAT(html, HasSubstr("../out/stand_torque_too_strict.mp4"));
  EXPECT_THAT(html, HasSubstr("../out/stand_torque_too_strict.zmp.png"));
  EXPECT_THAT(html, HasSubstr("<td class=\"criterion\">torque</td>"));
  EXPECT_THAT(html, HasSubstr("<td class=\"criterion\">fall</td>"));  // the expected failure
  // failures first: the failed scenario's row comes before the passing one's
  EXPECT_LT(html.find("#s-stand_torque_too_strict"), html.find("#s-stand\""));
  EXPECT_THAT(html, Not(HasSubstr("file://")));
  EXPECT_THAT(html, Not(HasSubstr("src=\"/")));
  fs::remove_all(dir);
}

TEST(FailureArtefacts, MissingFfmpegAndPythonAreWarningsAndThePageIsStillWritten) {
  const fs::path dir = scratchDir("artefacts-missing"), suite = dir / "suite";
  writeSmallSuite(suite, false);
  fs::remove(suite / "stand.xml");
  // no ffmpeg on PATH (the video encoder looks it up there), no python where it is expected
  ScopedEnv env(EnvVars{{"PATH", "/nonexistent"}, {"RH1_PYTHON", "/nonexistent/python3"}});
  const BenchRun r =
      runBench({"suite", suite.string(), "--html", (dir / "report.html").string()}, dir);
  EXPECT_EQ(r.code, 1) << r.out << r.err;  // the verdict, not an internal error
  EXPECT_THAT(r.err, HasSubstr("ffmpeg not found"));
  EXPECT_THAT(r.err, HasSubstr("/nonexistent/python3 not found"));
  const std::string html = readFile(dir / "report.html");
  EXPECT_THAT(html, HasSubstr("stand_torque_too_strict"));
  EXPECT_THAT(html, HasSubstr("ffmpeg not found"));
  EXPECT_THAT(html, HasSubstr("python3-matplotlib"));
  fs::remove_all(dir);
}

TEST(FailureArtefacts, RunOutRendersThemForOneFile) {
  const fs::path dir = scratchDir("artefacts-run"), suite = dir / "suite", out = dir / "out";
  writeSmallSuite(suite, false);
  const BenchRun r = runBench({"run", "--out", out.string(), "--html", (dir / "run.html").string(),
                               (suite / "strict.xml").string(), (suite / "stand.xml").string()},
                              dir);
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_TRUE(nonEmptyFile(out / "stand_torque_too_strict.mp4")) << r.out << r.err;
  for (const auto& p : failurePlotNames("stand_torque_too_strict"))
    EXPECT_TRUE(nonEmptyFile(out / p)) << p;
  EXPECT_FALSE(fs::exists(out / "stand.mp4"));
  const std::string html = readFile(dir / "run.html");
  EXPECT_THAT(html, HasSubstr("src=\"out/stand_torque_too_strict.mp4\""));
  EXPECT_THAT(html, HasSubstr("<td class=\"criterion\">torque</td>"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace rh1
