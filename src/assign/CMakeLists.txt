# Assignment (Hungarian), dynamic position assignment, marking, PSO and the marking scenario runner.
fs_library(fs_assign
  SOURCES hungarian_solver.cpp position_assigner.cpp mark_weights.cpp marking_assigner.cpp
          particle_swarm.cpp marking_metrics.cpp marking_scenario.cpp pso_pipe.cpp
  DEPS nlohmann_json::nlohmann_json Threads::Threads)
