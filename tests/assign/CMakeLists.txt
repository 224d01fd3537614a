find_package(rapidcheck REQUIRED)   # targets: rapidcheck, rapidcheck_gtest
fs_gtest(assign_test
  SOURCES hungarian_solver_test.cpp position_assigner_test.cpp mark_weights_test.cpp marking_assigner_test.cpp
          particle_swarm_test.cpp marking_metrics_test.cpp marking_scenario_test.cpp pso_pipe_test.cpp
  DEPS fs_assign rapidcheck rapidcheck_gtest)
fs_gtest(assign_allocation_test SOURCES allocation_test.cpp DEPS fs_assign)
fs_gtest(fs_tune_tool_test SOURCES fs_tune_tool_test.cpp DEPS fs_assign LABELS tool)
if(TARGET fs_tune)
  add_dependencies(fs_tune_tool_test fs_tune)
endif()
