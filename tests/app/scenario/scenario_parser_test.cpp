// Scenario format v1: valid files parse into the struct; each malformed one is rejected
// with the file, the right line and the attribute in the message.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/core/errors.hpp"
#include "app/scenario/scenario_parser.hpp"

namespace rh1 {
namespace {

using ::testing::HasSubstr;

std::string errorOf(const std::string& text) {
  try {
    parseScenarioText(text, "bad.xml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ScenarioParser, ParsesTheDesignExample) {
  const Scenario s = parseScenarioText(R"(<scenario name="curve_left" duration="16" version="1">
  <description>Walk a quarter circle.</description>
  <terrain>
    <ramp x="1.0" length="2.0" width="1.6" angle_deg="5"/>
    <stairs x="1.0" count="4" rise="0.06" tread="0.30" width="1.6"/>
    <box pos="2 0 0.05" size="0.5 0.5 0.05" euler_deg="0 0 10"/>
  </terrain>
  <gait step_time="0.8" double_support="0.2" com_height="0.72" swing_height="0.04" preview="1.6"/>
  <walk terrain="follow" first="right">
    <step lx="0.10" ly="0.18" repeat="2"/>
    <step lx="0.16" ly="0.18" yaw_deg="6" repeat="15"/>
    <step lx="0" ly="0.18" pitch_deg="5"/>
  </walk>
  <events>
    <command at="6.0" lx="0.12" yaw_deg="-6"/>
    <push at="9.0" body="torso" force="0 60 0" duration="0.1"/>
  </events>
  <criteria fall="forbid" min_zmp_margin="0.005" joint_limits="strict"
            max_torque_ratio="1.0" max_final_error="0.10"/>
  <video width="640" height="480" fps="30" camera="side"/>
</scenario>)",
                                       "dir/curve.xml");
  EXPECT_EQ(s.name, "curve_left");
  EXPECT_DOUBLE_EQ(s.duration, 16);
  EXPECT_EQ(s.description, "Walk a quarter circle.");
  ASSERT_EQ(s.terrain.ramps.size(), 1u);
  EXPECT_DOUBLE_EQ(s.terrain.ramps[0].angle_deg, 5);
  ASSERT_EQ(s.terrain.stairs.size(), 1u);
  EXPECT_EQ(s.terrain.stairs[0].count, 4);
  EXPECT_EQ(s.terrain.stairs[0].line, 5);
  EXPECT_DOUBLE_EQ(s.terrain.boxes[0].euler_deg[2], 10);
  ASSERT_TRUE(s.gait.com_height.has_value());
  EXPECT_DOUBLE_EQ(*s.gait.com_height, 0.72);
  ASSERT_TRUE(s.walk.has_value());
  EXPECT_EQ(s.walk->terrain, TerrainMode::kFollow);
  EXPECT_EQ(s.walk->first, lag::Side::kRight);
  ASSERT_EQ(s.walk->steps.size(), 3u);
  EXPECT_EQ(s.walk->steps[1].repeat, 15);
  EXPECT_DOUBLE_EQ(s.walk->steps[1].yaw_deg, 6);
  EXPECT_FALSE(s.walk->steps[0].lz.has_value());
  EXPECT_DOUBLE_EQ(*s.walk->steps[2].pitch_deg, 5);
  ASSERT_EQ(s.commands.size(), 1u);
  EXPECT_DOUBLE_EQ(*s.commands[0].lx, 0.12);
  EXPECT_FALSE(s.commands[0].ly.has_value());
  ASSERT_EQ(s.pushes.size(), 1u);
  EXPECT_EQ(s.pushes[0].body, "torso");
  EXPECT_DOUBLE_EQ(s.pushes[0].force[1], 60);
  EXPECT_DOUBLE_EQ(s.criteria.min_zmp_margin, 0.005);
  EXPECT_EQ(s.video.camera, "side");
}

TEST(ScenarioParser, RobotModelIsRelativeToTheFile) {
  const Scenario s = parseScenarioText(
      R"(<scenario name="a" duration="1" version="1"><robot model="../mjcf/x.xml"/></scenario>)",
      "/repo/scenarios/a.xml");
  EXPECT_EQ(s.robot_model, "/repo/mjcf/x.xml");
}

TEST(ScenarioParser, RobotModelKeepsItsTextAndLineForErrors) {
  const Scenario s = parseScenarioText(
      "<scenario name=\"a\" duration=\"1\" version=\"1\">\n\n  <robot model=\"../mjcf/x.xml\"/>\n"
      "</scenario>",
      "/repo/scenarios/a.xml");
  EXPECT_EQ(s.robot_model_written, "../mjcf/x.xml");
  EXPECT_EQ(s.robot_line, 3);
  const Scenario plain = parseScenarioText(R"(<scenario name="a" duration="1" version="1"/>)",
                                           "/repo/scenarios/a.xml");
  EXPECT_EQ(plain.robot_line, 0);  // the default model: errors name the scenario file
}

TEST(ScenarioParser, DefaultsWithoutOptionalElements) {
  const Scenario s = parseScenarioText(R"(<scenario name="a" duration="2" version="1"/>)", "a.xml");
  EXPECT_FALSE(s.walk.has_value());
  EXPECT_EQ(s.expect, Expect::kPass);
  EXPECT_EQ(s.criteria.fall, Rule::kForbid);
  EXPECT_DOUBLE_EQ(s.criteria.max_torque_ratio, 1.0);
  EXPECT_EQ(s.video.width, 640);
}

TEST(ScenarioParser, TorsoLeanAndEdgeClearance) {
  const Scenario plain = parseScenarioText(
      R"(<scenario name="a" duration="2" version="1"><walk><step/></walk></scenario>)", "a.xml");
  EXPECT_EQ(plain.gait.torso_lean_up, 0.0);  // upright unless asked
  EXPECT_EQ(plain.gait.torso_lean_down, 0.0);
  EXPECT_DOUBLE_EQ(plain.walk->edge_clearance, 0.03);
  const Scenario s = parseScenarioText(R"(<scenario name="a" duration="2" version="1">
  <gait torso_lean_up="1.2" torso_lean_down="-0.5"/>
  <walk terrain="follow" edge_clearance="0.05"><step/></walk>
</scenario>)",
                                       "a.xml");
  EXPECT_DOUBLE_EQ(s.gait.torso_lean_up, 1.2);
  EXPECT_DOUBLE_EQ(s.gait.torso_lean_down, -0.5);
  EXPECT_DOUBLE_EQ(s.walk->edge_clearance, 0.05);
}

TEST(ScenarioParser, ZmpTransferEarlyIsAShareOfTheHeelRise) {
  const Scenario plain = parseScenarioText(
      R"(<scenario name="a" duration="2" version="1"><walk><step/></walk></scenario>)", "a.xml");
  EXPECT_EQ(plain.gait.zmp_transfer_early, 0.0);  // the paper's move unless shaped or written
  const Scenario s = parseScenarioText(R"(<scenario name="a" duration="2" version="1">
  <gait zmp_transfer_early="0.6"/>
  <walk><step/></walk>
</scenario>)",
                                       "a.xml");
  EXPECT_DOUBLE_EQ(s.gait.zmp_transfer_early, 0.6);
  EXPECT_TRUE(s.gait.given.count("zmp_transfer_early"));  // kept exactly by the shaping
  EXPECT_THROW(parseScenarioText(R"(<scenario name="a" duration="2" version="1">
  <gait zmp_transfer_early="1.2"/>
  <walk><step/></walk>
</scenario>)",
                                 "a.xml"),
               InputError);
}

TEST(ScenarioParser, ComDipsAreOnePerStepRepeatsCounted) {
  const Scenario plain = parseScenarioText(
      R"(<scenario name="a" duration="2" version="1"><walk><step/></walk></scenario>)", "a.xml");
  EXPECT_TRUE(plain.gait.com_dips.empty());  // none unless shaped or written
  const Scenario s = parseScenarioText(R"(<scenario name="a" duration="6" version="1">
  <gait com_dips="0 0.012 0"/>
  <walk><step lx="0.25" repeat="2"/><step/></walk>
</scenario>)",
                                       "a.xml");
  EXPECT_EQ(s.gait.com_dips, (std::vector<double>{0.0, 0.012, 0.0}));
  EXPECT_TRUE(s.gait.given.count("com_dips"));  // kept exactly: the shaping adds none
  EXPECT_THAT(errorOf(R"(<scenario name="a" duration="6" version="1">
  <gait com_dips="0 0.012"/>
  <walk><step lx="0.25" repeat="2"/><step/></walk>
</scenario>)"),
              HasSubstr("bad.xml:2: <gait> attribute 'com_dips' gives 2 dips for a walk of 3 "
                        "steps: one per step, repeats counted"));
  EXPECT_THAT(errorOf(R"(<scenario name="a" duration="6" version="1">
  <gait com_dips="0 -0.01 0"/>
  <walk><step lx="0.25" repeat="2"/><step/></walk>
</scenario>)"),
              HasSubstr("bad.xml:2: <gait> attribute 'com_dips' = -0.01 is out of range [0, 0.1]"));
}

TEST(ScenarioParser, ForwardDescentShapingAttributes) {
  const Scenario plain = parseScenarioText(
      R"(<scenario name="a" duration="2" version="1"><walk><step/></walk></scenario>)", "a.xml");
  EXPECT_FALSE(plain.gait.stance_heel_rise);  // the paper's flat trailing foot unless asked
  EXPECT_EQ(plain.gait.zmp_shift_step_down, 0.0);
  const Scenario s = parseScenarioText(R"(<scenario name="a" duration="2" version="1">
  <gait toe_off_reversed="on" stance_heel_rise="on" zmp_shift_step_down="0.08"/>
  <walk><step/></walk>
</scenario>)",
                                       "a.xml");
  EXPECT_TRUE(s.gait.stance_heel_rise);
  EXPECT_DOUBLE_EQ(s.gait.zmp_shift_step_down, 0.08);
  EXPECT_TRUE(s.gait.given.count("stance_heel_rise"));  // kept exactly by the shaping
  EXPECT_TRUE(s.gait.toe_off_reversed);
  EXPECT_FALSE(s.gait.toe_off_reversed_down_only);
  // each of toe_off_reversed's step filters alone: on the steps down, on the steps backwards
  auto withReversed = [](const std::string& value) {
    return parseScenarioText("<scenario name=\"a\" duration=\"2\" version=\"1\"><gait "
                             "toe_off_reversed=\"" + value + "\"/><walk><step/></walk></scenario>",
                             "a.xml");
  };
  EXPECT_FALSE(plain.gait.toe_off_reversed_down_only);
  const Scenario descents = withReversed("descents");
  EXPECT_TRUE(descents.gait.toe_off_reversed);
  EXPECT_TRUE(descents.gait.toe_off_reversed_down_only);
  EXPECT_FALSE(descents.gait.toe_off_reversed_backward_only);
  const Scenario backwards = withReversed("backwards");
  EXPECT_TRUE(backwards.gait.toe_off_reversed);
  EXPECT_TRUE(backwards.gait.toe_off_reversed_backward_only);
  EXPECT_FALSE(backwards.gait.toe_off_reversed_down_only);
}

struct BadCase {
  const char* what;
  const char* text;
  const char* expected;  // substring of the message, with file and line
};

class MalformedScenario : public ::testing::TestWithParam<BadCase> {};

TEST_P(MalformedScenario, IsRejectedWithFileAndLine) {
  const BadCase& c = GetParam();
  EXPECT_THAT(errorOf(c.text), HasSubstr(c.expected)) << c.what;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, MalformedScenario,
    ::testing::Values(
        BadCase{"unclosed element",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<gait>\n</scenario>",
                "bad.xml:2: malformed XML (XML_ERROR_MISMATCHED_ELEMENT)"},
        BadCase{"unterminated attribute",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n\n<gait "
                "step_time=\"0.8/>\n</scenario>",
                "bad.xml:3: malformed XML"},
        BadCase{"wrong root", "\n<walk/>", "bad.xml:2: the root element must be <scenario>"},
        BadCase{"missing name", "<scenario duration=\"1\" version=\"1\"/>",
                "bad.xml:1: <scenario> is missing the required attribute 'name'"},
        BadCase{"bad version", "<scenario name=\"a\" duration=\"1\" version=\"2\"/>",
                "bad.xml:1: <scenario> attribute 'version'"},
        BadCase{"unknown element",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n\n  <terrian/>\n</scenario>",
                "bad.xml:3: unknown element <terrian>"},
        BadCase{"unknown attribute",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<gait "
                "step_tme=\"0.8\"/>\n</scenario>",
                "bad.xml:2: <gait> has an unknown attribute 'step_tme'"},
        BadCase{"not a number",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<walk>\n<step "
                "lx=\"abc\"/>\n</walk>\n</scenario>",
                "bad.xml:3: <step> attribute 'lx': expected a number, got 'abc'"},
        BadCase{"nan", "<scenario name=\"a\" duration=\"nan\" version=\"1\"/>",
                "bad.xml:1: <scenario> attribute 'duration': 'nan' is not a finite number"},
        BadCase{"inf",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<walk><step "
                "lx=\"inf\"/></walk></scenario>",
                "bad.xml:2: <step> attribute 'lx': 'inf' is not a finite number"},
        BadCase{"out of range",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<terrain>\n"
                "<ramp x=\"1\" length=\"2\" angle_deg=\"60\"/>\n</terrain></scenario>",
                "bad.xml:3: <ramp> attribute 'angle_deg' = 60 is out of range"},
        BadCase{"a negative ly, for a step to the right",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<walk>\n<step "
                "ly=\"-0.24\"/>\n</walk>\n</scenario>",
                "bad.xml:3: <step> attribute 'ly' = -0.24 is out of range [0, 1]: ly is the side "
                "distance between the feet (0.18 stands them apart, more steps out); to walk to "
                "the right, start with the right foot: <walk first=\"right\">"},
        BadCase{"a negative ly in a command",
                "<scenario name=\"a\" duration=\"9\" version=\"1\"><walk><step/></walk>\n<events>\n"
                "<command at=\"1\" ly=\"-0.2\"/></events></scenario>",
                "bad.xml:3: <command> attribute 'ly' = -0.2 is out of range [0, 1]: ly is the side "
                "distance between the feet"},
        BadCase{"missing required",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<terrain>\n<stairs x=\"1\" "
                "rise=\"0.1\" "
                "tread=\"0.3\"/>\n</terrain></scenario>",
                "bad.xml:3: <stairs> is missing the required attribute 'count'"},
        BadCase{"bad integer",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<walk><step "
                "repeat=\"2.5\"/></walk></scenario>",
                "bad.xml:2: <step> attribute 'repeat': expected an integer, got '2.5'"},
        BadCase{"bad choice",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n\n<criteria "
                "fall=\"maybe\"/></scenario>",
                "bad.xml:3: <criteria> attribute 'fall': 'maybe' is not one of"},
        BadCase{"double support too long",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<gait step_time=\"0.5\" "
                "double_support=\"0.6\"/></scenario>",
                "bad.xml:2: <gait> attribute 'double_support' must be shorter"},
        BadCase{"toe-off lead beyond the double support",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<gait double_support=\"0.1\" "
                "toe_off_lead=\"0.15\"/></scenario>",
                "bad.xml:2: <gait> attribute 'toe_off_lead' must not be longer than"},
        BadCase{"toe-off peak after its end",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n\n<gait toe_off_peak=\"0.6\" "
                "toe_off_end=\"0.5\"/></scenario>",
                "bad.xml:3: <gait> attribute 'toe_off_peak' must come before 'toe_off_end'"},
        BadCase{"torso lean beyond twice the slope",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<gait "
                "torso_lean_up=\"2.5\"/></scenario>",
                "bad.xml:2: <gait> attribute 'torso_lean_up' = 2.5 is out of range"},
        BadCase{"negative edge clearance",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n\n<walk "
                "edge_clearance=\"-0.01\"><step/></walk></scenario>",
                "bad.xml:3: <walk> attribute 'edge_clearance' = -0.01 is out of range"},
        BadCase{"vector of two",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<events>\n<push at=\"0.5\" "
                "body=\"torso\" force=\"1 2\" duration=\"0.1\"/></events></scenario>",
                "bad.xml:3: <push> attribute 'force': expected 3 numbers"},
        BadCase{"event after the end",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<events>\n\n<push at=\"5\" "
                "body=\"torso\" force=\"1 2 3\" duration=\"0.1\"/></events></scenario>",
                "bad.xml:4: <push> attribute 'at' = 5 is out of range"},
        BadCase{"empty command",
                "<scenario name=\"a\" duration=\"9\" version=\"1\"><walk><step/></walk>\n<events>\n"
                "<command at=\"1\"/></events></scenario>",
                "bad.xml:3: <command> changes nothing"},
        BadCase{"expect_reason without fail",
                "<scenario name=\"a\" duration=\"1\" version=\"1\" expect_reason=\"fall\"/>",
                "bad.xml:1: <scenario> attribute 'expect_reason' needs expect=\"fail\""},
        BadCase{"unknown reason",
                "<scenario name=\"a\" duration=\"1\" version=\"1\" expect=\"fail\" "
                "expect_reason=\"boom\"/>",
                "bad.xml:1: <scenario> attribute 'expect_reason': 'boom' is not one of"},
        BadCase{
            "odd video size",
            "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<video width=\"641\"/></scenario>",
            "bad.xml:2: <video> width and height must be even"},
        BadCase{"repeated element",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<gait/>\n<gait/></scenario>",
                "bad.xml:3: <gait> may appear only once"},
        BadCase{
            "child of a leaf",
            "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<gait>\n<step/></gait></scenario>",
            "bad.xml:3: unknown element <step> inside <gait>"},
        BadCase{"walk without steps",
                "<scenario name=\"a\" duration=\"1\" version=\"1\">\n<walk "
                "terrain=\"follow\"/></scenario>",
                "bad.xml:2: <walk> needs at least one <step>"}));

TEST(ScenarioParser, MissingFileNamesTheFile) {
  try {
    parseScenarioFile("/nonexistent/none.xml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/none.xml: cannot read"));
  }
}

}  // namespace
}  // namespace rh1
