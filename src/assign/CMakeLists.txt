# Assignment (Hungarian), dynamic position assignment, marking, PSO and the marking scenario runner.
fs_library(fs_assign
  SOURCES hungarian_solver.cpp position_assigner.cpp
  DEPS Threads::Threads)
