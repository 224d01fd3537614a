fs_bench(hungarian_bench SOURCES hungarian_bench.cpp DEPS fs_assign)
