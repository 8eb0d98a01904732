# lag's kinematics and dynamics checked against MuJoCo, and the pure-lag tests of the leg IK,
# whole-body reference, support torques and plan checks
add_executable(lag_mujoco_tests
  dynamics_test.cpp
  kinematics_test.cpp
  mujoco_models.cpp
)
target_link_libraries(lag_mujoco_tests PRIVATE rh1_app tinyxml2::tinyxml2 GTest::gtest_main)
target_compile_definitions(lag_mujoco_tests PRIVATE RH1_SOURCE_DIR="${RH1_SOURCE_DIR}")
gtest_discover_tests(lag_mujoco_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
