#include "render/camera.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "test_support.hpp"

namespace render {
namespace {

using ::testing::HasSubstr;

class VideoCameraTest : public testing::MujocoTest {
 protected:
  // moves the box to x and the clock to t, as a simulation step would
  void setState(double x_m, double t_s) {
    data_->qpos[0] = x_m;
    data_->time = t_s;
    mj_forward(model_.get(), data_.get());
  }
  testing::ModelPtr model_ = testing::loadModel(testing::kBoxSceneXml);
  testing::DataPtr data_ = testing::makeData(model_.get());
  int box_ = mj_name2id(model_.get(), mjOBJ_BODY, "box");
};

TEST(CameraModeTest, ParsesEveryModeByItsName) {
  for (CameraMode mode :
       {CameraMode::kFollow, CameraMode::kSide, CameraMode::kFront, CameraMode::kFixed}) {
    EXPECT_EQ(parseCameraMode(cameraModeName(mode)), mode);
  }
  EXPECT_EQ(parseCameraMode("side"), CameraMode::kSide);
}

TEST(CameraModeTest, RejectsAnUnknownModeNamingTheChoices) {
  try {
    parseCameraMode("orbit");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr("unknown camera 'orbit'"));
    EXPECT_THAT(error.what(), HasSubstr("follow, side, front or fixed"));
  }
  EXPECT_THROW(parseCameraMode("Follow"), std::invalid_argument);
  EXPECT_THROW(parseCameraMode(""), std::invalid_argument);
}

TEST_F(VideoCameraTest, RejectsABodyTheModelDoesNotHave) {
  EXPECT_THROW(VideoCamera(model_.get(), model_->nbody, CameraMode::kFollow),
               std::invalid_argument);
  EXPECT_THROW(VideoCamera(model_.get(), -1, CameraMode::kFollow), std::invalid_argument);
}

TEST_F(VideoCameraTest, FollowSnapsToTheBodyFirstThenLowPassesInSimulatedTime) {
  CameraParams params = defaultCameraParams(CameraMode::kFollow);
  params.smoothing_s = 0.5;
  VideoCamera camera(model_.get(), box_, CameraMode::kFollow, params);
  setState(0, 0);
  EXPECT_DOUBLE_EQ(camera.update(data_.get()).lookat[0], 0);
  EXPECT_DOUBLE_EQ(camera.camera().lookat[2], 0.6);

  // the body jumps 1 m: after one time constant the camera has covered 1 - 1/e of it
  setState(1, 0.5);
  EXPECT_NEAR(camera.update(data_.get()).lookat[0], 1 - std::exp(-1.0), 1e-12);

  // the framing itself never changes
  EXPECT_DOUBLE_EQ(camera.camera().azimuth, params.azimuth_deg);
  EXPECT_DOUBLE_EQ(camera.camera().elevation, params.elevation_deg);
  EXPECT_DOUBLE_EQ(camera.camera().distance, params.distance_m);
  EXPECT_EQ(camera.camera().type, mjCAMERA_FREE);
}

TEST_F(VideoCameraTest, SmoothingDoesNotDependOnTheFrameRate) {
  VideoCamera coarse(model_.get(), box_, CameraMode::kSide);
  VideoCamera fine(model_.get(), box_, CameraMode::kSide);
  setState(0, 0);
  coarse.update(data_.get());
  fine.update(data_.get());
  for (int frame = 1; frame <= 30; ++frame) {
    setState(1, frame / 30.0);
    fine.update(data_.get());
  }
  coarse.update(data_.get());
  EXPECT_NEAR(coarse.camera().lookat[0], fine.camera().lookat[0], 1e-12);
  EXPECT_GT(coarse.camera().lookat[0], 0.5);
  EXPECT_LT(coarse.camera().lookat[0], 1.0);
}

TEST_F(VideoCameraTest, SnapsAgainWhenTheSimulationIsReset) {
  VideoCamera camera(model_.get(), box_, CameraMode::kFront);
  setState(0, 5);
  camera.update(data_.get());
  setState(2, 0);  // time went backwards: a new run
  EXPECT_DOUBLE_EQ(camera.update(data_.get()).lookat[0], 2);
}

TEST_F(VideoCameraTest, FixedNeverMoves) {
  VideoCamera camera(model_.get(), box_, CameraMode::kFixed);
  setState(0.3, 0);
  camera.update(data_.get());
  setState(3, 10);
  EXPECT_DOUBLE_EQ(camera.update(data_.get()).lookat[0], 0.3);
}

TEST_F(VideoCameraTest, SideLooksFromTheRobotsRightAndFrontFromAhead) {
  // MuJoCo puts a free camera at lookat - distance * forward(azimuth, elevation)
  auto cameraPosition = [](const mjvCamera& camera, int axis) {
    const double az = camera.azimuth * M_PI / 180, el = camera.elevation * M_PI / 180;
    const double forward[3] = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                               std::sin(el)};
    return camera.lookat[axis] - camera.distance * forward[axis];
  };
  setState(0, 0);
  VideoCamera side(model_.get(), box_, CameraMode::kSide);
  VideoCamera front(model_.get(), box_, CameraMode::kFront);
  EXPECT_LT(cameraPosition(side.update(data_.get()), 1), -3.0);  // on -y: the right
  EXPECT_GT(cameraPosition(front.update(data_.get()), 0), 3.0);  // on +x: ahead
}

}  // namespace
}  // namespace render
