# The tools: timing.py, defence_stats.py and series.py --resume on made-up logs; match.sh with one coach off; series.py on a real
# Dask scheduler with two workers and tune.py on a local Dask cluster (tool; the Dask ones skip without Dask).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME tools_timing COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/timing_test.py)
  set_tests_properties(tools_timing PROPERTIES LABELS "tool")
  add_test(NAME tools_defence_stats COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/defence_stats_test.py)
  set_tests_properties(tools_defence_stats PROPERTIES LABELS "tool")
  add_test(NAME tools_series_resume COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/series_resume_test.py)
  set_tests_properties(tools_series_resume PROPERTIES LABELS "tool")
endif()
add_test(NAME tools_series_dask COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/series_dask_test.sh)
set_tests_properties(tools_series_dask PROPERTIES LABELS "tool" SKIP_RETURN_CODE 77 TIMEOUT 600 RUN_SERIAL TRUE
  ENVIRONMENT "FS_BIN_DIR=${CMAKE_BINARY_DIR}/bin")
add_test(NAME tools_tune_dask COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tune_dask_test.sh)
set_tests_properties(tools_tune_dask PROPERTIES LABELS "tool" SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE
  ENVIRONMENT "FS_BIN_DIR=${CMAKE_BINARY_DIR}/bin")
add_test(NAME tools_match_coach COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/match_coach_test.sh)
set_tests_properties(tools_match_coach PROPERTIES LABELS "tool" SKIP_RETURN_CODE 77 TIMEOUT 120
  ENVIRONMENT "FS_BIN_DIR=${CMAKE_BINARY_DIR}/bin")
