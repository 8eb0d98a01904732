# tests of app/, one folder per app/ folder

# the single run: scenario format, world and model, judges, controllers, the run, its outputs
add_executable(app_tests
  cli/input_errors_test.cpp
  control/gait_shaper_test.cpp
  control/minimax_search_test.cpp
  control/nearest_fit_test.cpp
  control/plan_reach_test.cpp
  control/stripped_suite_test.cpp
  control/walk_request_test.cpp
  judge/support_polygon_test.cpp
  output/video_test.cpp
  scenario/scenario_parser_test.cpp
  sim/stand_test.cpp
  sim/walk_test.cpp
  plan/planned_support_test.cpp
  plan/streamed_torques_test.cpp
  world/model_test.cpp
  world/terrain_probe_test.cpp
)
target_link_libraries(app_tests PRIVATE rh1_cli rh1_test_support GTest::gtest_main)
target_compile_definitions(app_tests PRIVATE RH1BENCH="$<TARGET_FILE:rh1bench>")
add_dependencies(app_tests rh1bench)
gtest_discover_tests(app_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# many runs: isolation of crashing and hanging scenarios, shards, baselines, failure
# artefacts, JUnit, the HTML report in a browser, sweeps, the envelope, merge, progress

# a test-only stand-in for rh1bench that injects crashes and hangs (see its header)
add_executable(fake_rh1bench suite/fake_rh1bench.cpp)
target_compile_definitions(fake_rh1bench PRIVATE RH1BENCH="$<TARGET_FILE:rh1bench>")

add_executable(suite_tests
  core/progress_bar_test.cpp
  suite/artefacts_test.cpp
  suite_report/baseline_test.cpp
  suite/discovery_test.cpp
  suite/isolation_test.cpp
  suite/shard_test.cpp
  suite_report/suite_baseline_test.cpp
  suite_report/browser_test.cpp
  suite_report/junit_test.cpp
  sweep/envelope_test.cpp
  sweep/sweep_test.cpp
)
# libpng decodes the browser test's screenshot
find_package(PNG REQUIRED)
target_link_libraries(suite_tests PRIVATE rh1_cli rh1_test_support GTest::gtest_main
  GTest::gmock PNG::PNG)
target_compile_definitions(suite_tests PRIVATE
  RH1BENCH="$<TARGET_FILE:rh1bench>"
  RH1_FAKE_BENCH="$<TARGET_FILE:fake_rh1bench>")
add_dependencies(suite_tests rh1bench fake_rh1bench)
gtest_discover_tests(suite_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# closed loop against bare MuJoCo on the same work; run by scripts/bench, not by ctest
add_executable(closed_loop_bench closed_loop_bench.cpp)
target_link_libraries(closed_loop_bench PRIVATE rh1_output)

# planning (shaping + plan check) against the walk's time; run by scripts/bench, not by ctest
add_executable(plan_bench plan_bench.cpp)
target_link_libraries(plan_bench PRIVATE rh1_sim)
