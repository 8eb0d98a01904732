# The tests mirror the source tree: tests/lag/math tests lag/math, tests/app/sim tests app/sim.
# Each executable links the libraries it tests (lag's own tests link lag alone; those that
# check lag against MuJoCo add the world that loads the model).
include(GoogleTest)

# the tests' shared helpers, reached as "tests/..."
add_library(rh1_test_support INTERFACE)
rh1_include_root(rh1_test_support tests)
# test data (scenarios/, mjcf/) read in place from the source tree: tests only, never the bench
target_compile_definitions(rh1_test_support INTERFACE RH1_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_subdirectory(lag)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(layering)
