# app: the bench (scenarios, world, simulation, controllers, judges, reports, CLI).
add_library(rh1_app STATIC
  core/atomic_file.cpp
  control/gait_shaper.cpp
  control/joint_gains.cpp
  judge/judges.cpp
  sim/lag_model_adapter.cpp
  scenario/model_errors.cpp
  scenario/model_info.cpp
  control/nearest_fit.cpp
  control/plan_check.cpp
  control/reach_text.cpp
  sim/mujoco_handles.cpp
  output/progress_bar.cpp
  output/report.cpp
  scenario/robot_model.cpp
  scenario/scenario_parser.cpp
  sim/sensor_reader.cpp
  sim/simulation.cpp
  control/stand_controller.cpp
  judge/support_polygon.cpp
  output/telemetry_writer.cpp
  cli/tune_command.cpp
  scenario/terrain_probe.cpp
  output/video_recorder.cpp
  control/walk_controller.cpp
  control/walk_plan.cpp
  control/walk_request.cpp
  scenario/world_builder.cpp
)
target_include_directories(rh1_app PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(rh1_app PRIVATE RH1_SOURCE_DIR="${RH1_SOURCE_DIR}")
target_link_libraries(rh1_app PUBLIC lag rh1_render Threads::Threads mujoco::mujoco tinyxml2::tinyxml2
  nlohmann_json::nlohmann_json Eigen3::Eigen NLopt::nlopt)

# the suite/merge/sweep subcommands (their own sources, kept apart from the single run)
add_library(rh1_suite STATIC
  suite/baseline.cpp
  sweep/envelope.cpp
  sweep/envelope_command.cpp
  output/failure_artefacts.cpp
  output/html_report.cpp
  suite/junit.cpp
  suite/shard.cpp
  cli/suite_command.cpp
  cli/suite_commands.cpp
  suite/suite_discovery.cpp
  suite/suite_merge.cpp
  suite/suite_process.cpp
  suite/suite_runner.cpp
  suite/suite_table.cpp
  sweep/sweep.cpp
  sweep/sweep_command.cpp
)
target_link_libraries(rh1_suite PUBLIC rh1_app CLI11::CLI11)
# where scripts/plot_run.py is found for the failure plots
target_compile_definitions(rh1_suite PRIVATE RH1_SOURCE_DIR="${RH1_SOURCE_DIR}")

add_executable(rh1bench cli/main.cpp)
target_link_libraries(rh1bench PRIVATE rh1_suite rh1_app CLI11::CLI11)
