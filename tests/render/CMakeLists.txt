# tests of render/
add_executable(render_tests
  camera_test.cpp
  offscreen_renderer_test.cpp
  osmesa_context_test.cpp
  render_to_video_test.cpp
  scene_markers_test.cpp
  test_support.cpp
  video_encoder_test.cpp
)
target_link_libraries(render_tests PRIVATE rh1_render GTest::gmock GTest::gtest_main)
# the encoder tests wait for ffmpeg; a hang must fail, not stall CI
gtest_discover_tests(render_tests PROPERTIES TIMEOUT 120)

# frames/s of render, read-back and encoding; not a test, so not in ctest
add_executable(render_benchmark render_benchmark.cpp test_support.cpp)
target_link_libraries(render_benchmark PRIVATE rh1_render benchmark::benchmark GTest::gtest)
