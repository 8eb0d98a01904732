# cmake -DBUILD=<build dir> -DSOURCE=<source dir> -DSCENARIO=<file> -P check_install.cmake:
# `cmake --install --strip` into a fresh prefix gives an rh1bench that finds its model there
# (it validates a scenario, whose world needs the model, from a folder far from the source),
# and whose binary names no source path.
set(prefix "${BUILD}/install-check")
file(REMOVE_RECURSE "${prefix}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD}" --prefix "${prefix}" --strip
                RESULT_VARIABLE code OUTPUT_QUIET)
if(NOT code EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${code})")
endif()
foreach(file bin/rh1bench share/rh1bench/mjcf/rh1.xml share/rh1bench/scripts/plot_run.py
        share/rh1bench/scripts/plot_envelope.py)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()
execute_process(COMMAND "${prefix}/bin/rh1bench" validate "${SCENARIO}"
                WORKING_DIRECTORY "${prefix}" RESULT_VARIABLE code OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT code EQUAL 0 OR NOT out MATCHES ": ok \\(")
  message(FATAL_ERROR "installed rh1bench validate: exit ${code}: ${out}${err}")
endif()
# the model it reads is the installed one, not the source tree's
execute_process(COMMAND "${prefix}/bin/rh1bench" info
                WORKING_DIRECTORY "${prefix}" RESULT_VARIABLE code OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT out MATCHES "model ${prefix}/share/rh1bench/mjcf/rh1.xml")
  message(FATAL_ERROR "installed rh1bench does not read its own model: ${out}${err}")
endif()
file(STRINGS "${prefix}/bin/rh1bench" named REGEX "${SOURCE}")
if(named)
  message(FATAL_ERROR "the installed binary names the source tree: ${named}")
endif()
file(REMOVE_RECURSE "${prefix}")
message(STATUS "install: ${prefix} works on its own")
