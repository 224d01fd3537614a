fs_gtest(sim_test
  SOURCES
    physics_test.cpp
    referee_test.cpp
    log_test.cpp
    sensor_test.cpp
    match_test.cpp
  DEPS fs_sim)
