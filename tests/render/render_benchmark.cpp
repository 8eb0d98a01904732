// Frames per second of the video path at 640x480: render + read-back with and without
// shadows, and render + H.264 encoding. Not a test: run it by hand,
//   build-render/tests/render/render_benchmark
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "render/offscreen_renderer.hpp"
#include "render/video_encoder.hpp"
#include "test_support.hpp"

namespace render {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

// with UseRealTime the rate is per wall-clock second: llvmpipe and x264 draw and encode on
// threads of their own, which the benchmark thread's CPU time would not count
void reportFps(benchmark::State& state) {
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// the box moves a little each frame, as a walking robot would
void advance(const mjModel* model, mjData* data) {
  data->qpos[0] += 0.001;
  mj_forward(model, data);
}

// args: shadows on/off, shadow map size [px] (MuJoCo's default is 4096)
void BM_RenderAndReadPixels(benchmark::State& state) {
  testing::ModelPtr model = testing::loadModel(testing::kBoxSceneXml);
  testing::DataPtr data = testing::makeData(model.get());
  RenderOptions options;
  options.shadows = state.range(0) != 0;
  options.shadow_size = static_cast<int>(state.range(1));
  OffscreenRenderer renderer(model.get(), kWidth, kHeight, options);
  mjvCamera camera = testing::testCamera();
  for (auto _ : state) {
    advance(model.get(), data.get());
    benchmark::DoNotOptimize(renderer.render(data.get(), camera).data());
  }
  reportFps(state);
}
BENCHMARK(BM_RenderAndReadPixels)
    ->ArgNames({"shadows", "shadowsize"})
    ->Args({0, 1024})
    ->Args({1, 1024})
    ->Args({1, 4096})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// shadows on, 1024 px shadow map, 4x MSAA: what a bench video costs per frame
void BM_RenderAndEncode(benchmark::State& state) {
  testing::ModelPtr model = testing::loadModel(testing::kBoxSceneXml);
  testing::DataPtr data = testing::makeData(model.get());
  OffscreenRenderer renderer(model.get(), kWidth, kHeight);
  mjvCamera camera = testing::testCamera();
  testing::TempDir dir;
  VideoEncoder encoder(dir.path() + "/benchmark.mp4", kWidth, kHeight, 30);
  for (auto _ : state) {
    advance(model.get(), data.get());
    encoder.writeFrame(renderer.render(data.get(), camera).data());
  }
  encoder.finish();  // part of the cost: x264 flushes its look-ahead here
  reportFps(state);
}
BENCHMARK(BM_RenderAndEncode)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace render

BENCHMARK_MAIN();
