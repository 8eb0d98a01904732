# tests of lag/: the algorithm alone, with no simulator
add_executable(lag_tests
  control/foot_force_control_test.cpp
  control/sole_bearing_test.cpp
  control/step_adjustment_test.cpp
  control/swing_leg_base_test.cpp
  footsteps/footsteps_test.cpp
  footsteps/step_queue_test.cpp
  gait/gait_schedule_test.cpp
  gait/swing_trajectory_test.cpp
  gait/toe_off_test.cpp
  gait/torso_lean_test.cpp
  math/quintic_test.cpp
  planning/foothold_test.cpp
  planning/gait_planner_test.cpp
  planning/gait_shaping_test.cpp
  planning/preview_control_test.cpp
  planning/zmp_reference_test.cpp
  whole_body/foot_reach_test.cpp
  whole_body/ring_queue_test.cpp
)
target_link_libraries(lag_tests PRIVATE lag GTest::gtest_main)
gtest_discover_tests(lag_tests)

# lag's kinematics and dynamics checked against MuJoCo's (mj_fullM, mj_rne), and the leg IK,
# whole-body reference, support torques and plan checks on the Rh-1 read from the MJCF
add_executable(lag_mujoco_tests
  mujoco_models.cpp
  control/base_estimator_test.cpp
  model/dynamics_test.cpp
  model/kinematics_test.cpp
  model/leg_ik_test.cpp
  whole_body/plan_checks_test.cpp
  whole_body/two_stage_test.cpp
  whole_body/whole_body_test.cpp
)
target_link_libraries(lag_mujoco_tests PRIVATE lag rh1_world rh1_test_support GTest::gtest_main)
gtest_discover_tests(lag_mujoco_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# per-tick cost of the planner; run by scripts/bench, not by ctest
add_executable(lag_benchmark lag_benchmark.cpp)
target_link_libraries(lag_benchmark PRIVATE lag benchmark::benchmark)

# per-call cost of FK, IK, M(q), the feed-forward torques and the whole-body reference;
# run by scripts/bench, not by ctest
add_executable(lag_dynamics_benchmark lag_dynamics_benchmark.cpp mujoco_models.cpp)
target_link_libraries(lag_dynamics_benchmark PRIVATE lag rh1_world rh1_test_support
  benchmark::benchmark)
