# app: the bench that binds lag/ to MuJoCo, one library per folder. A folder may include what
# it links here and nothing else (cmake/rh1_folder_library.cmake). Bottom to top:
#
#   core        errors, exit codes, atomic files, progress, the controller interface
#   scenario    the scenario format: types and parser (tinyxml2, lag's Side; no MuJoCo)
#   world       the MuJoCo world: MJCF composition, the robot's ids, terrain, lag's model
#   judge       the pass/fail criteria sampled each tick
#   walk        a scenario's walk as the planner's input: gait, footsteps, online step changes
#   plan        the whole-body plan of a walk and its checks (on two threads)
#   plan_report what a plan says: its failures, CSV and landings line
#   shaping     gait shaping's search, the nearest change that fits, the plan check of a run
#   control     the standing and walking controllers
#   sim         one run: the loop of sensors, control, physics and judges
#   output      what a run leaves: report, telemetry, video (observers of the run)
#   suite       many runs, each in its own process; baselines, failure artefacts (no MuJoCo)
#   suite_report  the suite's table, JUnit and HTML
#   sweep       parameter sweeps and the walking envelope (no MuJoCo)
#   cli         the rh1bench subcommands
rh1_folder_library(rh1_core app/core LINKS Eigen3::Eigen)
rh1_folder_library(rh1_scenario app/scenario LINKS rh1_core lag_footsteps tinyxml2::tinyxml2)
rh1_folder_library(rh1_world app/world
  LINKS rh1_scenario lag_model lag_whole_body mujoco::mujoco tinyxml2::tinyxml2
        nlohmann_json::nlohmann_json)
rh1_folder_library(rh1_judge app/judge LINKS rh1_world)
rh1_folder_library(rh1_walk app/walk LINKS rh1_judge lag)
rh1_folder_library(rh1_plan app/plan LINKS rh1_walk Threads::Threads)
rh1_folder_library(rh1_plan_report app/plan_report LINKS rh1_plan)
rh1_folder_library(rh1_shaping app/shaping LINKS rh1_plan_report NLopt::nlopt)
rh1_folder_library(rh1_control app/control LINKS rh1_plan)
rh1_folder_library(rh1_sim app/sim LINKS rh1_control rh1_shaping)
rh1_folder_library(rh1_output app/output LINKS rh1_sim rh1_render nlohmann_json::nlohmann_json)
rh1_folder_library(rh1_suite app/suite LINKS rh1_core nlohmann_json::nlohmann_json
  Threads::Threads)
rh1_folder_library(rh1_suite_report app/suite_report LINKS rh1_suite)
rh1_folder_library(rh1_sweep app/sweep LINKS rh1_suite rh1_scenario lag_math)
rh1_folder_library(rh1_cli app/cli EXCLUDE main.cpp
  LINKS rh1_output rh1_suite_report rh1_sweep CLI11::CLI11)

add_executable(rh1bench cli/main.cpp)
target_link_libraries(rh1bench PRIVATE rh1_cli)
# the model and the plot scripts, where the executable looks for them: share/rh1bench beside
# bin/ once installed, and the same place in the build tree (links, so edits show at once)
set(RH1_SHARE_DIR "${PROJECT_BINARY_DIR}/share/rh1bench")
file(MAKE_DIRECTORY "${RH1_SHARE_DIR}/scripts")
foreach(item mjcf scripts/plot_run.py scripts/plot_envelope.py scripts/plot_sweep.py)
  if(NOT IS_SYMLINK "${RH1_SHARE_DIR}/${item}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${item}" "${RH1_SHARE_DIR}/${item}" SYMBOLIC)
  endif()
endforeach()

include(GNUInstallDirs)
install(TARGETS rh1bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY "${PROJECT_SOURCE_DIR}/mjcf" DESTINATION ${CMAKE_INSTALL_DATADIR}/rh1bench)
install(PROGRAMS "${PROJECT_SOURCE_DIR}/scripts/plot_run.py"
  "${PROJECT_SOURCE_DIR}/scripts/plot_envelope.py" "${PROJECT_SOURCE_DIR}/scripts/plot_sweep.py"
  DESTINATION ${CMAKE_INSTALL_DATADIR}/rh1bench/scripts)
