find_package(rapidcheck REQUIRED)   # targets: rapidcheck, rapidcheck_gtest
fs_gtest(assign_test
  SOURCES hungarian_solver_test.cpp position_assigner_test.cpp
  DEPS fs_assign rapidcheck rapidcheck_gtest)
