// End to end: the standing scenario passes; the expected-fail scenarios fail for their
// reasons; a run driven to numerical blow-up is judged failed, never "standing".
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "app/core/errors.hpp"
#include "app/world/mujoco_handles.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/sim/simulation.hpp"

namespace rh1 {
namespace {

const std::string kScenarios = std::string(RH1_SOURCE_DIR) + "/scenarios/";

bool failedFor(const RunResult& r, const std::string& criterion) {
  for (const auto& f : r.failures)
    if (criterionName(f.criterion) == std::string(criterion)) return true;
  return false;
}

class StandTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { installMujocoHandlers(); }
};

TEST_F(StandTest, StandPassesWithMargin) {
  const Scenario s = parseScenarioFile(kScenarios + "stand.xml");
  const RunResult r = runScenario(s, {});
  for (const auto& f : r.failures) ADD_FAILURE() << criterionName(f.criterion) << ": " << f.detail;
  EXPECT_TRUE(r.passed);
  EXPECT_TRUE(r.verdict_ok);
  EXPECT_FALSE(r.metrics.fell);
  EXPECT_GE(r.metrics.min_zmp_margin, 0.020);
  EXPECT_EQ(r.metrics.mujoco_warnings, 0);
  EXPECT_NEAR(r.metrics.sim_time, 5.0, 1e-6);
  EXPECT_LT(r.metrics.final_error, 0.02);
  // the knees carry the weight: a real, non-zero torque was measured
  EXPECT_GT(r.metrics.torque_ratio.at("l_knee_pitch"), 0.1);
  EXPECT_LT(r.metrics.max_torque_ratio, 1.0);
}

TEST_F(StandTest, PushIsJudgedAFall) {
  const Scenario s = parseScenarioFile(kScenarios + "expected_fail/stand_push_over.xml");
  const RunResult r = runScenario(s, {});
  EXPECT_TRUE(r.metrics.fell);
  EXPECT_GT(r.metrics.fall_time, 1.0);  // not before the push
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failedFor(r, "fall"));
  EXPECT_TRUE(r.verdict_ok);
}

TEST_F(StandTest, TorqueCriterionTheStandCannotMeet) {
  const Scenario s = parseScenarioFile(kScenarios + "expected_fail/stand_torque_too_strict.xml");
  const RunResult r = runScenario(s, {});
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failedFor(r, "torque"));
  EXPECT_FALSE(failedFor(r, "fall"));
  EXPECT_TRUE(r.verdict_ok);
}

// Drives the simulation to a numerical blow-up with non-finite torques.
class NanController : public Controller {
 public:
  explicit NanController(int n) { ref_.q = Eigen::VectorXd::Zero(n); }
  std::string name() const override { return "nan"; }
  std::string estimator() const override { return "none"; }
  void compute(const SensorState& s, Eigen::Ref<Eigen::VectorXd> tau) override {
    tau.setZero();
    if (s.t > 0.3) tau.setConstant(std::numeric_limits<double>::quiet_NaN());
  }
  const ControlReference& reference() const override { return ref_; }

 private:
  ControlReference ref_;
};

TEST_F(StandTest, NonFiniteTorquesAreJudgedFailed) {
  const Scenario s = parseScenarioFile(kScenarios + "stand.xml");
  RunOptions options;
  options.controller_factory = [](const mjModel*, const RobotModel& robot, const Scenario&,
                                  const mjData*) {
    return std::make_unique<NanController>(static_cast<int>(robot.joints.size()));
  };
  const RunResult r = runScenario(s, options);
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failedFor(r, "mujoco"));
  EXPECT_GT(r.metrics.mujoco_warnings, 0);
  EXPECT_FALSE(r.verdict_ok);
}

// The standing servo on a copy of the model whose timestep is 50 x too long: explicit PD at
// kp = 1500 on a 0.3 kg m^2 joint is unstable at 50 ms, so the state diverges until MuJoCo's
// bad-acceleration check fires (and auto-resets the state). That run must never pass.
TEST_F(StandTest, BlowUpIsNeverStanding) {
  std::ifstream in(std::string(RH1_SOURCE_DIR) + "/mjcf/rh1.xml");
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const std::string from = "timestep=\"0.001\"";
  ASSERT_NE(xml.find(from), std::string::npos);
  // 0.1 s diverges at once; at 0.05 s the robot first collapses, a sole strikes the floor
  // with a side (a fall), and the run stops a second later, before MuJoCo sees divergence
  xml.replace(xml.find(from), from.size(), "timestep=\"0.1\"");
  const std::string model = ::testing::TempDir() + "rh1_unstable.xml";
  std::ofstream(model) << xml;

  Scenario s = parseScenarioText(
      "<scenario name=\"blowup\" duration=\"20\" version=\"1\">"
      "<robot model=\"" +
          model + "\"/></scenario>",
      "blowup.xml");
  const RunResult r = runScenario(s, {});
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(failedFor(r, "mujoco"));
  EXPECT_GT(r.metrics.mujoco_warnings, 0);
  EXPECT_LT(r.metrics.sim_time, s.duration) << "a diverged run stops at once";
  EXPECT_FALSE(r.verdict_ok);
}

TEST_F(StandTest, UnknownPushBodyNamesTheLine) {
  Scenario s = parseScenarioText(R"(<scenario name="a" duration="1" version="1">
  <events>
    <push at="0.5" body="tail" force="1 0 0" duration="0.1"/>
  </events>
</scenario>)",
                                 kScenarios + "inline.xml");
  try {
    runScenario(s, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), ::testing::HasSubstr("inline.xml:3: <push> attribute 'body'"));
  }
}

TEST_F(StandTest, SameScenarioTwiceGivesIdenticalMetrics) {
  Scenario s = parseScenarioFile(kScenarios + "stand.xml");
  s.duration = 1.5;
  const RunResult a = runScenario(s, {}), b = runScenario(s, {});
  EXPECT_EQ(a.metrics.min_zmp_margin, b.metrics.min_zmp_margin);
  EXPECT_EQ(a.metrics.max_torque_ratio, b.metrics.max_torque_ratio);
  EXPECT_EQ(a.metrics.final_error, b.metrics.final_error);
  EXPECT_EQ(a.metrics.torque_rms_ratio, b.metrics.torque_rms_ratio);
}

}  // namespace
}  // namespace rh1
