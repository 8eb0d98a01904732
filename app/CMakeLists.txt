# app: the bench (scenarios, world, simulation, controllers, judges, reports, CLI).
add_library(rh1_app STATIC
  atomic_file.cpp
  gait_shaper.cpp
  joint_gains.cpp
  judges.cpp
  lag_model_adapter.cpp
  model_info.cpp
  nearest_fit.cpp
  mujoco_handles.cpp
  progress_bar.cpp
  report.cpp
  robot_model.cpp
  scenario_parser.cpp
  sensor_reader.cpp
  simulation.cpp
  stand_controller.cpp
  support_polygon.cpp
  telemetry_writer.cpp
  tune_command.cpp
  terrain_probe.cpp
  video_recorder.cpp
  walk_controller.cpp
  walk_plan.cpp
  walk_request.cpp
  world_builder.cpp
)
target_include_directories(rh1_app PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(rh1_app PRIVATE RH1_SOURCE_DIR="${RH1_SOURCE_DIR}")
target_link_libraries(rh1_app PUBLIC lag rh1_render Threads::Threads mujoco::mujoco tinyxml2::tinyxml2
  nlohmann_json::nlohmann_json Eigen3::Eigen NLopt::nlopt)

# the suite/merge/sweep subcommands (their own sources, kept apart from the single run)
add_library(rh1_suite STATIC
  baseline.cpp
  envelope.cpp
  envelope_command.cpp
  failure_artefacts.cpp
  html_report.cpp
  junit.cpp
  shard.cpp
  suite_command.cpp
  suite_commands.cpp
  suite_discovery.cpp
  suite_merge.cpp
  suite_process.cpp
  suite_runner.cpp
  suite_table.cpp
  sweep.cpp
  sweep_command.cpp
)
target_link_libraries(rh1_suite PUBLIC rh1_app CLI11::CLI11)
# where scripts/plot_run.py is found for the failure plots
target_compile_definitions(rh1_suite PRIVATE RH1_SOURCE_DIR="${RH1_SOURCE_DIR}")

add_executable(rh1bench main.cpp)
target_link_libraries(rh1bench PRIVATE rh1_suite rh1_app CLI11::CLI11)
