# tests of the suite runner (app/suite_*, junit, baseline, shard, sweep): isolation of
# crashing and hanging scenarios, JUnit, shards, baselines, sweeps, merge.

# a test-only stand-in for rh1bench that injects crashes and hangs (see its header)
add_executable(fake_rh1bench fake_rh1bench.cpp)
target_compile_definitions(fake_rh1bench PRIVATE RH1BENCH="$<TARGET_FILE:rh1bench>")

add_executable(suite_tests
  artefacts_test.cpp
  baseline_test.cpp
  browser_test.cpp
  discovery_test.cpp
  envelope_test.cpp
  isolation_test.cpp
  junit_test.cpp
  progress_bar_test.cpp
  shard_test.cpp
  sweep_test.cpp
)
# libpng decodes the browser test's screenshot
find_package(PNG REQUIRED)
target_link_libraries(suite_tests PRIVATE rh1_suite GTest::gtest_main GTest::gmock PNG::PNG)
target_compile_definitions(suite_tests PRIVATE
  RH1_SOURCE_DIR="${RH1_SOURCE_DIR}"
  RH1BENCH="$<TARGET_FILE:rh1bench>"
  RH1_FAKE_BENCH="$<TARGET_FILE:fake_rh1bench>")
add_dependencies(suite_tests rh1bench fake_rh1bench)
gtest_discover_tests(suite_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
