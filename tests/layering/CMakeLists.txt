# The layering is enforced by the build: each probe is a file that includes one header and
# is compiled against one library's include roots (cmake/rh1_folder_library.cmake). A probe
# that crosses the layering must fail to compile for the missing header, and its allowed
# twin must compile, so that the failure is the layering's and not a broken probe.
#
# rh1_layering_probe(NAME LIBRARY HEADER ALLOWED)
function(rh1_layering_probe name library header allowed)
  set(source "${CMAKE_CURRENT_BINARY_DIR}/${name}.cpp")
  file(WRITE "${source}.in" "#include \"${header}\"\nint ${name}_probe() { return 0; }\n")
  configure_file("${source}.in" "${source}" COPYONLY)
  add_library(${name} OBJECT EXCLUDE_FROM_ALL "${source}")
  target_link_libraries(${name} PRIVATE ${library})
  add_test(NAME layering.${name}
    COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target ${name})
  # the probes build in the build tree that ctest runs from: one at a time
  set_tests_properties(layering.${name} PROPERTIES RESOURCE_LOCK build_tree TIMEOUT 300)
  if(NOT allowed)
    set_tests_properties(layering.${name} PROPERTIES
      PASS_REGULAR_EXPRESSION "${header}: No such file or directory")
  endif()
endfunction()

# lag is the algorithm a real robot could use: it sees neither the bench nor MuJoCo
rh1_layering_probe(lag_includes_app lag "app/core/errors.hpp" FALSE)
rh1_layering_probe(lag_includes_lag lag "lag/model/dynamics.hpp" TRUE)
# a lower lag folder does not see a higher one
rh1_layering_probe(lag_math_includes_gait lag_math "lag/gait/toe_off.hpp" FALSE)
rh1_layering_probe(lag_footsteps_includes_gait lag_footsteps "lag/gait/toe_off.hpp" FALSE)
rh1_layering_probe(lag_gait_includes_math lag_gait "lag/math/quintic.hpp" TRUE)
# the suite runs child processes: it does not see the simulator's world
rh1_layering_probe(suite_includes_world rh1_suite "app/world/world_builder.hpp" FALSE)
rh1_layering_probe(suite_includes_core rh1_suite "app/core/errors.hpp" TRUE)
# the judges do not see the controllers they judge, nor the run that samples them
rh1_layering_probe(judge_includes_control rh1_judge "app/control/walk_controller.hpp" FALSE)
rh1_layering_probe(judge_includes_world rh1_judge "app/world/robot_model.hpp" TRUE)

# what no compiler check sees: parent-relative includes (which would step around the
# include roots), MuJoCo in lag/, and a source path compiled into the bench
add_test(NAME layering.sources
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_sources.cmake)

# `cmake --install` gives a working rh1bench with its model, and no source path in it
add_test(NAME layering.install
  COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
          -DSCENARIO=${PROJECT_SOURCE_DIR}/scenarios/walk_slow.xml
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
set_tests_properties(layering.install PROPERTIES RESOURCE_LOCK build_tree TIMEOUT 300)
