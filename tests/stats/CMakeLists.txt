fs_gtest(stats_test SOURCES match_stats_test.cpp DEPS fs_stats_lib LABELS unit)
