# lag: the Local Axis Gait algorithm. Eigen only: no MuJoCo, no file I/O.
add_library(lag STATIC
  control/base_estimator.cpp
  control/dcm_stabilizer.cpp
  control/foot_force_control.cpp
  planning/com_height.cpp
  gait/foot_pose.cpp
  gait/footsteps.cpp
  planning/gait_planner.cpp
  planning/gait_shaping.cpp
  gait/gait_schedule.cpp
  planning/preview_control.cpp
  planning/preview_window.cpp
  math/quintic.cpp
  math/riccati.cpp
  gait/step_queue.cpp
  gait/support_profile.cpp
  gait/swing_trajectory.cpp
  gait/toe_off.cpp
  gait/torso_lean.cpp
  planning/zmp_reference.cpp
)
target_include_directories(lag PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(lag PUBLIC Eigen3::Eigen)

# kinematics and dynamics on SE(3): screws, kinematic tree, Lagrangian dynamics, leg IK,
# moving-part COM, whole-body reference, support torques, plan checks
target_sources(lag PRIVATE
  model/dynamics.cpp
  whole_body/foot_reach.cpp
  model/kinematic_tree.cpp
  model/leg_ik.cpp
  model/motion_rates.cpp
  model/moving_part_com.cpp
  whole_body/plan_checks.cpp
  math/se3.cpp
  math/spatial_inertia.cpp
  whole_body/support_torques.cpp
  control/step_adjustment.cpp
  whole_body/two_stage_planner.cpp
  whole_body/whole_body_reference.cpp
)
