fs_gtest(world_test SOURCES localization_test.cpp world_model_test.cpp DEPS fs_world)
