// The Rh-1 model, read at run time, against the paper (Table I, §IV-B) and the model notes.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include <Eigen/Geometry>

#include "app/world/mujoco_handles.hpp"
#include "app/world/robot_model.hpp"
#include "app/scenario/scenario_parser.hpp"
#include "app/world/world_builder.hpp"

namespace rh1 {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

class ModelTest : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = loadModelFile(defaultRobotModelPath());
    robot_ = readRobotModel(model_.get(), defaultRobotModelPath());
  }
  ModelPtr model_;
  RobotModel robot_;
};

TEST_F(ModelTest, JointRangesAreTableOne) {
  // Table I, Rh-1 column [deg]; written out here, not read from the model under test
  const std::map<std::string, std::pair<double, double>> table = {
      {"shoulder_roll", {-95, 0}}, {"shoulder_pitch", {-180, 60}}, {"elbow_pitch", {-135, 0}},
      {"wrist_roll", {-90, 90}},   {"waist_yaw", {-45, 45}},       {"hip_roll", {-20, 20}},
      {"hip_pitch", {-80, 80}},    {"hip_yaw", {-15, 15}},         {"knee_pitch", {0, 100}},
      {"ankle_roll", {-20, 20}},   {"ankle_pitch", {-25, 25}}};
  ASSERT_EQ(robot_.joints.size(), 21u);
  int checked = 0;
  for (const auto& j : robot_.joints) {
    const std::string key = j.name == "waist_yaw" ? j.name : j.name.substr(2);
    ASSERT_TRUE(table.count(key)) << j.name;
    EXPECT_NEAR(j.range_lo, table.at(key).first * kDeg, 1e-9) << j.name;
    EXPECT_NEAR(j.range_hi, table.at(key).second * kDeg, 1e-9) << j.name;
    ++checked;
  }
  EXPECT_EQ(checked, 21);
  EXPECT_EQ(model_->nq, 7 + 21);
  EXPECT_EQ(model_->nu, 21);
}

TEST_F(ModelTest, NominalTorquesAreThePapers) {
  // paper §IV-B
  const std::map<std::string, double> paper = {{"hip_roll", 70.4},
                                               {"knee_pitch", 70.4},
                                               {"ankle_pitch", 70.4},
                                               {"hip_pitch", 44.8},
                                               {"ankle_roll", 17.6}};
  for (const auto& side : {"l_", "r_"}) {
    for (const auto& [joint, nominal] : paper) {
      const int i = robot_.jointIndex(side + joint);
      ASSERT_GE(i, 0);
      EXPECT_DOUBLE_EQ(robot_.joints[i].nominal_torque, nominal) << side << joint;
      EXPECT_GT(robot_.joints[i].peak_torque, nominal) << "peak must exceed nominal";
    }
    // knee: 8000 RPM motor over a 160:1 drive
    const int knee = robot_.jointIndex(std::string(side) + "knee_pitch");
    EXPECT_NEAR(robot_.joints[knee].max_speed, 8000.0 / 160.0 * 2 * M_PI / 60.0, 1e-3);
  }
}

TEST_F(ModelTest, MassAndHeightInRange) {
  EXPECT_GE(robot_.mass, 48.0);
  EXPECT_LE(robot_.mass, 52.0);
  const double h = standingHeight(model_.get());
  EXPECT_GE(h, 1.40);
  EXPECT_LE(h, 1.50);
}

TEST_F(ModelTest, HipAndAnkleAxesIntersect) {
  // analytic leg IK relies on it: the axis lines of hip yaw/roll/pitch meet in one point,
  // and so do ankle pitch/roll
  const mjModel* m = model_.get();
  DataPtr d = makeData(m);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int k = 0; k < m->nq - 7; ++k) d->qpos[7 + k] = u(rng);
  mj_forward(m, d.get());
  auto axisPoint = [&](const std::string& name, Eigen::Vector3d& p, Eigen::Vector3d& a) {
    const int j = mj_name2id(m, mjOBJ_JOINT, name.c_str());
    p = Eigen::Map<const Eigen::Vector3d>(d->xanchor + 3 * j);
    a = Eigen::Map<const Eigen::Vector3d>(d->xaxis + 3 * j);
  };
  auto lineDistance = [](const Eigen::Vector3d& p1, const Eigen::Vector3d& a1,
                         const Eigen::Vector3d& p2, const Eigen::Vector3d& a2) {
    const Eigen::Vector3d n = a1.cross(a2);
    return std::abs((p2 - p1).dot(n.normalized()));
  };
  for (const std::string side : {"l_", "r_"}) {
    Eigen::Vector3d py, ay, pr, ar, pp, ap, pa, aa, pb, ab;
    axisPoint(side + "hip_yaw", py, ay);
    axisPoint(side + "hip_roll", pr, ar);
    axisPoint(side + "hip_pitch", pp, ap);
    EXPECT_LT(lineDistance(py, ay, pr, ar), 1e-9);
    EXPECT_LT(lineDistance(pr, ar, pp, ap), 1e-9);
    EXPECT_LT(lineDistance(py, ay, pp, ap), 1e-9);
    axisPoint(side + "ankle_pitch", pa, aa);
    axisPoint(side + "ankle_roll", pb, ab);
    EXPECT_LT(lineDistance(pa, aa, pb, ab), 1e-9);
  }
}

TEST_F(ModelTest, HomeKeyframeStandsOnTheSoles) {
  const mjModel* m = model_.get();
  DataPtr d = makeData(m);
  mj_resetDataKeyframe(m, d.get(), robot_.home_key);
  mj_forward(m, d.get());
  for (int s = 0; s < 2; ++s) EXPECT_NEAR(d->site_xpos[3 * robot_.sole_sites[s] + 2], 0.0, 1e-3);
  const int knee = robot_.jointIndex("l_knee_pitch");
  EXPECT_GT(d->qpos[robot_.joints[knee].qpos_adr], 20 * kDeg) << "home must bend the knees";
  for (const auto& j : robot_.joints) {
    const double q = d->qpos[j.qpos_adr];
    EXPECT_GE(q, j.range_lo) << j.name;
    EXPECT_LE(q, j.range_hi) << j.name;
  }
}

// menagerie-style smoke test: one second of random torques within the actuators' range
// must not raise a single MuJoCo warning
TEST_F(ModelTest, RandomTorquesRaiseNoWarning) {
  const mjModel* m = model_.get();
  DataPtr d = makeData(m);
  mj_resetDataKeyframe(m, d.get(), robot_.home_key);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int steps = static_cast<int>(std::lround(1.0 / m->opt.timestep));
  for (int k = 0; k < steps; ++k) {
    for (int a = 0; a < m->nu; ++a) d->ctrl[a] = u(rng) * m->actuator_ctrlrange[2 * a + 1];
    mj_step(m, d.get());
  }
  for (int w = 0; w < mjNWARNING; ++w) EXPECT_EQ(d->warning[w].number, 0) << "warning " << w;
  for (int i = 0; i < m->nq; ++i) ASSERT_TRUE(std::isfinite(d->qpos[i]));
}

}  // namespace
}  // namespace rh1
