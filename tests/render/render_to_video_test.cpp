// The whole video path as the bench drives it: step, move the camera, render, encode.
#include <gtest/gtest.h>

#include <string>

#include "render/camera.hpp"
#include "render/offscreen_renderer.hpp"
#include "render/scene_markers.hpp"
#include "render/video_encoder.hpp"
#include "test_support.hpp"

namespace render {
namespace {

TEST(RenderToVideoTest, FollowCameraVideoOfASlidingBoxIsAValidH264File) {
  testing::ModelPtr model = testing::loadModel(testing::kBoxSceneXml);
  testing::DataPtr data = testing::makeData(model.get());
  testing::TempDir dir;
  const std::string path = dir.path() + "/walk.mp4";
  constexpr int kFrames = 15;

  VideoEncoder::checkOutputWritable(path);
  OffscreenRenderer renderer(model.get(), 320, 240);
  VideoCamera camera(model.get(), mj_name2id(model.get(), mjOBJ_BODY, "box"),
                     parseCameraMode("follow"));
  VideoEncoder video(path, 320, 240, 30);
  RenderHooks hooks;
  hooks.add_geoms = [&](mjvScene& scene) {
    const mjtNum size[3] = {0.03, 0, 0};
    const mjtNum at[3] = {data->qpos[0], 0, 0.01};  // a "ZMP" on the floor under the box
    const float green[4] = {0, 1, 0, 1};
    addMarker(scene, mjGEOM_SPHERE, size, at, green);
  };
  for (int frame = 0; frame < kFrames; ++frame) {
    data->qpos[0] = 0.05 * frame;
    data->time = frame / 30.0;
    mj_forward(model.get(), data.get());
    video.writeFrame(renderer.render(data.get(), camera.update(data.get()), hooks).data());
  }
  video.finish();

  const testing::CommandResult probe = testing::runCommand(
      {"ffprobe", "-v", "error", "-select_streams", "v:0", "-show_entries",
       "stream=codec_name,nb_frames", "-of", "default=noprint_wrappers=1", path});
  EXPECT_EQ(probe.exit_status, 0);
  EXPECT_NE(probe.output.find("codec_name=h264"), std::string::npos) << probe.output;
  EXPECT_NE(probe.output.find("nb_frames=" + std::to_string(kFrames)), std::string::npos)
      << probe.output;
}

}  // namespace
}  // namespace render
