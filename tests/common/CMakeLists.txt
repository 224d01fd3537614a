fs_gtest(common_test SOURCES vector2d_test.cpp result_test.cpp play_mode_test.cpp)
