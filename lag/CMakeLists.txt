# lag: the Local Axis Gait algorithm. Eigen only: no MuJoCo, no file I/O.
add_library(lag STATIC
  foot_pose.cpp
  footsteps.cpp
  preview_control.cpp
  quintic.cpp
  riccati.cpp
  step_queue.cpp
  swing_trajectory.cpp
)
target_include_directories(lag PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(lag PUBLIC Eigen3::Eigen)
