# lag: the Local Axis Gait algorithm. Eigen only: no MuJoCo, no file I/O.
add_library(lag INTERFACE)
target_include_directories(lag INTERFACE ${CMAKE_SOURCE_DIR})
target_link_libraries(lag INTERFACE Eigen3::Eigen)
