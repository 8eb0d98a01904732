# tests of lag/
add_executable(lag_tests
  foot_force_control_test.cpp
  foot_reach_test.cpp
  footsteps_test.cpp
  gait_planner_test.cpp
  gait_shaping_test.cpp
  preview_control_test.cpp
  quintic_test.cpp
  step_queue_test.cpp
  swing_trajectory_test.cpp
  step_adjustment_test.cpp
  toe_off_test.cpp
  torso_lean_test.cpp
  zmp_reference_test.cpp
)
target_link_libraries(lag_tests PRIVATE lag GTest::gtest_main)
gtest_discover_tests(lag_tests)

# per-tick cost of the planner; run by hand, not by ctest
add_executable(lag_benchmark lag_benchmark.cpp)
target_link_libraries(lag_benchmark PRIVATE lag benchmark::benchmark)
