# lag's kinematics and dynamics checked against MuJoCo, and the tests of the leg IK, whole-body
# reference, support torques and plan checks on the Rh-1 read from the MJCF
add_executable(lag_mujoco_tests
  dynamics_test.cpp
  kinematics_test.cpp
  leg_ik_test.cpp
  mujoco_models.cpp
  plan_checks_test.cpp
  two_stage_test.cpp
  whole_body_test.cpp
)
target_link_libraries(lag_mujoco_tests PRIVATE rh1_app tinyxml2::tinyxml2 GTest::gtest_main)
target_compile_definitions(lag_mujoco_tests PRIVATE RH1_SOURCE_DIR="${RH1_SOURCE_DIR}")
gtest_discover_tests(lag_mujoco_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# per-call cost of FK, IK, M(q), the feed-forward torques and the whole-body reference;
# run by hand, not by ctest
add_executable(lag_dynamics_benchmark lag_dynamics_benchmark.cpp mujoco_models.cpp)
target_link_libraries(lag_dynamics_benchmark PRIVATE rh1_app tinyxml2::tinyxml2
  benchmark::benchmark)
target_compile_definitions(lag_dynamics_benchmark PRIVATE RH1_SOURCE_DIR="${RH1_SOURCE_DIR}")
