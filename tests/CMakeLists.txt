include(GoogleTest)
add_subdirectory(lag)
add_subdirectory(render)
add_subdirectory(app)
