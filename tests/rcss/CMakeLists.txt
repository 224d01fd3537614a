fs_gtest(rcss_test SOURCES headers_test.cpp DEPS fs_rcss)
