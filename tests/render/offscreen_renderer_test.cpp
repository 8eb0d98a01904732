#include "render/offscreen_renderer.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>
#include <thread>
#include <vector>

#include "render/scene_markers.hpp"
#include "test_support.hpp"

namespace render {
namespace {

using ::testing::HasSubstr;
using testing::Image;

constexpr int kWidth = 320;  // [px], five times the test model's offwidth
constexpr int kHeight = 240;

bool isRed(const std::uint8_t* p) {
  return p[0] > 150 && p[1] < 80 && p[2] < 80;
}
bool isGreen(const std::uint8_t* p) {
  return p[0] < 80 && p[1] > 150 && p[2] < 80;
}
bool isWhite(const std::uint8_t* p) {
  return p[0] > 200 && p[1] > 200 && p[2] > 200;
}

class OffscreenRendererTest : public testing::MujocoTest {
 protected:
  std::vector<std::uint8_t> renderBox(const RenderOptions& options = {},
                                      const RenderHooks& hooks = {}) {
    OffscreenRenderer renderer(box_.get(), kWidth, kHeight, options);
    mjvCamera camera = testing::testCamera();
    return renderer.render(box_data_.get(), camera, hooks);
  }
  testing::ModelPtr box_ = testing::loadModel(testing::kBoxSceneXml);
  testing::DataPtr box_data_ = testing::makeData(box_.get());
};

TEST_F(OffscreenRendererTest, FrameHasTheRequestedSizeAndIsNotBlank) {
  const std::vector<std::uint8_t> rgb = renderBox();
  ASSERT_EQ(rgb.size(), static_cast<std::size_t>(kWidth * kHeight * 3));
  EXPECT_GT(testing::lumaVariance({rgb, kWidth, kHeight}), 100.0);
}

TEST_F(OffscreenRendererTest, FloorIsAtTheBottomAndTheEmptySkyAtTheTop) {
  // the camera looks slightly down: lit floor below the horizon, black (no skybox) above
  const std::vector<std::uint8_t> rgb = renderBox();
  const Image image{rgb, kWidth, kHeight};
  EXPECT_LT(testing::meanLuma(image, 0, 10), 5.0);
  EXPECT_GT(testing::meanLuma(image, kHeight - 10, kHeight), 40.0);
}

TEST_F(OffscreenRendererTest, FillsTheWholeFrameEvenWhenTheModelsOffscreenBufferIsSmaller) {
  // the model asks for a 64x64 offscreen buffer; the bottom-right corner is still floor
  const std::vector<std::uint8_t> rgb = renderBox();
  const Image image{rgb, kWidth, kHeight};
  const std::uint8_t* corner = image.at(kHeight - 1, kWidth - 1);
  EXPECT_GT(corner[0], 40);
  EXPECT_NEAR(corner[0], corner[1], 10);  // grey
  EXPECT_NEAR(corner[1], corner[2], 10);
}

TEST_F(OffscreenRendererTest, BodyShowsWhereTheCameraLooks) {
  // same camera, world without the box: the difference is the box (and its shadow),
  // around the centre of the frame where the camera looks
  const std::vector<std::uint8_t> with_box = renderBox();
  testing::ModelPtr empty = testing::loadModel(testing::kEmptySceneXml);
  testing::DataPtr empty_data = testing::makeData(empty.get());
  OffscreenRenderer renderer(empty.get(), kWidth, kHeight);
  mjvCamera camera = testing::testCamera();
  const std::vector<std::uint8_t> without_box = renderer.render(empty_data.get(), camera);

  long changed = 0;
  double row_sum = 0, col_sum = 0;
  for (int row = 0; row < kHeight; ++row) {
    for (int col = 0; col < kWidth; ++col) {
      const int i = (row * kWidth + col) * 3;
      int difference = 0;
      for (int c = 0; c < 3; ++c) difference += std::abs(with_box[i + c] - without_box[i + c]);
      if (difference > 60) {
        ++changed;
        row_sum += row;
        col_sum += col;
      }
    }
  }
  ASSERT_GT(changed, kWidth * kHeight / 50);
  EXPECT_NEAR(col_sum / changed, kWidth / 2.0, kWidth * 0.1);
  EXPECT_NEAR(row_sum / changed, kHeight / 2.0, kHeight * 0.15);
  // and the centre pixel is the blue box
  const std::uint8_t* centre = Image{with_box, kWidth, kHeight}.at(kHeight / 2, kWidth / 2);
  EXPECT_GT(centre[2], centre[0] + 50);
}

TEST_F(OffscreenRendererTest, MarkerAddedByTheGeomHookHighInTheSceneIsInTheTopHalf) {
  // a red sphere 0.7 m above the box's centre, added after mjv_updateScene
  RenderHooks hooks;
  hooks.add_geoms = [](mjvScene& scene) {
    const mjtNum size[3] = {0.08, 0, 0};
    const mjtNum pos[3] = {0, 0, 1.3};
    const float red[4] = {1, 0, 0, 1};
    mjvGeom* marker = addMarker(scene, mjGEOM_SPHERE, size, pos, red);
    ASSERT_NE(marker, nullptr);
    marker->emission = 0.5f;
  };
  const std::vector<std::uint8_t> marked = renderBox({}, hooks);
  const Image image{marked, kWidth, kHeight};
  EXPECT_GT(testing::countPixels(image, 0, kHeight / 2, isRed), 20);
  EXPECT_EQ(testing::countPixels(image, kHeight / 2, kHeight, isRed), 0);

  // the red came from the hook, not the model
  const std::vector<std::uint8_t> plain = renderBox();
  EXPECT_EQ(testing::countPixels({plain, kWidth, kHeight}, 0, kHeight, isRed), 0);
}

TEST_F(OffscreenRendererTest, OverlayHookDrawsInViewportCoordinates) {
  // mjrRect's origin is the bottom-left corner: a rectangle at the viewport's top right
  // and text at its top left must come out at the top of the frame
  RenderHooks hooks;
  hooks.overlay = [](const mjrRect& viewport, const mjrContext& context) {
    EXPECT_EQ(viewport.width, kWidth);
    EXPECT_EQ(viewport.height, kHeight);
    const mjrRect corner = {viewport.width - 40, viewport.height - 20, 40, 20};
    mjr_rectangle(corner, 0, 1, 0, 1);
    mjr_overlay(mjFONT_BIG, mjGRID_TOPLEFT, viewport, "ZMP", nullptr, &context);
  };
  const std::vector<std::uint8_t> rgb = renderBox({}, hooks);
  const Image image{rgb, kWidth, kHeight};
  EXPECT_TRUE(isGreen(image.at(5, kWidth - 5)));
  EXPECT_FALSE(isGreen(image.at(kHeight - 5, kWidth - 5)));
  int text_pixels = 0;
  for (int row = 0; row < 40; ++row) {
    for (int col = 0; col < 100; ++col) text_pixels += isWhite(image.at(row, col)) ? 1 : 0;
  }
  EXPECT_GT(text_pixels, 20);
}

TEST_F(OffscreenRendererTest, ShadowsOptionCastsTheBoxsShadowOnTheFloor) {
  // the lamp is above and to the right; the box floats, so the camera sees its shadow on
  // the floor just below it: dark pixels in the lower part of the frame (rows above it
  // show the far, unlit end of the floor)
  RenderOptions no_shadows;
  no_shadows.shadows = false;
  const std::vector<std::uint8_t> with = renderBox();
  const std::vector<std::uint8_t> without = renderBox(no_shadows);
  auto isDark = [](const std::uint8_t* p) { return p[0] < 40 && p[1] < 40 && p[2] < 40; };
  const int first_row = kHeight * 5 / 8;
  EXPECT_GT(testing::countPixels({with, kWidth, kHeight}, first_row, kHeight, isDark), 500);
  EXPECT_EQ(testing::countPixels({without, kWidth, kHeight}, first_row, kHeight, isDark), 0);
}

TEST_F(OffscreenRendererTest, ShadowSizeComesFromTheModelUnlessTheOptionsSetIt) {
  EXPECT_EQ(OffscreenRenderer(box_.get(), kWidth, kHeight).shadowSize(), 1024);
  RenderOptions small;
  small.shadow_size = 256;
  EXPECT_EQ(OffscreenRenderer(box_.get(), kWidth, kHeight, small).shadowSize(), 256);
  // more than GL allows: an exception, not MuJoCo exiting the process
  RenderOptions huge;
  huge.shadow_size = 1 << 20;
  EXPECT_THROW(OffscreenRenderer(box_.get(), kWidth, kHeight, huge), std::runtime_error);
}

TEST_F(OffscreenRendererTest, MultisamplingSmoothsEdgesAndCanBeTurnedOff) {
  RenderOptions aliased;
  aliased.multisamples = 0;
  OffscreenRenderer smooth_renderer(box_.get(), kWidth, kHeight);
  OffscreenRenderer aliased_renderer(box_.get(), kWidth, kHeight, aliased);
  EXPECT_EQ(smooth_renderer.multisamples(), 4);
  EXPECT_EQ(aliased_renderer.multisamples(), 0);

  // two renderers on one thread: each switches to its own context
  mjvCamera camera = testing::testCamera();
  const std::vector<std::uint8_t> smooth = smooth_renderer.render(box_data_.get(), camera);
  const std::vector<std::uint8_t> jagged = aliased_renderer.render(box_data_.get(), camera);
  EXPECT_NE(smooth, jagged);
  EXPECT_EQ(smooth_renderer.render(box_data_.get(), camera), smooth);
}

TEST_F(OffscreenRendererTest, RenderersOnSeparateThreadsDrawTheSameFrame) {
  // MuJoCo loads GL entry points once per process; they must follow each thread's context
  const std::vector<std::uint8_t> reference = renderBox();
  std::vector<std::uint8_t> frames[2];
  std::thread threads[2];
  for (int t = 0; t < 2; ++t) {
    threads[t] = std::thread([&, t] {
      // a renderer and an mjData per thread, as the contract asks
      testing::DataPtr data = testing::makeData(box_.get());
      OffscreenRenderer renderer(box_.get(), kWidth, kHeight);
      mjvCamera camera = testing::testCamera();
      for (int repeat = 0; repeat < 3; ++repeat) {
        frames[t] = renderer.render(data.get(), camera);
      }
    });
  }
  for (std::thread& thread : threads) thread.join();
  EXPECT_EQ(frames[0], reference);
  EXPECT_EQ(frames[1], reference);
}

TEST_F(OffscreenRendererTest, RejectsOddOrEmptySizes) {
  try {
    OffscreenRenderer renderer(box_.get(), 321, 240);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& error) {
    EXPECT_THAT(error.what(), HasSubstr("width must be a positive even number"));
  }
  EXPECT_THROW(OffscreenRenderer(box_.get(), 320, 0), std::invalid_argument);
  EXPECT_THROW(OffscreenRenderer(nullptr, 320, 240), std::invalid_argument);
}

TEST_F(OffscreenRendererTest, RejectsFramesTooLargeForOsmesa) {
  EXPECT_THROW(OffscreenRenderer(box_.get(), 32768, 2), std::invalid_argument);
}

}  // namespace
}  // namespace render
