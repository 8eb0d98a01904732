# One library per source folder, each with an include root of its own.
#
# A folder's include root (build/include_roots/TARGET) holds that folder alone, reached as
# its source path ("lag/math/se3.hpp"). The source tree itself is on no include path, so a
# header is found only through a library the target links: an include that breaks the
# layering (lag/ including app/, the suite including the simulator) fails the build with
# "No such file or directory" instead of compiling quietly. tests/layering proves it.

# rh1_include_root(TARGET FOLDER): exposes FOLDER (relative to the project root) to TARGET
# and to whatever links TARGET.
function(rh1_include_root target folder)
  set(root "${PROJECT_BINARY_DIR}/include_roots/${target}")
  set(link "${root}/${folder}")
  get_filename_component(parent "${link}" DIRECTORY)
  file(MAKE_DIRECTORY "${parent}")
  if(NOT IS_SYMLINK "${link}")
    file(CREATE_LINK "${PROJECT_SOURCE_DIR}/${folder}" "${link}" SYMBOLIC)
  endif()
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE "$<BUILD_INTERFACE:${root}>")
  else()
    target_include_directories(${target} PUBLIC "$<BUILD_INTERFACE:${root}>")
  endif()
endfunction()

# rh1_folder_library(TARGET FOLDER [EXCLUDE file.cpp ...] LINKS dep ...): a static library
# of every .cpp directly in FOLDER (so a new file joins its folder's library by being there),
# PUBLIC-linked to LINKS: what the folder may include.
function(rh1_folder_library target folder)
  cmake_parse_arguments(ARG "" "" "EXCLUDE;LINKS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/${folder}/*.cpp")
  foreach(excluded IN LISTS ARG_EXCLUDE)
    list(REMOVE_ITEM sources "${PROJECT_SOURCE_DIR}/${folder}/${excluded}")
  endforeach()
  if(sources)
    add_library(${target} STATIC ${sources})
    target_link_libraries(${target} PUBLIC ${ARG_LINKS})
  else()
    add_library(${target} INTERFACE)  # headers only
    target_link_libraries(${target} INTERFACE ${ARG_LINKS})
  endif()
  rh1_include_root(${target} "${folder}")
endfunction()
