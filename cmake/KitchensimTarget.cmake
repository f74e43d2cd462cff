# Compile settings shared by every kitchensim target: every warning for our own code; warnings
# are errors only where KITCHENSIM_WERROR is on (CI and scripts/test), never in a user's build,
# where a newer or older compiler's new warning must not stop the build.
option(KITCHENSIM_WERROR "Treat compiler warnings in kitchensim's own code as errors" OFF)
function(kitchensim_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(KITCHENSIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  target_include_directories(${target} PUBLIC ${PROJECT_SOURCE_DIR})
endfunction()

# kitchensim_add_test(NAME SOURCES src... LIBS lib...): one GoogleTest executable registered with
# ctest test by test. LABELS marks long acceptance runs that the default suite skips.
function(kitchensim_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  kitchensim_target_defaults(${name})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    KITCHENSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    KITCHENSIM_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    KITCHENSIM_CLI="$<TARGET_FILE:kitchensim>")
  # a source shared by a fast test and its acceptance run picks its tests with this switch
  if("acceptance" IN_LIST ARG_LABELS)
    target_compile_definitions(${name} PRIVATE KITCHENSIM_ACCEPTANCE=1)
  else()
    target_compile_definitions(${name} PRIVATE KITCHENSIM_ACCEPTANCE=0)
  endif()
  if(ARG_LABELS)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR}
      PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
  else()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_BINARY_DIR} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
