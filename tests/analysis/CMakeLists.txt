set(TEST_TARGET softpack)
set(TEST_LIBRARIES softpack_lib)
# The bad-input checks run the executable itself, to see its exit status.
add_compile_definitions(SOFTPACK_BINARY="$<TARGET_FILE:softpack>")
deal_ii_pickup_tests()

# The seed pooling of scripts/plot_study.py on a synthetic study worked by hand (a few seconds):
# Debian's python3 with numpy and matplotlib (scripts/setup.sh installs them); its printed checks
# are compared by numdiff with plot_study_seeds.expected (not .output: deal.II would take that for one of its tests).
execute_process(COMMAND /usr/bin/python3 -c "import numpy, matplotlib" RESULT_VARIABLE _no_plot_python
                OUTPUT_QUIET ERROR_QUIET)
find_program(_numdiff numdiff)
if(_no_plot_python EQUAL 0 AND _numdiff)
  set(_dir ${CMAKE_CURRENT_BINARY_DIR}/plot_study_seeds)
  file(MAKE_DIRECTORY ${_dir})
  add_test(NAME analysis/plot_study_seeds
           COMMAND sh -c "/usr/bin/python3 '${CMAKE_CURRENT_SOURCE_DIR}/plot_study_seeds.py' '${CMAKE_SOURCE_DIR}/scripts' . > output && '${_numdiff}' -q -a 1e-6 -r 1e-8 output '${CMAKE_CURRENT_SOURCE_DIR}/plot_study_seeds.expected' || { cat output; exit 1; }"
           WORKING_DIRECTORY ${_dir})
else()
  message(STATUS "analysis/plot_study_seeds: not added (needs /usr/bin/python3 with numpy and matplotlib, and numdiff)")
endif()
