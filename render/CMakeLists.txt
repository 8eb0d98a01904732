# render: off-screen OSMesa rendering and ffmpeg video encoding.

# OSMesa: pkg-config first (Debian's libosmesa6-dev ships osmesa.pc), else a plain search
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(OSMESA QUIET IMPORTED_TARGET osmesa)
endif()
if(TARGET PkgConfig::OSMESA)
  set(RH1_OSMESA_TARGET PkgConfig::OSMESA)
else()
  find_library(OSMESA_LIBRARY NAMES OSMesa)
  find_path(OSMESA_INCLUDE_DIR GL/osmesa.h)
  if(NOT OSMESA_LIBRARY OR NOT OSMESA_INCLUDE_DIR)
    message(FATAL_ERROR "OSMesa not found: install the Debian package 'libosmesa6-dev'")
  endif()
  add_library(rh1_osmesa INTERFACE)
  target_link_libraries(rh1_osmesa INTERFACE ${OSMESA_LIBRARY})
  target_include_directories(rh1_osmesa INTERFACE ${OSMESA_INCLUDE_DIR})
  set(RH1_OSMESA_TARGET rh1_osmesa)
endif()

add_library(rh1_render STATIC
  camera.cpp
  offscreen_renderer.cpp
  osmesa_context.cpp
  scene_markers.cpp
  video_encoder.cpp
)
rh1_include_root(rh1_render render)
# OSMesa must end up in every executable (not just behind a dlopen): MuJoCo 2.2 finds GL
# entry points through the OSMesaGetProcAddress it sees in the process's global symbols
target_link_libraries(rh1_render PUBLIC mujoco::mujoco PRIVATE ${RH1_OSMESA_TARGET} ${CMAKE_DL_LIBS})
