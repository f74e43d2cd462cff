# Test suites mirror the source tree. Long acceptance runs carry the label "acceptance" and are
# not part of the default run (ctest -LE acceptance); run them with ctest -L acceptance.
include(GoogleTest)
add_subdirectory(common)
add_subdirectory(perception)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(cli)
add_subdirectory(scripts)
add_subdirectory(hostile)
add_subdirectory(install)
