// Errors point at the scenario: a robot model that cannot be read or compiled is reported at
// the scenario's <robot> line with the path as written and as resolved; `validate` makes every
// check `run` makes before its first tick (a push body the model lacks), with the same message
// and exit code.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/core/errors.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/world/world_builder.hpp"
#include "app/world/mujoco_handles.hpp"
#include "tests/app/cli/cli_run.hpp"

namespace rh1 {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::StartsWith;
using testing::runCli;

constexpr int kBadInput = 2;

class InputErrors : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { installMujocoHandlers(); }
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("input_errors_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    std::ofstream(p) << text;
    return p.string();
  }
  // a standing scenario whose second line is `robot_line` (empty: the default model)
  std::string scenarioWith(const std::string& robot_line, const std::string& events = "") {
    return write("s.xml", "<scenario name=\"s\" duration=\"1\" version=\"1\">\n" + robot_line +
                              "\n" + events + "\n</scenario>\n");
  }
  // the message InputError carries for the world of `file`
  std::string worldError(const std::string& file) {
    try {
      buildWorld(parseScenarioFile(file));
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

TEST_F(InputErrors, AMissingModelIsNamedAtTheRobotLineAsWrittenAndResolved) {
  const std::string file = scenarioWith("  <robot model=\"no_such_model.xml\"/>");
  const std::string resolved = (dir_ / "no_such_model.xml").string();
  const std::string expected = file + ":2: <robot> attribute 'model': cannot read "
                               "'no_such_model.xml' (resolved to " + resolved + "): no such file";
  EXPECT_EQ(worldError(file), expected);
  // and the same line from the command line, exit 2, without tinyxml2's text
  for (const char* command : {"validate", "run"}) {
    const testing::CliRun r = runCli({command, file}, dir_);
    EXPECT_EQ(r.code, kBadInput) << command;
    EXPECT_EQ(r.err, "rh1bench: " + expected + "\n") << command;
    EXPECT_THAT(r.err, ::testing::Not(HasSubstr("ErrorID"))) << command;
  }
}

TEST_F(InputErrors, AModelThatIsNotXmlIsNamedWithItsOwnLine) {
  write("broken.xml", "<mujoco>\n  <worldbody>\n</mujoco>\n");
  const std::string file = scenarioWith("  <robot model=\"broken.xml\"/>");
  // tinyxml2 names the element left open, and its line in the model
  EXPECT_EQ(worldError(file), file + ":2: <robot> attribute 'model': 'broken.xml' (resolved to " +
                                  (dir_ / "broken.xml").string() +
                                  ") is not valid XML (XML_ERROR_MISMATCHED_ELEMENT at its line "
                                  "2): XMLElement name=worldbody");
}

TEST_F(InputErrors, AModelThatIsNotMjcfIsNamedAtTheRobotLine) {
  write("urdf.xml", "<robot name=\"r\"/>\n");
  const std::string file = scenarioWith("  <robot model=\"urdf.xml\"/>");
  EXPECT_THAT(worldError(file),
              StartsWith(file + ":2: <robot> attribute 'model': 'urdf.xml' (resolved to " +
                         (dir_ / "urdf.xml").string() +
                         ") is not MJCF: its root element is <robot>, not <mujoco>"));

  write("bad_mjcf.xml", "<mujoco>\n  <worldbody>\n    <geom type=\"no_such_type\"/>\n  "
                        "</worldbody>\n</mujoco>\n");
  const std::string bad = scenarioWith("  <robot model=\"bad_mjcf.xml\"/>");
  const std::string message = worldError(bad);
  EXPECT_THAT(message, StartsWith(bad + ":2: <robot> attribute 'model': MuJoCo cannot compile "
                                        "the world built on 'bad_mjcf.xml' (resolved to "));
  EXPECT_THAT(message, HasSubstr("no_such_type"));
  EXPECT_THAT(message, ::testing::Not(HasSubstr("\n")));
}

TEST_F(InputErrors, ValidateRejectsAPushBodyTheModelLacksAsRunDoes) {
  const std::string file =
      scenarioWith("", "  <events>\n    <push at=\"0.5\" body=\"no_such_body\" force=\"0 20 0\" "
                       "duration=\"0.1\"/>\n  </events>");
  const std::string expected = "rh1bench: " + file +
                               ":4: <push> attribute 'body': the model has no body "
                               "'no_such_body'\n";
  const testing::CliRun validate = runCli({"validate", file}, dir_);
  EXPECT_EQ(validate.code, kBadInput);
  EXPECT_EQ(validate.err, expected);
  EXPECT_THAT(validate.out, ::testing::Not(HasSubstr(": ok")));
  const testing::CliRun run = runCli({"run", "-q", file}, dir_);
  EXPECT_EQ(run.code, kBadInput);
  EXPECT_EQ(run.err, expected);
}

TEST_F(InputErrors, ValidateAcceptsAGoodScenario) {
  const std::string file = scenarioWith(
      "", "  <events>\n    <push at=\"0.5\" body=\"torso\" force=\"0 20 0\" duration=\"0.1\"/>\n"
          "  </events>");
  const testing::CliRun r = runCli({"validate", file}, dir_);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(r.out, file + ": ok (s)\n");
}

}  // namespace
}  // namespace rh1
