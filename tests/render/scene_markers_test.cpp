#include "render/scene_markers.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "test_support.hpp"

namespace render {
namespace {

using testing::kBoxSceneXml;
using testing::loadModel;

class SceneMarkersTest : public testing::MujocoTest {
 protected:
  void SetUp() override {
    MujocoTest::SetUp();
    mjv_defaultScene(&scene_);
    mjv_makeScene(model_.get(), &scene_, 2);
  }
  void TearDown() override {
    mjv_freeScene(&scene_);
    MujocoTest::TearDown();
  }
  testing::ModelPtr model_ = loadModel(kBoxSceneXml);
  mjvScene scene_;
  const float red_[4] = {1, 0, 0, 1};
};

TEST_F(SceneMarkersTest, AddsDecorGeomsUntilTheSceneIsFull) {
  const mjtNum size[3] = {0.05, 0, 0};
  const mjtNum pos[3] = {1, 2, 3};
  mjvGeom* first = addMarker(scene_, mjGEOM_SPHERE, size, pos, red_);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->type, mjGEOM_SPHERE);
  EXPECT_EQ(first->category, mjCAT_DECOR);
  EXPECT_FLOAT_EQ(first->pos[2], 3);
  EXPECT_FLOAT_EQ(first->size[1], 0.05f);  // a sphere's radius on all three axes
  EXPECT_NE(addMarker(scene_, mjGEOM_BOX, size, pos, red_), nullptr);

  // full: dropped, and nothing written past maxgeom
  EXPECT_EQ(addMarker(scene_, mjGEOM_BOX, size, pos, red_), nullptr);
  EXPECT_EQ(scene_.ngeom, 2);
}

TEST_F(SceneMarkersTest, ConnectorSpansItsEndPoints) {
  const mjtNum from[3] = {0, 0, 0};
  const mjtNum to[3] = {0, 0, 2};
  mjvGeom* capsule = addConnector(scene_, mjGEOM_CAPSULE, 0.02, from, to, red_);
  ASSERT_NE(capsule, nullptr);
  EXPECT_FLOAT_EQ(capsule->pos[2], 1);   // centred
  EXPECT_FLOAT_EQ(capsule->size[2], 1);  // half length
  EXPECT_FLOAT_EQ(capsule->size[0], 0.02f);
  EXPECT_THROW(addConnector(scene_, mjGEOM_BOX, 0.02, from, to, red_), std::invalid_argument);
  EXPECT_EQ(scene_.ngeom, 1);
}

}  // namespace
}  // namespace render
