# tests of app/ (and of the model in mjcf/)
add_executable(app_tests
  gait_shaper_test.cpp
  input_errors_test.cpp
  model_test.cpp
  plan_reach_test.cpp
  scenario_parser_test.cpp
  support_polygon_test.cpp
  video_test.cpp
  walk_request_test.cpp
  walk_test.cpp
  stand_test.cpp
  stripped_suite_test.cpp
)
target_link_libraries(app_tests PRIVATE rh1_app GTest::gtest_main)
target_compile_definitions(app_tests PRIVATE RH1_SOURCE_DIR="${RH1_SOURCE_DIR}"
  RH1BENCH="$<TARGET_FILE:rh1bench>")
add_dependencies(app_tests rh1bench)
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# closed loop against bare MuJoCo on the same work; run by scripts/bench, not by ctest
add_executable(closed_loop_bench closed_loop_bench.cpp)
target_link_libraries(closed_loop_bench PRIVATE rh1_app)

# planning (shaping + plan check) against the walk's time; run by scripts/bench, not by ctest
add_executable(plan_bench plan_bench.cpp)
target_link_libraries(plan_bench PRIVATE rh1_app)
