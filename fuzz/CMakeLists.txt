# Fuzz targets of every loader (issue 18): each is one LLVMFuzzerTestOneInput in targets/.
#   -DKITCHENSIM_FUZZ=ON (clang): libFuzzer binaries with AddressSanitizer and UBSan, run by
#                                  scripts/fuzz (20 s each in CI, a long campaign on request)
#   otherwise, with the tests:     the same targets with a plain main() that replays every input
#                                  of regressions/<target> (each input that ever crashed a target)
#                                  and the shipped assets of that kind: ctest -R fuzz_replay
set(kitchensim_fuzz_targets
  # target       library                  asset folder of seeds (relative to assets/)
  "scene         kitchensim_sim           scenes"
  "scenario      kitchensim_experiment    scenarios"
  "sweep         kitchensim_experiment    sweeps"
  "urdf          kitchensim_common        robots"
  "fll           kitchensim_control       fuzzy"
  "fis           kitchensim_control       -"
  "fcl           kitchensim_control       -"
  "skills        kitchensim_control       skills"
  "net           kitchensim_control       tasks"
  "task          kitchensim_control       tasks"
  "wav           kitchensim_perception    -"
  "calibration   kitchensim_perception    -"
  "mesh          kitchensim_sim           -"
  "journal       kitchensim_experiment    -"
)

foreach(entry IN LISTS kitchensim_fuzz_targets)
  string(REGEX REPLACE " +" ";" fields "${entry}")
  list(GET fields 0 name)
  list(GET fields 1 library)
  list(GET fields 2 seeds)
  set(target fuzz_${name})
  add_executable(${target} targets/${name}_fuzz.cpp fuzz_support.cpp)
  kitchensim_target_defaults(${target})
  target_link_libraries(${target} PRIVATE ${library})
  target_compile_definitions(${target} PRIVATE KITCHENSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(KITCHENSIM_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${target} PRIVATE replay_main.cpp)
    set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name})
    if(NOT seeds STREQUAL "-")
      list(APPEND inputs ${PROJECT_SOURCE_DIR}/assets/${seeds})
    endif()
    add_test(NAME fuzz_replay.${name} COMMAND ${target} ${inputs})
    set_tests_properties(fuzz_replay.${name} PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endforeach()
