# fs_eval_lib: the paper's experiments (§6, §6.1) on fs_learn's trainer and models, pictures with fs_viz,
# SBSP observation data from fs_agent.
fs_library(fs_eval_lib
  SOURCES experiment_setup.cpp error_experiments.cpp motion_sim.cpp motion_experiments.cpp eval_app.cpp
  DEPS fs_learn fs_viz fs_agent)
