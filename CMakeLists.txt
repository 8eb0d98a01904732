cmake_minimum_required(VERSION 3.20)
project(rh1bench VERSION 0.1 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# warnings on for our own code only
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco 2.2 REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(NLopt 2.7 REQUIRED)  # the shaping search and rh1bench tune
find_package(Threads REQUIRED)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(rh1_folder_library)

add_subdirectory(lag)
add_subdirectory(render)
add_subdirectory(app)

# the tests and benchmarks (-DBUILD_TESTING=OFF builds the bench alone, without GTest)
option(BUILD_TESTING "build the tests and benchmarks" ON)
if(BUILD_TESTING)
  enable_testing()
  find_package(GTest REQUIRED)
  find_package(benchmark REQUIRED)
  add_subdirectory(tests)
endif()
