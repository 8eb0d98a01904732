# lag: the Local Axis Gait algorithm, one library per folder. Eigen only: no MuJoCo, no file
# I/O. Each folder may include what it links here, and nothing else (see
# cmake/rh1_folder_library.cmake); the arrows run one way:
#
#   math <- footsteps, model;  footsteps <- gait <- planning;
#   gait, model, planning <- whole_body, control
rh1_folder_library(lag_math lag/math LINKS Eigen3::Eigen)
rh1_folder_library(lag_footsteps lag/footsteps LINKS lag_math)
rh1_folder_library(lag_gait lag/gait LINKS lag_footsteps lag_math)
rh1_folder_library(lag_model lag/model LINKS lag_math)
rh1_folder_library(lag_planning lag/planning LINKS lag_gait lag_math)
rh1_folder_library(lag_whole_body lag/whole_body LINKS lag_gait lag_model lag_planning)
rh1_folder_library(lag_control lag/control LINKS lag_gait lag_model lag_planning)

# the whole algorithm, for a user that wants all of it
add_library(lag INTERFACE)
target_link_libraries(lag INTERFACE lag_math lag_footsteps lag_gait lag_model lag_planning lag_whole_body
  lag_control)
