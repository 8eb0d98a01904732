# lag: the Local Axis Gait algorithm. Eigen only: no MuJoCo, no file I/O.
add_library(lag STATIC
  base_estimator.cpp
  dcm_stabilizer.cpp
  foot_force_control.cpp
  com_height.cpp
  foot_pose.cpp
  footsteps.cpp
  gait_planner.cpp
  gait_shaping.cpp
  gait_schedule.cpp
  preview_control.cpp
  preview_window.cpp
  quintic.cpp
  riccati.cpp
  step_queue.cpp
  support_profile.cpp
  swing_trajectory.cpp
  toe_off.cpp
  torso_lean.cpp
  zmp_reference.cpp
)
target_include_directories(lag PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(lag PUBLIC Eigen3::Eigen)

# kinematics and dynamics on SE(3): screws, kinematic tree, Lagrangian dynamics, leg IK,
# moving-part COM, whole-body reference, support torques, plan checks
target_sources(lag PRIVATE
  dynamics.cpp
  kinematic_tree.cpp
  leg_ik.cpp
  motion_rates.cpp
  moving_part_com.cpp
  plan_checks.cpp
  se3.cpp
  spatial_inertia.cpp
  support_torques.cpp
  step_adjustment.cpp
  two_stage_planner.cpp
  whole_body_reference.cpp
)
