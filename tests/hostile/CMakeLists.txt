# The catalogue of hostile inputs (issue 18): every case must give its exit code and message
# form with no crash, hang, accepted bad input, temporary file left or location missing. Run in
# shards so that ctest -j spreads them; each prints its counts.
set(kitchensim_hostile_shards 8)
math(EXPR last "${kitchensim_hostile_shards} - 1")
foreach(shard RANGE ${last})
  add_test(NAME hostile_inputs.${shard}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/hostile_cases.py
                   --kitchensim $<TARGET_FILE:kitchensim>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/work
                   --shard ${shard}/${kitchensim_hostile_shards})
  set_tests_properties(hostile_inputs.${shard} PROPERTIES LABELS hostile TIMEOUT 1200)
endforeach()
add_test(NAME internal_error_sites
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/internal_error_sites.py)
set_tests_properties(internal_error_sites PROPERTIES LABELS hostile)
