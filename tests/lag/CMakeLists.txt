# tests of lag/
add_executable(lag_tests
  footsteps_test.cpp
  preview_control_test.cpp
  quintic_test.cpp
  step_queue_test.cpp
  swing_trajectory_test.cpp
)
target_link_libraries(lag_tests PRIVATE lag GTest::gtest_main)
gtest_discover_tests(lag_tests)
