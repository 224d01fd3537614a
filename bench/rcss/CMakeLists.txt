fs_bench(rcss_parse_bench SOURCES parse_bench.cpp DEPS fs_rcss)
