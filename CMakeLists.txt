cmake_minimum_required(VERSION 3.25)
project(kitchensim VERSION 0.1.0 LANGUAGES CXX)

# kitchensim: a kitchen robot simulator for dynamic decision making with Primitive Skills.
# One library per module; see DESIGN.md for the layout and the direction of dependencies.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(KITCHENSIM_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(KITCHENSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(KITCHENSIM_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(KITCHENSIM_FUZZ "Build the libFuzzer targets of fuzz/ with ASan and UBSan (clang; scripts/fuzz)" OFF)

if(KITCHENSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KITCHENSIM_FUZZ needs clang (scripts/fuzz configures clang++-14)")
  endif()
  # every library gets libFuzzer's coverage instrumentation; only the targets link its driver
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(KITCHENSIM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(GNUInstallDirs)
include(cmake/Dependencies.cmake)
include(cmake/KitchensimTarget.cmake)

add_subdirectory(common)
add_subdirectory(perception)
add_subdirectory(control)
add_subdirectory(sim)



add_subdirectory(cli)

if(KITCHENSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(KITCHENSIM_BUILD_TESTS OR KITCHENSIM_FUZZ)
  add_subdirectory(fuzz)
endif()
if(KITCHENSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
