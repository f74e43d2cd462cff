# The Python plotting scripts in scripts/, tested with Debian's python3 and python3-matplotlib
# (a python3 found on PATH may lack matplotlib). Each test writes synthetic run or sweep folders
# to a temporary directory and runs the script on them.
get_filename_component(kitchensim_root "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
foreach(name kitchensim_plotting_test plot_run_test plot_sweep_test frame_strip_test)
  add_test(NAME scripts_${name} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py)
  set_tests_properties(scripts_${name} PROPERTIES ENVIRONMENT
                       "KITCHENSIM_SOURCE_DIR=${kitchensim_root};MPLBACKEND=Agg" LABELS scripts)
endforeach()
